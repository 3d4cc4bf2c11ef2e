// Locating where a switching function changes sign, on an interval where
// the state is known continuously (a dense-output step), with TOMS 748
// (Alefeld, Potra & Shi 1995; boost/math/tools/toms748_solve.hpp): it
// keeps a bracket and converges superlinearly on a continuous function,
// and never worse than bisection on a discontinuous one.
#pragma once

#include <cmath>
#include <cstdint>

#include <boost/math/tools/toms748_solve.hpp>

namespace paraload {

struct SignChange {
    double before;  // the last time found on the starting side
    double after;   // the first time found on the other side (after - before <= tol)
    long calls;     // evaluations of g the search made
};

// g(a) = ga and g(b) = gb have opposite signs, or gb == 0 (the sign of ga
// is "before"). Returns a bracket [before, after] of width <= tol, a <
// before <= after <= b, g(before) on ga's side and g(after) not.
template <typename G>
SignChange locate_sign_change(G&& g, double a, double b, double ga, double gb, double tol) {
    SignChange out{a, b, 0};
    if (!(b > a) || gb == 0. || b - a <= tol) return out;
    constexpr double kTiny = 1e-300;
    const bool positive_before = ga > 0.;
    auto f = [&](double t) {
        ++out.calls;
        const double v = g(t);
        // Zero counts as the other side, so the bracket's ends stay strict.
        if (v == 0.) return positive_before ? -kTiny : kTiny;
        return v;
    };
    std::uintmax_t iterations = 200;
    const auto r = boost::math::tools::toms748_solve(
        f, a, b, ga, gb, [tol](double lo, double hi) { return hi - lo <= tol; }, iterations);
    out.before = r.first;
    out.after = r.second;
    return out;
}

// The same for a switching function of the state, g(x), over a step's
// dense output x(t) = state_at(t) (a stepper's state_at, a Segment's at):
// generic in the state type, which only g and state_at see.
template <typename StateAt, typename G>
SignChange locate_state_sign_change(StateAt&& state_at, G&& g, double a, double b, double ga,
                                    double gb, double tol) {
    return locate_sign_change([&](double t) { return g(state_at(t)); }, a, b, ga, gb, tol);
}

}  // namespace paraload
