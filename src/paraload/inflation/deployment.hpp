// Deployment, lines first: the pack leaves the forebody (ejected at a speed,
// or pulled by a pilot chute) and pays out the riser and suspension lines
// until line stretch. The paid-out line is taken to lie taut behind the
// forebody and move with it; each element leaving the pack is brought from
// the pack's velocity to the forebody's, so the forebody is pulled by the
// brake force F_b (line ties, bag friction) plus the momentum flux
//   F = F_b e + mu s' (V_pack - V_attach),  e = attach point -> pack,
// while the pack feels -F_b e, its drag and its weight. Momentum is then
// conserved exactly; the energy lost is F_b s' + mu s' |V_pack - V_attach|^2 / 2
// (the inelastic pick-up of each element). At line stretch the canopy's
// mass, moving with the pack, is snatched through the riser's spring and
// dashpot (snatch_estimate for the two-mass closed form).
#pragma once

#include <string>
#include <vector>

#include "paraload/inflation/canopy_air_mass.hpp"

namespace paraload {

struct Deployment {
    double canopy_mass = 0;           // [kg] canopy, left in the pack at line stretch
    double line_mass_per_length = 0;  // mu [kg/m], riser and suspension lines
    double line_length = 0;           // L [m] riser + lines: the payout at line stretch
    double initial_payout = 0;        // l0 [m] > 0: attach point to pack at release
    double ejection_speed = 0;        // [m/s] of the pack relative to the forebody at release
    double brake_force = 0;           // F_b [N] resisting the payout while it pays out
    double pack_drag_area = 0;        // [m^2] of the pack
    double pilot_drag_area = 0;       // [m^2] of a pilot chute pulling the pack (0: none)
};

// Problems with the inputs, each naming its field; empty when usable.
std::vector<std::string> check_deployment(const Deployment& deployment);

// The deployment's states: the pack's motion (the payout length and rate
// follow from it and the attach point: the paid-out line is straight).
struct PackState {
    double x = 0;       // [m]
    double z = 0;       // [m], altitude
    double x_rate = 0;  // [m/s]
    double z_rate = 0;  // [m/s]
};

// The forebody's attach point (riser root), from the model's state.
using AttachPoint = PackState;

struct DeploymentRates {
    PackState derivative;         // d/dt of the pack's state
    PlaneForce on_forebody;       // the line's pull at the attach point [N]
    double payout_length = 0;     // s = |pack - attach| [m]
    double payout_rate = 0;       // s' [m/s]
    double pack_mass = 0;         // canopy + mu (L - s) [kg]
    double paid_out_mass = 0;     // mu (s - l0), moving with the forebody [kg]
    double line_tension = 0;      // F_b + mu s'^2 along the line at the forebody [N]
    double dissipation_rate = 0;  // F_b s' + mu s' |dV|^2 / 2 [W]
};

// The pack released at the attach point + l0 along `direction_x, direction_z`
// (a unit vector), moving at the attach point's velocity plus the ejection
// speed along it.
PackState released_pack(const Deployment& d, const AttachPoint& attach, double direction_x,
                        double direction_z);

// Rates while deploying (payout while s' > 0; with s' <= 0 the line is slack
// and the pack flies free). `wind_x` is the horizontal wind [m/s].
DeploymentRates deployment_rates(const Deployment& d, const PackState& pack,
                                 const AttachPoint& attach, double air_density, double gravity,
                                 double wind_x);

// The snatch of two masses joined at line stretch by a riser of stiffness k
// and damping c, separating at `relative_speed`: the reduced mass
// m = m1 m2 / (m1 + m2) obeys m x'' + c x' + k x = 0, x(0) = 0, x'(0) = v,
// and the tension k x + c x' peaks at
//   t* = atan2(omega_d (1 - 4 zeta^2), zeta omega (3 - 4 zeta^2)) / omega_d  (zeta < 1/2),
// or at t = 0 with c v (zeta >= 1/2). Valid until the riser goes slack.
struct SnatchEstimate {
    double peak_tension = 0;     // [N]
    double time_to_peak = 0;     // from line stretch [s]
    double stretch_at_peak = 0;  // [m]
    double damping_ratio = 0;    // zeta = c / (2 sqrt(k m)) [-]
};
SnatchEstimate snatch_estimate(double forebody_mass, double canopy_mass, double relative_speed,
                               double stiffness, double damping);

// The snatch load as an output: the riser tension's first peak after line
// stretch, from the tension sampled in time order (each accepted step's
// end, or finer on the dense output). The peak is the first local maximum:
// the recorder closes at the first sample below the running maximum (by
// more than 1e-6 of it, above rounding), so
// the inflation's later loads are not taken for the snatch.
class SnatchLoad {
  public:
    void start(double line_stretch_time);
    void observe(double t, double tension);
    bool started() const { return started_; }
    bool closed() const { return closed_; }
    double peak() const { return peak_; }                // [N]
    double time() const { return time_; }                // of the peak [s]
    double line_stretch_time() const { return start_; }  // [s]

  private:
    bool started_ = false;
    bool closed_ = false;
    double start_ = 0;
    double peak_ = 0;
    double time_ = 0;
};

}  // namespace paraload
