// Each body's speed, the relative wind with the gust, Mach number, dynamic
// pressure, flight-path angle and angle of attack (SUBR).
#pragma once

#include "paraload/dynamics/state.hpp"
#include "paraload/math/constants.hpp"

namespace paraload {

struct FlightCondition {
    double speed;             // V, inertial [m/s]
    double airspeed;          // relative to the air moving at the gust VG [m/s]
    double mach;              // AM
    double dynamic_pressure;  // DYPR [N/m^2]
    double flight_path;       // GAM = atan2(ZD, XD) [rad]
    double alpha;             // ALP: pitch minus the relative wind's angle [rad]
};

// `listing_angles`: the listing's one-shot wrap of alpha (+2 pi then -2 pi
// once if above pi), which only works for moderate attitudes; otherwise
// alpha is wrapped to [-pi, pi].
FlightCondition flight_condition(const BodyState& b, double gust, double density,
                                 double speed_of_sound, const AngleConstants& k,
                                 bool listing_angles);

}  // namespace paraload
