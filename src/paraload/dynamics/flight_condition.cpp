#include "paraload/dynamics/flight_condition.hpp"

#include <cmath>

namespace paraload {

FlightCondition flight_condition(const BodyState& b, double sin_pitch, double cos_pitch, double vg,
                                 double rho, double vs, const AngleConstants& k,
                                 bool listing_angles) {
    FlightCondition f;
    const double u = b.x_rate - vg;
    const double w2 = u * u + b.z_rate * b.z_rate;
    f.speed = std::sqrt(b.x_rate * b.x_rate + b.z_rate * b.z_rate);
    f.airspeed = std::sqrt(w2);
    f.mach = f.airspeed / vs;
    f.dynamic_pressure = .5 * rho * w2;
    if (listing_angles) {
        const double wind = std::atan2(b.z_rate, u);
        const double ang = wind < 0.0 ? wind + k.two_pi_wind : wind;
        f.alpha = (k.two_pi_attitude + b.pitch) - ang;
        if (f.alpha > k.pi) f.alpha = f.alpha - k.two_pi_attitude;
    } else if (w2 == 0.) {
        // No relative wind: alpha is the attitude, as theta - atan2(0, 0)
        // would give it (the rotated wind below would give 0 or +-pi).
        f.alpha = std::remainder(b.pitch, 2 * k.pi);
    } else {
        // theta - atan2(ZD, u) as one angle: the relative wind turned into
        // body axes, already in [-pi, pi] (no remainder; the same angle to
        // a rounding or two).
        f.alpha =
            std::atan2(sin_pitch * u - cos_pitch * b.z_rate, cos_pitch * u + sin_pitch * b.z_rate);
    }
    return f;
}

}  // namespace paraload
