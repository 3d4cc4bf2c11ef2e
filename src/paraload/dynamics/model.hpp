// The model: a case, the equations it runs with, and what follows from them
// once (the unstretched bridle and suspension geometry, KBT, KBL, KSPKB).
// Constant through a run; the right-hand side reads it and nothing else.
#pragma once

#include <optional>

#include "paraload/case.hpp"
#include "paraload/dynamics/initial_geometry_report.hpp"
#include "paraload/inflation/canopy_air_mass.hpp"
#include "paraload/inflation/deployment.hpp"
#include "paraload/inflation/opening_phases.hpp"
#include "paraload/model_options.hpp"
#include "paraload/tether/bridle_geometry.hpp"
#include "paraload/tether/suspension_lines.hpp"
#include "paraload/tether/tether_solver.hpp"

namespace paraload {

struct Model {
    Case input;  // SI; under legacy constants its angles are re-expressed as deg/57.2958
    ModelOptions options;
    AngleConstants k;
    TetherParams tether;
    BridleGeometry bridle;               // unstretched (BRIDLE's first call)
    SuspensionGeometry suspension;       // unstretched (SUSPEN's first call)
    BridleStiffness bridle_stiffness{};  // KBT, KBL of the unstretched bridle
    double kspkb = 0;                    // K printed in the initial geometry
    double kspkh1 = 0, kspkh2 = 0;       // with KKS(1)
    TetherMemory reference;              // SUBR's variables before the first call
    // Whether each body's four coefficient tables share one grid, so one
    // cell look-up serves them (aerodynamic_coefficients()).
    bool forebody_tables_share_grid = false;
    bool decelerator_tables_share_grid = false;
    // Inflation by stages (case.decelerator.opening), when chosen: the
    // equations of motion take the decelerator's area, added mass and
    // inertia from it and the opening's state instead of the table. The
    // drivers' armed events refer to `opening`: a Model is not copied while
    // it runs.
    std::optional<OpeningSequence> opening;
    CanopyShape opening_shape;
    // The pack's deployment to line stretch (decelerator.opening.start =
    // "pack_release"; dynamics/deployment_phase.hpp): the canopy's mass is
    // the decelerator's, the payout to line stretch the riser's length plus
    // the confluence point's distance from the decelerator's c.g.
    std::optional<Deployment> deployment;
    // The decelerator's pitch less the line's angle at line stretch: the
    // confluence point's angle off the decelerator's axis, atan2(BPBAR,
    // APBAR + LTR) [rad].
    double deployment_pitch_offset = 0;
};

// Throws InputError (the problems of validate_case()) for a case that would
// not validate.
Model build_model(const Case& c, const ModelOptions& options);

// BRIDLE's initial printout.
InitialGeometryReport initial_geometry_report(const Model& m);

}  // namespace paraload
