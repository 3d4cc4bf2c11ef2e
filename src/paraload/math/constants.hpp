// Angle constants. The 1973 listing writes its constants to 7-8 digits and
// not always the same way (the angle-of-attack wrap adds 6.2831854 to one
// angle and 6.283185 to the other); under `legacy_constants` paraload uses
// them as listed, because they decide the sign of near-zero printed values.
#pragma once

#include <numbers>

namespace paraload {

struct AngleConstants {
    double degrees_per_radian;  // 57.2958
    double pi;                  // 3.1415927 (ETA, SIG, AERO wrap tests)
    double half_pi;             // 1.5707963 (PHI, MU, NUP)
    double three_half_pi;       // 4.7123889 (PHI when B < 0)
    double two_pi_bridle;       // 6.28318531 (LAM1, LAM2, LAM0 wraps)
    double two_pi_wind;         // 6.2831854 (added to the wind angle)
    double two_pi_attitude;     // 6.283185 (added to the pitch angle, and the alpha wrap)

    static constexpr AngleConstants exact() {
        constexpr double pi = std::numbers::pi;
        return {180.0 / pi, pi, pi / 2, 3 * pi / 2, 2 * pi, 2 * pi, 2 * pi};
    }
    static constexpr AngleConstants listing_1973() {
        return {57.2958, 3.1415927, 1.5707963, 4.7123889, 6.28318531, 6.2831854, 6.283185};
    }
};

// Sea-level gravity and planet radius of the listing (32.17 ft/s^2 and
// 20926435 ft, the values in its comment cards).
inline constexpr double kSeaLevelGravity = 9.8054160;  // GR [m/s^2]
inline constexpr double kPlanetRadius = 6378377.0;     // R  [m]

}  // namespace paraload
