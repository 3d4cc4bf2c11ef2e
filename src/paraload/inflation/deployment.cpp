#include "paraload/inflation/deployment.hpp"

#include <algorithm>
#include <cmath>

namespace paraload {

PackState released_pack(const Deployment& d, const AttachPoint& a, double ex, double ez) {
    return {a.x + d.initial_payout * ex, a.z + d.initial_payout * ez,
            a.x_rate + d.ejection_speed * ex, a.z_rate + d.ejection_speed * ez};
}

DeploymentRates deployment_rates(const Deployment& d, const PackState& p, const AttachPoint& a,
                                 double rho, double g, double wind_x) {
    DeploymentRates out;
    const double dx = p.x - a.x;
    const double dz = p.z - a.z;
    const double s = std::hypot(dx, dz);
    const double ex = dx / s;
    const double ez = dz / s;
    const double dvx = p.x_rate - a.x_rate;
    const double dvz = p.z_rate - a.z_rate;
    const double s_rate = ex * dvx + ez * dvz;
    const double mu = d.line_mass_per_length;
    out.payout_length = s;
    out.payout_rate = s_rate;
    out.pack_mass = d.canopy_mass + mu * std::max(d.line_length - s, 0.);
    out.paid_out_mass = mu * std::max(std::min(s, d.line_length) - d.initial_payout, 0.);

    // Payout only while the pack moves away: otherwise the line is slack.
    const double flow = s_rate > 0. ? mu * s_rate : 0.;
    const double brake = s_rate > 0. ? d.brake_force : 0.;
    out.on_forebody = {brake * ex + flow * dvx, brake * ez + flow * dvz};
    out.line_tension = brake + flow * s_rate;
    out.dissipation_rate = brake * s_rate + 0.5 * flow * (dvx * dvx + dvz * dvz);

    const double ax = p.x_rate - wind_x;
    const double az = p.z_rate;
    const double airspeed = std::hypot(ax, az);
    const double drag = 0.5 * rho * airspeed * (d.pack_drag_area + d.pilot_drag_area);
    const double m = out.pack_mass;
    out.derivative = {p.x_rate, p.z_rate, (-drag * ax - brake * ex) / m,
                      (-drag * az - brake * ez) / m - g};
    return out;
}

SnatchEstimate snatch_estimate(double m1, double m2, double v, double k, double c) {
    SnatchEstimate out;
    const double m = m1 * m2 / (m1 + m2);
    const double omega = std::sqrt(k / m);
    const double zeta = c / (2. * std::sqrt(k * m));
    out.damping_ratio = zeta;
    if (zeta >= 0.5) {
        // The tension's slope at line stretch, v (k - c^2 / m), is not positive.
        out.peak_tension = c * v;
        return out;
    }
    const double sigma = zeta * omega;
    const double omega_d = omega * std::sqrt(1. - zeta * zeta);
    const double theta =
        std::atan2(omega_d * (1. - 4. * zeta * zeta), zeta * omega * (3. - 4. * zeta * zeta));
    const double t = theta / omega_d;
    const double decay = std::exp(-sigma * t);
    const double x = v / omega_d * decay * std::sin(theta);
    const double x_rate =
        v / omega_d * decay * (omega_d * std::cos(theta) - sigma * std::sin(theta));
    out.time_to_peak = t;
    out.stretch_at_peak = x;
    out.peak_tension = k * x + c * x_rate;
    return out;
}

void SnatchLoad::start(double t) {
    *this = SnatchLoad{};
    started_ = true;
    start_ = t;
    time_ = t;
}

void SnatchLoad::observe(double t, double tension) {
    if (!started_ || closed_ || t < start_) return;
    if (tension >= peak_) {
        peak_ = tension;
        time_ = t;
    } else if (tension < peak_ * (1. - 1e-6)) {
        // A drop larger than rounding: a sample repeated at a step's start
        // (the dense output against the step's own state) must not close it.
        closed_ = true;
    }
}

}  // namespace paraload
