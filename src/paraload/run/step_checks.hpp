// The usual case of the checks both drivers make at every evaluation and
// every accepted state, answered with a few additions: the full checks
// (non_finite() in run_diagnostics.hpp, out_of_bounds() in run_limits.hpp),
// which name the quantity, run only when these say they may find one.
#pragma once

#include <cmath>

#include "paraload/dynamics/equations_of_motion.hpp"
#include "paraload/integrate/state_vector.hpp"
#include "paraload/run/run_limits.hpp"

namespace paraload::run_internal {

// Whether the quantities non_finite() names are all finite, tested
// together (no branch, no early exit).
inline bool checked_quantities_finite(const Evaluation& e) {
    const Acceleration& a = e.acceleration;
    const double v[] = {e.tether.tension, e.tether.damping_force, e.tether.riser.LT,
                        a.forebody.x,     a.forebody.z,           a.forebody.pitch,
                        a.decelerator.x,  a.decelerator.z,        a.decelerator.pitch};
    bool finite = true;
    for (const double x : v) finite &= std::isfinite(x);
    return finite;
}

// The first non-finite quantity of an evaluation, or nullptr (non_finite()).
inline const char* first_non_finite(const Evaluation& e) {
    return checked_quantities_finite(e) ? nullptr : non_finite(e);
}

// Whether RunDiagnostics::check() may report anything on an evaluation:
// the conditions it looks at (a table read past an end, the riser behind
// the bridle, a bridle iteration that did not converge). Keep in step with
// it; most evaluations have none of them.
inline bool may_need_diagnostic(const Evaluation& e) {
    return e.out_of_range != 0 || e.tether.behind_bridle || !e.tether.converged;
}

// Whether an accepted state may be beyond the physical bounds: out_of_bounds()'s
// test, without forming its message.
inline bool beyond_bounds(const StateVector& x, const Evaluation& e) {
    bool beyond = std::fabs(e.tether.tension) > kTensionBound;
    for (const double v : x) beyond = beyond || std::fabs(v) > kStateBound;
    return beyond;
}

}  // namespace paraload::run_internal
