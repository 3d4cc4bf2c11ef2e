// The 1962 U.S. Standard Atmosphere as the listing's SUBROUTINE DENSM
// computes it: 22 layers in geopotential altitude, each with a linear
// temperature (or isothermal) law, pressure from the hydrostatic equation.
#pragma once

namespace paraload {

struct AtmosphereSample {
    double pressure;        // [N/m^2]
    double density;         // [kg/m^3]
    double speed_of_sound;  // [m/s]
    double temperature;     // [K]
};

// DENSM exactly as listed: REAL (single precision) arithmetic, its
// constants (3.28084 ft/m, 20855531 ft, 47.88025, .003483647, 20.04679).
AtmosphereSample densm_single_precision(double geometric_altitude_m);

// The same layers in double precision with the standard's defining
// constants (ft = 0.3048 m, r0 = 6356766 m, R = 8314.32/28.9644 J/(kg K),
// gamma = 1.4).
AtmosphereSample standard_atmosphere_1962(double geometric_altitude_m);

}  // namespace paraload
