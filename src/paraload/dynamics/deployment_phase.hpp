// The run from the pack's release to line stretch (decelerator.opening.start
// = "pack_release", OpeningPhase::deploying; docs/inflation.md §7). The
// decelerator's six slots of the state hold the pack: its position and
// velocity, and for a pitch the direction of the paid-out line (plus the
// fixed angle of the riser's confluence point off the decelerator's axis),
// so that at line stretch the state is the 1973 start's geometry with the
// riser exactly at its unstretched length, and the model takes over with no
// jump. While deploying the tether is not solved: the line pulls the
// forebody at the riser's attach point with the brake force and the momentum
// flux of the line it picks up (inflation/deployment.hpp); the pack flies
// under its drag and weight.
#pragma once

#include "paraload/dynamics/model.hpp"
#include "paraload/dynamics/state.hpp"
#include "paraload/inflation/deployment.hpp"

namespace paraload {

struct Evaluation;

// The riser's attach point on the forebody (the bridle's unstretched
// confluence point A0BAR, B0BAR), its velocity, and its derivatives in the
// forebody's pitch: d(x, z)/d(theta).
struct AttachKinematics {
    AttachPoint point;
    double dx_dpitch = 0, dz_dpitch = 0;
};
AttachKinematics attach_kinematics(const Model& m, const BodyState& forebody);

// The deployment's quantities in an evaluation (active only while deploying).
struct DeploymentSample {
    bool active = false;
    double payout_length = 0;       // attach point to pack [m]
    double payout_rate = 0;         // [m/s]
    double pack_mass = 0;           // canopy and the lines still in the pack [kg]
    double line_tension = 0;        // F_b + mu s'^2 at the attach point [N]
    double pull_x = 0, pull_z = 0;  // the line's force on the forebody [N]
    AttachKinematics attach{};      // where it pulls
};

// The state at release: the forebody as given; the pack `initial_payout`
// behind the attach point along the decelerator's initial pitch, moving at
// the attach point's velocity plus the ejection speed away from it.
void place_released_pack(const Model& m, State& s);

// While deploying: fills `out.tether` (no tension solve: the straight line's
// geometry, TENS the line's tension), `out.deployment` and both bodies'
// accelerations. Reads from `out` the forebody's forces and mass matrix
// inputs evaluate() formed before (gravity, aerodynamics, torque, density,
// gust); `density` is the decelerator's (the pack's) air density.
void deployment_tether(const Model& m, const State& s, const Attitudes& att, double density,
                       Evaluation& out);
void deployment_accelerations(const Model& m, const State& s, Evaluation& out);

}  // namespace paraload
