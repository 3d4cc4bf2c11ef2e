// What ends a run besides its own end conditions, for both drivers: a stop
// request (IntegratorSettings::stop_request: EndReason::interrupted at the
// next step, everything recorded so far kept), the evaluation budget
// (IntegratorSettings::max_evaluations, 0 for kDefaultMaxEvaluations: a
// numerical failure "evaluation-budget" naming the time), and a state grown
// beyond physical bounds (a numerical failure "state-out-of-bounds" naming
// the quantity: no parachute case reaches them, so results past them are
// the integration's, not the model's).
#pragma once

#include <atomic>
#include <cmath>
#include <string>

#include "paraload/dynamics/equations_of_motion.hpp"
#include "paraload/integrate/integrator_settings.hpp"
#include "paraload/integrate/state_vector.hpp"
#include "paraload/run/run_diagnostics.hpp"

namespace paraload::run_internal {

// About a minute of evaluations at 0.5 us each: a hundred times the longest
// descents the examples run (600 s at DT = 1e-4 s under RK4 is 2.4e7).
inline constexpr long kDefaultMaxEvaluations = 100'000'000;

// |position| [m], |rate| [m/s], |angle| [rad] and |angular rate| [rad/s] of
// either body, and |TENS| [N], past which a run stops.
inline constexpr double kStateBound = 1e9;
inline constexpr double kTensionBound = 1e12;

inline long evaluation_budget(const IntegratorSettings& s) {
    return s.max_evaluations > 0 ? s.max_evaluations : kDefaultMaxEvaluations;
}

inline bool stop_requested(const IntegratorSettings& s) {
    return s.stop_request && s.stop_request->load(std::memory_order_relaxed);
}

// The first quantity of an accepted state (and its evaluation) beyond the
// bounds, as "Z = -1.5e+15 m", or empty.
inline std::string out_of_bounds(const State& s, const Evaluation& e) {
    static const char* const kNames[12] = {"X",  "Z",  "THE",  "XD",  "ZD",  "THED",
                                           "XP", "ZP", "THEP", "XPD", "ZPD", "THEPD"};
    static const char* const kUnits[12] = {"m", "m", "rad", "m/s", "m/s", "rad/s",
                                           "m", "m", "rad", "m/s", "m/s", "rad/s"};
    const StateVector x = pack(s);
    for (std::size_t i = 0; i < x.size(); ++i)
        if (std::fabs(x[i]) > kStateBound)
            return std::string(kNames[i]) + " = " + fmt(x[i]) + " " + kUnits[i];
    if (std::fabs(e.tether.tension) > kTensionBound)
        return "TENS = " + fmt(e.tether.tension) + " N";
    return {};
}

inline std::string out_of_bounds_message(const std::string& what) {
    return what + " is beyond the physical bounds a run may reach (" + fmt(kStateBound) +
           " in m, m/s, rad, rad/s; " + fmt(kTensionBound) +
           " N for the tension): the integration has diverged";
}

inline std::string budget_message(long budget) {
    return "the evaluation budget of " + std::to_string(budget) +
           " right-hand-side evaluations is spent (IntegratorSettings::max_evaluations)";
}

}  // namespace paraload::run_internal
