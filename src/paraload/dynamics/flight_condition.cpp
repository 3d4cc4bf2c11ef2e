#include "paraload/dynamics/flight_condition.hpp"

#include <cmath>

namespace paraload {

FlightCondition flight_condition(const BodyState& b, double vg, double rho, double vs,
                                 const AngleConstants& k, bool listing_angles) {
    FlightCondition f;
    const double u = b.x_rate - vg;
    const double w2 = u * u + b.z_rate * b.z_rate;
    f.speed = std::sqrt(b.x_rate * b.x_rate + b.z_rate * b.z_rate);
    f.airspeed = std::sqrt(w2);
    f.mach = f.airspeed / vs;
    f.dynamic_pressure = .5 * rho * w2;
    const double wind = std::atan2(b.z_rate, u);
    if (listing_angles) {
        const double ang = wind < 0.0 ? wind + k.two_pi_wind : wind;
        f.alpha = (k.two_pi_attitude + b.pitch) - ang;
        if (f.alpha > k.pi) f.alpha = f.alpha - k.two_pi_attitude;
    } else {
        f.alpha = std::remainder(b.pitch - wind, 2 * k.pi);
    }
    return f;
}

}  // namespace paraload
