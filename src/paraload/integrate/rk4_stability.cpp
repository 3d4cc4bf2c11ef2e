#include "paraload/integrate/rk4_stability.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace paraload {

double rk4_amplification(std::complex<double> z) {
    return std::abs(1. + z * (1. + z * (0.5 + z * (1. / 6. + z / 24.))));
}

double rk4_mode_amplification(const RiserMode& mode, double dt) {
    // lambda^2 + C w lambda + K w = 0
    const double b = mode.damping * mode.inverse_mass;
    const double c = mode.stiffness * mode.inverse_mass;
    const std::complex<double> root = std::sqrt(std::complex<double>(b * b - 4. * c, 0.));
    const std::complex<double> l1 = 0.5 * (-b + root), l2 = 0.5 * (-b - root);
    // An oscillating mode's eigenvalues are conjugates, and R of a conjugate
    // is the conjugate of R, to the last bit (each operation is symmetric in
    // the imaginary part's sign): one evaluation gives both.
    if (l2 == std::conj(l1)) return rk4_amplification(l1 * dt);
    return std::max(rk4_amplification(l1 * dt), rk4_amplification(l2 * dt));
}

double rk4_largest_stable_step(const RiserMode& mode) {
    const double w = mode.omega();
    const double rate = std::max(w, mode.damping * mode.inverse_mass);
    if (!(rate > 0.)) return std::numeric_limits<double>::infinity();
    // Scan omega dt upward to the first amplification, then bisect.
    double lo = 0., hi = 0.;
    for (double y = 0.01; y <= 8.; y += 0.01) {
        if (rk4_mode_amplification(mode, y / rate) > 1. + 1e-12) {
            hi = y / rate;
            break;
        }
        lo = y / rate;
    }
    if (hi == 0.) return lo;
    for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (rk4_mode_amplification(mode, mid) > 1. + 1e-12 ? hi : lo) = mid;
    }
    return lo;
}

namespace {

// Whether |R(lambda dt)| is below 1 - 1e-9 for both of the mode's
// eigenvalues, by real arithmetic (no complex square root, no hypot): the
// margin is far beyond the rounding of either this or
// rk4_mode_amplification(), so that the latter is below 1 too.
bool clearly_damped(const RiserMode& mode, double dt) {
    constexpr double kBelow = 1. - 1e-9;
    const double b = mode.damping * mode.inverse_mass;
    const double c = mode.stiffness * mode.inverse_mass;
    const double disc = b * b - 4. * c;
    auto real_r = [](double z) { return 1. + z * (1. + z * (0.5 + z * (1. / 6. + z / 24.))); };
    if (disc >= 0.) {
        const double root = std::sqrt(disc);
        return std::fabs(real_r(0.5 * (-b + root) * dt)) < kBelow &&
               std::fabs(real_r(0.5 * (-b - root) * dt)) < kBelow;
    }
    // The conjugate pair: |R| is the same for both.
    const double x = -0.5 * b * dt, y = 0.5 * std::sqrt(-disc) * dt;
    double re = 1. / 6. + x / 24., im = y / 24.;  // Horner's rule on complex z = x + iy
    for (const double add : {0.5, 1., 1.}) {
        const double r = x * re - y * im, i = x * im + y * re;
        re = add + r;
        im = i;
    }
    return re * re + im * im < kBelow * kBelow;
}

}  // namespace

bool AmplificationMonitor::add(const RiserMode& mode, bool taut, double dt) {
    if (!taut) return false;
    if (accumulated_ == 1. && limit_ >= 1. && clearly_damped(mode, dt)) {
        // A stays 1 whatever |R| is below 1; |R| is formed when asked for.
        last_mode_ = mode;
        last_dt_ = dt;
        last_pending_ = true;
        return false;
    }
    last_pending_ = false;
    last_ = rk4_mode_amplification(mode, dt);
    if (!std::isfinite(last_)) return false;
    accumulated_ = std::max(1., accumulated_ * last_);
    return accumulated_ > limit_;
}

double AmplificationMonitor::last_amplification() const {
    return last_pending_ ? rk4_mode_amplification(last_mode_, last_dt_) : last_;
}

}  // namespace paraload
