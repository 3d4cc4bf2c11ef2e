// Fixed-step RK4 against the riser's spring: the stability of classical
// RK4 on the riser's axial mode, the mode's frequency from a model or from
// one evaluation, and the accumulated-amplification test a fixed-step run
// applies (docs/numerics.md, "Fixed-step stability").
//
// The riser is a spring K and dashpot C along LT. Linearised about a taut
// state, its mode is  x'' + C w x' + K w x = 0  with w = J M^-1 J^T the
// inverse of the mass the riser sees (J = dLT/dq over the six coordinates,
// M the mass matrix of eqs. 91 and 93: the forebody's c.g. offset couples
// X, Z and theta; the decelerator carries its added mass). RK4 multiplies
// the mode by R(lambda DT) per step, R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24;
// for the undamped mode |R| <= 1 while omega DT <= 2 sqrt 2 = 2.83.
#pragma once

#include <complex>

#include "paraload/dynamics/equations_of_motion.hpp"

namespace paraload {

struct RiserMode {
    double stiffness = 0;     // K [N/m]
    double damping = 0;       // C [N s/m]
    double inverse_mass = 0;  // J M^-1 J^T [1/kg]
    double omega() const;     // undamped angular frequency sqrt(K w) [rad/s]
};

// |R(z)| of classical fourth-order Runge-Kutta.
double rk4_amplification(std::complex<double> z);
// The larger |R(lambda dt)| over the mode's two eigenvalues.
double rk4_mode_amplification(const RiserMode& mode, double dt);
// The largest step at which RK4 does not amplify the mode (|R| <= 1 for
// every smaller step); infinity for a mode without stiffness.
double rk4_largest_stable_step(const RiserMode& mode);

// The riser's mode at an evaluated state (K of the bridle configuration in
// use, the decelerator's mass and inertia at that time). Meaningful while
// the riser is taut.
RiserMode riser_mode(const Model& m, const Evaluation& e);

// The stiffest mode the case can reach, for a check before the run: the
// largest line spring constant of the KKS table with the stiffest bridle
// (the larger of KBL, KBT, KH1, KH2; 2 KS with rigid legs), against the
// forebody's mass and the lightest decelerator (MP + the least MMA), both
// as point masses (the brief's sqrt(K_max (1/m + 1/m_p,min))).
RiserMode stiffest_riser_mode(const Model& m);

// The in-run test: A_n = max(1, A_{n-1} |R(lambda_n DT)|) over the taut
// accepted states, lambda_n from the mode there. A_n is how much the
// integrator has multiplied an error in the riser's oscillation since it
// last shrank; beyond `limit` the run has gone unstable.
class AmplificationMonitor {
  public:
    explicit AmplificationMonitor(double limit) : limit_(limit) {}
    // Feeds one accepted state; returns true when the limit is exceeded.
    bool add(const RiserMode& mode, bool taut, double dt);
    double accumulated() const { return accumulated_; }
    double last_amplification() const { return last_; }

  private:
    double limit_;
    double accumulated_ = 1.;
    double last_ = 0.;
};

}  // namespace paraload
