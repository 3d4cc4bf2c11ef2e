// Fixed-step RK4 against the riser's spring: the stability of classical
// RK4 on the riser's axial mode (dynamics/riser_mode.hpp: the mode's
// stiffness and mass from a model or from one evaluation), and the
// accumulated-amplification test a fixed-step run applies
// (docs/numerics.md, "Fixed-step stability"). RK4 multiplies
// the mode by R(lambda DT) per step, R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24;
// for the undamped mode |R| <= 1 while omega DT <= 2 sqrt 2 = 2.83.
#pragma once

#include <complex>

#include "paraload/dynamics/riser_mode.hpp"

namespace paraload {

// |R(z)| of classical fourth-order Runge-Kutta.
double rk4_amplification(std::complex<double> z);
// The larger |R(lambda dt)| over the mode's two eigenvalues.
double rk4_mode_amplification(const RiserMode& mode, double dt);
// The largest step at which RK4 does not amplify the mode (|R| <= 1 for
// every smaller step); infinity for a mode without stiffness.
double rk4_largest_stable_step(const RiserMode& mode);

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
    // |R| at the last taut state fed.
    double last_amplification() const;

  private:
    double limit_;
    double accumulated_ = 1.;
    double last_ = 0.;
    // A clearly damped last mode (A left at 1): |R| formed only if asked for.
    bool last_pending_ = false;
    RiserMode last_mode_{};
    double last_dt_ = 0.;
};

}  // namespace paraload
