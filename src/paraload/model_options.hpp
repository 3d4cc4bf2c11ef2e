// The equations a run uses: one model, a few named switches.
//
// `1973` reproduces the program as listed (so a run compares line by line
// with an archived listing); `manual` follows the manual's equations. Each
// switch is one documented difference (docs/deviations.md); a user may flip
// any of them on the command line to see what it does.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace paraload {

enum class EquationSet { listing_1973, manual };

struct ModelOptions {
    EquationSet equations = EquationSet::manual;

    // The 1973 bridle iteration: one pass per call, starting from the
    // confluence point, stiffness and sector limits of the previous call
    // (state carried between calls). Off: the geometry is solved to
    // convergence from the state alone (a pure right-hand side).
    bool lagged_bridle_iteration = false;
    // Reaction control acts (the listing forces TORQ=0.0 after its logic).
    bool reaction_control = true;
    // Eq. 87 with S_p in both terms; the listing multiplies C_Np by SP,
    // which is never set (zero).
    bool decelerator_normal_force_in_x = true;
    // The decelerator's weight at its own altitude, G(Z_p); the listing
    // uses the sea-level GR.
    bool decelerator_weight_local_gravity = true;
    // The decelerator's dynamic pressure from the density at Z_p; the
    // listing uses the forebody's density for both bodies.
    bool decelerator_density_local = true;
    // DENSM computed in single precision as listed.
    bool single_precision_atmosphere = false;
    // The listing's rounded constants (57.2958 deg/rad, pi = 3.1415927, ...).
    bool legacy_constants = false;
    // KBL and KBT (eqs. 119-120) from the current, stretched bridle; the
    // listing computes them once from the unstretched bridle.
    bool bridle_stiffness_follows_stretch = true;
    // The pitch-damping terms use the airspeed (relative wind); the listing
    // uses the inertial speed V (and divides by it).
    bool damping_uses_airspeed = true;

    // Per run, both sets: elastic suspension lines (the manual's CALL SUSPEN).
    bool elastic_suspension_lines = false;

    // Test-only idealisations (not reachable from decks): bridle legs that
    // do not stretch (K = 2 KS), and gravity uniform at GR.
    bool rigid_bridle_legs = false;
    bool uniform_gravity = false;

    static ModelOptions listing_1973();
    static ModelOptions manual();
    static ModelOptions for_set(EquationSet set);
};

// The switches a user can set by name (`--switch name=on|off`).
struct SwitchInfo {
    std::string_view name;
    bool ModelOptions::*member;
    std::string_view description;
};
const std::vector<SwitchInfo>& model_switches();
// Sets `name` to `value`; returns an error message, or nothing on success.
std::optional<std::string> set_switch(ModelOptions& options, std::string_view name, bool value);

std::string_view equation_set_name(EquationSet set);

}  // namespace paraload
