#include "paraload/inflation/deployment.hpp"

#include <algorithm>
#include <cmath>

namespace paraload {

std::vector<std::string> check_deployment(const Deployment& d) {
    std::vector<std::string> p;
    auto at_least = [&](double v, double low, bool strict, const char* what) {
        if (!std::isfinite(v) || (strict ? !(v > low) : !(v >= low))) p.push_back(what);
    };
    at_least(d.canopy_mass, 0., true, "canopy_mass: a mass > 0 kg is expected");
    at_least(d.line_mass_per_length, 0., false,
             "line_mass_per_length: a mass per length >= 0 kg/m is expected");
    at_least(d.initial_payout, 0., true, "initial_payout: a distance > 0 m is expected");
    if (std::isfinite(d.line_length) && std::isfinite(d.initial_payout) &&
        !(d.line_length > d.initial_payout))
        p.push_back("line_length: longer than initial_payout is expected (m)");
    at_least(d.ejection_speed, 0., false, "ejection_speed: a speed >= 0 m/s is expected");
    at_least(d.brake_force, 0., false, "brake_force: a force >= 0 N is expected");
    at_least(d.pack_drag_area, 0., false, "pack_drag_area: a drag area >= 0 m^2 is expected");
    at_least(d.pilot_drag_area, 0., false, "pilot_drag_area: a drag area >= 0 m^2 is expected");
    return p;
}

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
