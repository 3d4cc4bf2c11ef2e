// Which integrator a run uses, its tolerances, and what it reports about
// its work (docs/numerics.md).
//
// - rk4: classical fourth-order Runge-Kutta at the deck's fixed steps DT1,
//   DT2 (the 1973 listing sequence always uses it, with the listing's own
//   bookkeeping; under the pure sequence it is Boost.Odeint's runge_kutta4).
// - dopri5: Dormand-Prince 5(4) with step-size control and dense output,
//   every discontinuity of the right-hand side located and stepped to
//   (pure sequence only: the 1973 right-hand side keeps state between
//   calls, which rejected steps and event searches would corrupt).
// - ros34pw2: the Rosenbrock-W method ROS34PW2 (Rang & Angermann 2005;
//   linearly implicit, order 3, L-stable) with a differenced Jacobian and
//   the same events, rows and peak location as dopri5 (pure sequence only,
//   for the same reason). For runs whose step an explicit method's
//   stability holds (docs/numerics.md, "ros34pw2").
#pragma once

#include <atomic>

#include <optional>
#include <string>
#include <string_view>

#include "paraload/model_options.hpp"

namespace paraload {

enum class IntegrationMethod { rk4, dopri5, ros34pw2 };

struct IntegratorSettings {
    IntegrationMethod method = IntegrationMethod::rk4;

    // dopri5 and ros34pw2. The local error estimate of each step must satisfy, for
    // every component i of the packed state,
    //   |err_i| <= atol                             (positions [m], angles [rad])
    //   |err_i| <= atol + rtol * max(|v_i|, |v_i'|) (rates [m/s], [rad/s])
    // Positions get no relative part: they are measured from an arbitrary
    // origin (Z = 6096 m would otherwise allow metres of riser-stretch error).
    double rtol = 1e-6;
    double atol = 1e-6;
    double max_step = 1.0;      // [s]; 0: no limit
    double initial_step = 0.;   // [s]; 0: Hairer's starting-step estimate
    double min_step = 1e-12;    // [s]; a smaller step stops the run (step-size underflow)
    long max_steps = 50000000;  // accepted + rejected; more stops the run
    // Run limits shared by every integrator. `stop_request`, when set (by a
    // signal handler, or a caller on another thread), ends the run at its
    // next step with EndReason::interrupted. `max_evaluations` bounds the
    // right-hand-side evaluations (0: the documented default budget); past it
    // the run stops as a numerical failure naming the time and the cause.
    const std::atomic<bool>* stop_request = nullptr;
    long max_evaluations = 0;
    // Events (riser slack/taut, bridle configuration, reaction control,
    // ground) are bracketed on the dense output to this width [s].
    double event_time_tolerance = 1e-9;
    // Locate each maximum of the riser tension that may be the run's peak
    // on the dense output (a few evaluations each); otherwise the peak is
    // the largest at a step end, event or printed row.
    bool locate_peak_tension = true;
    // ros34pw2 only: a differenced Jacobian is reused for at most this many
    // accepted steps (and refreshed after a rejected step or an event).
    long jacobian_age = 8;

    // rk4 only: the riser's stability (docs/numerics.md, "Fixed-step
    // stability"). Before the run, a warning when the stiffest riser mode
    // the case can reach (largest spring constant, lightest decelerator) is
    // beyond RK4's stability limit at DT1 or DT2. During the run, at every
    // taut accepted state, the riser mode's amplification per step |R| is
    // accumulated (A = max(1, A |R|)); once A exceeds `amplification_limit`
    // the run has gone unstable: `stop` ends it (fatal "rk4-unstable",
    // naming the time, omega DT and the DT to use), `warn` reports it once
    // (warning "rk4-unstable") and goes on, `off` does neither check.
    enum class Rk4Stability { off, warn, stop };
    Rk4Stability rk4_stability = Rk4Stability::stop;
    double amplification_limit = 10.;

    static IntegratorSettings rk4(Rk4Stability stability = Rk4Stability::stop) {
        IntegratorSettings s;
        s.rk4_stability = stability;
        return s;
    }
    static IntegratorSettings dopri5(double rtol, double atol, double max_step = 1.0) {
        IntegratorSettings s;
        s.method = IntegrationMethod::dopri5;
        s.rtol = rtol;
        s.atol = atol;
        s.max_step = max_step;
        return s;
    }
    static IntegratorSettings ros34pw2(double rtol, double atol, double max_step = 1.0) {
        IntegratorSettings s = dopri5(rtol, atol, max_step);
        s.method = IntegrationMethod::ros34pw2;
        return s;
    }
};

// The recommended settings for a model: rk4 for the 1973 listing sequence
// (lagged bridle iteration), dopri5 at rtol = atol = 1e-6 otherwise: the
// peak tension and the ground contact far inside 0.1 % of converged for a
// few more evaluations than the loosest tolerance that stays within it
// (measured in docs/numerics.md, "Convergence study").
IntegratorSettings default_integrator(const ModelOptions& options);

// Why these settings cannot run this model (dopri5 with the listing
// sequence, non-positive tolerances, ...), or nothing.
std::optional<std::string> integrator_problem(const IntegratorSettings& s,
                                              const ModelOptions& options);

std::string_view method_name(IntegrationMethod m);  // "rk4", "dopri5", "ros34pw2"
std::optional<IntegrationMethod> parse_method(std::string_view name);

// What a run's integration cost (the --stats data).
struct IntegratorStats {
    IntegrationMethod method = IntegrationMethod::rk4;
    long accepted_steps = 0;
    long rejected_steps = 0;  // adaptive: error too large, or a non-finite stage
    // Right-hand-side evaluations, all of them and by purpose (the parts
    // add up to `evaluations`, which equals RunResult::rhs_evaluations).
    long evaluations = 0;
    long step_evaluations = 0;      // the integrator's stages (and the initial one)
    long event_evaluations = 0;     // locating events on the dense output
    long peak_evaluations = 0;      // locating the peak tension
    long print_evaluations = 0;     // printed blocks
    long jacobian_evaluations = 0;  // ros34pw2: differencing the Jacobian (one per state component)
    long events = 0;                // RunResult::events.size()
    double smallest_step = 0;       // [s], accepted steps (0 if none)
    double largest_step = 0;        // [s]
    double wall_time = 0;           // [s], run_case from start to end
};

}  // namespace paraload
