// The confluence-point iteration of SUBR (manual section III-2, end): the
// bridle legs (and, if elastic, the suspension lines) stretch under the riser
// tension, which moves the confluence points, which changes the riser's
// length, angle and tension; repeat until the pull-off angle settles.
//
// Two policies share one pass:
//  - lagged (1973): SUBR starts each call from the geometry, stiffness and
//    sector limits left by the previous call (TetherMemory, updated in
//    place) and stops when phi changes by no more than 0.0083 rad, after at
//    most 10 passes. In practice one pass: the bridle is stretched with the
//    tension of the previous call's geometry.
//  - converged (manual): the same equations solved as a fixed point in
//    the stretch of the legs (and suspension lines), from the unstretched
//    reference at every call, to 1e-9 m (the tension to ~1e-9 relative): a
//    function of the state alone.
#pragma once

#include <optional>

#include "paraload/case.hpp"
#include "paraload/dynamics/state.hpp"
#include "paraload/math/constants.hpp"
#include "paraload/tether/bridle_configuration.hpp"
#include "paraload/tether/bridle_geometry.hpp"
#include "paraload/tether/bridle_vector_form.hpp"
#include "paraload/tether/riser_kinematics.hpp"
#include "paraload/tether/suspension_lines.hpp"

namespace paraload {

struct TetherParams {
    Bridle bridle;
    SuspensionLines suspension;
    double riser_length = 0;                  // LTR
    double damping = 0;                       // C
    Table1D line_stiffness;                   // KKS against TTENS
    BridleStiffness unstretched_stiffness{};  // KBT, KBL of the unstretched bridle
    bool stiffness_follows_stretch = false;
    bool rigid_legs = false;
    bool elastic_suspension = false;
    bool listing_angles = true;
    AngleConstants k = AngleConstants::exact();
    // Formed by build_model() for the converged solve's first pass; formed
    // by the solve itself when absent or no longer `bridle`'s.
    std::optional<UnstretchedBridle> unstretched;
};

// SUBR's variables that survive from one call to the next.
struct TetherMemory {
    BridleGeometry bridle{};          // the last BRIDLE result
    SuspensionGeometry suspension{};  // the last SUSPEN result
    RiserEnds ends{};                 // ABAR, BBAR, LAM; APBAR, BPBAR, NUP
    double stiffness = 0;             // K
    double unstretched_length = 0;    // LT0
    double sector1 = 0, sector2 = 0;  // PHI1, PHI2
    BridleConfiguration configuration = BridleConfiguration::both_legs;
};

// The memory before the first call: unstretched bridle and lines, K = KSPKB.
TetherMemory initial_tether_memory(const TetherParams& p, const BridleGeometry& bridle,
                                   const SuspensionGeometry& suspension, double kspkb);

struct IterationPolicy {
    enum class Kind {
        // SUBR's loop: one pass at a time from the memory, phi against the
        // limits of the point in use, until phi settles within
        // `phi_tolerance` or `max_passes` run out.
        listing_1973,
        // A fixed point in the legs' (and lines') stretch, started from the
        // unstretched bridle and accelerated (Anderson), until the stretch
        // settles within `stretch_tolerance`; the configuration comes from
        // the pull's direction at the two-leg confluence point.
        converged,
    };
    Kind kind;
    double phi_tolerance;      // [rad] (listing)
    double stretch_tolerance;  // [m] (converged)
    int max_passes;
    // Converged, both legs taut, rigid suspension lines: Newton steps, the
    // first the linearised solution, the later ones exact
    // (stretch_newton_step.hpp); off, the plain map with Anderson
    // acceleration (the tests compare).
    bool newton = true;
    // With `newton`, a constant KS table: the last pass, once the Newton
    // steps have settled, by its first-order update from the pass before
    // instead of the map (converged_bridle.cpp, NewtonSettling); off, every
    // pass by the map (the tests compare).
    bool extrapolate_last_pass = true;
    static IterationPolicy listing_1973() {
        return {Kind::listing_1973, .0083, 0., 10, false, false};
    }
    static IterationPolicy converged() { return {Kind::converged, 0., 1e-9, 40, true, true}; }
};

struct TetherSolution {
    RiserKinematics riser{};
    RiserEnds ends{};
    double tension = 0;               // TENS
    double damping_force = 0;         // DAMP
    double stiffness = 0;             // K
    double line_stiffness = 0;        // KS
    double unstretched_length = 0;    // LT0
    double sector1 = 0, sector2 = 0;  // PHI1, PHI2
    BridleConfiguration configuration = BridleConfiguration::both_legs;
    int passes = 0;  // evaluations of the map (converged) or SUBR's passes
    // Converged: the last pass was the first-order update from the one
    // before (IterationPolicy::extrapolate_last_pass), not counted in `passes`.
    bool last_pass_first_order = false;
    bool converged = true;
    // Converged solve only: the riser pulls toward the body's side of the
    // attach points, where both legs would be taut on the other side of
    // the line between them, which the manual's bridle does not model.
    bool behind_bridle = false;
    bool tension_out_of_table = false;  // TENS beyond the KKS table
    // Converged solve with both legs taut: the angles the right-hand side
    // does not read are not formed (NaN) until complete_angles(): CHI, MU,
    // the confluence point's angle LAM (= NU), and PHI and the sector limits
    // SIG1, SIG2 (`sector1`, `sector2`), kept meanwhile as the sines and
    // cosines of `pull`. PHI's rate PHID is formed. pull_off_angle() and
    // sector_limit1/2() read PHI and the limits either way.
    bool angles_pending = false;
    // (The converged solve writes every member in place: a member added here
    // must be set there, TetherSolver.ConvergedSolveWritesEveryMember.)
    // The last pass's (pending); after a first-order last pass its
    // sin_sig12 and inv_ray_length are not formed (NaN).
    PullAngles pull{};
};

// Solves the riser at state `s`. `memory` is read and updated (lagged) or
// used as the starting point only (pass a copy of the reference).
// `decelerator` is the decelerator's state as the integrator holds it: under
// the lagged policy with elastic suspension lines the listing's SUSPEN moves
// the decelerator's c.g. (XP, ZP) so that its confluence point stays where
// the riser ends; nothing else writes to it.
TetherSolution solve_tether(const TetherParams& p, const State& s, const Attitudes& att,
                            TetherMemory& memory, const IterationPolicy& policy,
                            BodyState* decelerator);
// The same into `out` (the right-hand side's Evaluation keeps it: no copy).
void solve_tether(const TetherParams& p, const State& s, const Attitudes& att, TetherMemory& memory,
                  const IterationPolicy& policy, BodyState* decelerator, TetherSolution& out);

// Forms the angles a converged solution leaves pending (see
// TetherSolution::angles_pending) for the state `s` it was solved at,
// exactly as the solve formed them before it deferred them; nothing
// otherwise.
void complete_angles(const TetherParams& p, const State& s, TetherSolution& w);

// PHI and the sector limits PHI1, PHI2 of a solution, pending or not [rad]
// (atan2 of the kept sines and cosines: the values complete_angles() sets).
double pull_off_angle(const TetherSolution& w);
double sector_limit1(const TetherSolution& w);
double sector_limit2(const TetherSolution& w);

}  // namespace paraload
