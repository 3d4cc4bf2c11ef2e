// Gravity against altitude over a spherical planet: G = GR (R / (R + Z))^2.
#pragma once

#include "paraload/math/constants.hpp"

namespace paraload {

inline double gravity_at(double altitude_m) {
    const double r = kPlanetRadius / (altitude_m + kPlanetRadius);
    return kSeaLevelGravity * (r * r);
}

// Potential per unit mass of that field, zero at sea level: g R Z / (R + Z).
inline double gravity_potential(double altitude_m) {
    return kSeaLevelGravity * kPlanetRadius * altitude_m / (kPlanetRadius + altitude_m);
}

}  // namespace paraload
