#include "paraload/integrate/rk4_stability.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "paraload/tether/spring_law.hpp"

namespace paraload {

double RiserMode::omega() const {
    return std::sqrt(std::max(0., stiffness * inverse_mass));
}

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

RiserMode riser_mode(const Model& m, const Evaluation& e) {
    const RiserKinematics& r = e.tether.riser;
    const RiserLever lever = riser_lever(e.attitudes, e.tether.ends);
    const double lt = r.LT > 0. ? r.LT : 1.;
    // dLT/dq: X, Z, theta; Xp, Zp, theta_p
    const double j[6] = {-r.A / lt, -r.B / lt, (r.A * lever.DADTHE + r.B * lever.DBDTHE) / lt,
                         r.A / lt,  r.B / lt,  (r.A * lever.DADTHP + r.B * lever.DBDTHP) / lt};
    const Forebody& fb = m.input.forebody;
    const double mass = fb.mass;
    const Attitudes& att = e.attitudes;
    const double d13 = -mass * (fb.cg_lateral * att.cos_pitch + fb.cg_axial * att.sin_pitch);
    const double d23 = -mass * (fb.cg_lateral * att.sin_pitch - fb.cg_axial * att.cos_pitch);
    // M_f y = J_f, as solve_forebody() eliminates eq. 91
    const double pivot = fb.pitch_inertia - (d13 * d13 + d23 * d23) / mass;
    const double y_th = (j[2] - d13 * j[0] / mass - d23 * j[1] / mass) / pivot;
    const double y_x = (j[0] - d13 * y_th) / mass;
    const double y_z = (j[1] - d23 * y_th) / mass;
    const double forebody = j[0] * y_x + j[1] * y_z + j[2] * y_th;
    const double mp = e.decel_mass;
    const double decelerator =
        (j[3] * j[3] + j[4] * j[4]) / mp + j[5] * j[5] / e.inflation.pitch_inertia;
    return {e.tether.stiffness, m.input.riser.damping, forebody + decelerator};
}

RiserMode stiffest_riser_mode(const Model& m) {
    const Case& c = m.input;
    double kb = std::numeric_limits<double>::infinity();
    if (!m.options.rigid_bridle_legs)
        kb = std::max({m.bridle_stiffness.longitudinal, m.bridle_stiffness.transverse,
                       c.bridle.leg1_stiffness, c.bridle.leg2_stiffness});
    double k = 0.;
    for (double ks : c.riser.spring_constant.y) k = std::max(k, system_stiffness(ks, kb));
    double added = 0.;
    const auto& ma = c.decelerator.inflation.added_mass;
    if (!ma.empty()) added = *std::min_element(ma.begin(), ma.end());
    const double mp = c.decelerator.mass + std::max(0., added);
    return {k, c.riser.damping, 1. / c.forebody.mass + 1. / mp};
}

bool AmplificationMonitor::add(const RiserMode& mode, bool taut, double dt) {
    if (!taut) return false;
    last_ = rk4_mode_amplification(mode, dt);
    if (!std::isfinite(last_)) return false;
    accumulated_ = std::max(1., accumulated_ * last_);
    return accumulated_ > limit_;
}

}  // namespace paraload
