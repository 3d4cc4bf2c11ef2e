// Each body's speed, the relative wind with the gust, Mach number, dynamic
// pressure and angle of attack (SUBR), and its flight-path angle.
#pragma once

#include <cmath>

#include "paraload/dynamics/state.hpp"
#include "paraload/math/constants.hpp"

namespace paraload {

struct FlightCondition {
    double speed;             // V, inertial [m/s]
    double airspeed;          // relative to the air moving at the gust VG [m/s]
    double mach;              // AM
    double dynamic_pressure;  // DYPR [N/m^2]
    double alpha;             // ALP: pitch minus the relative wind's angle [rad]
};

// `listing_angles`: the listing's one-shot wrap of alpha (+2 pi then -2 pi
// once if above pi), which only works for moderate attitudes; otherwise
// alpha is wrapped to [-pi, pi], formed from the relative wind in body
// axes with the pitch's sine and cosine (which the caller has already).
FlightCondition flight_condition(const BodyState& b, double sin_pitch, double cos_pitch,
                                 double gust, double density, double speed_of_sound,
                                 const AngleConstants& k, bool listing_angles);

// GAM = atan2(ZD, XD) [rad]: printed only, so formed where a row is built
// (build_print_record), not at every evaluation.
inline double flight_path_angle(const BodyState& b) {
    return std::atan2(b.z_rate, b.x_rate);
}

}  // namespace paraload
