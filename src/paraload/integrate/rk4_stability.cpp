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

bool AmplificationMonitor::add(const RiserMode& mode, bool taut, double dt) {
    if (!taut) return false;
    last_ = rk4_mode_amplification(mode, dt);
    if (!std::isfinite(last_)) return false;
    accumulated_ = std::max(1., accumulated_ * last_);
    return accumulated_ > limit_;
}

}  // namespace paraload
