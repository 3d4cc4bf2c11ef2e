// Gravity over a spherical planet, G = GR (R / (R + Z))^2, with the
// listing's GR = 32.17 ft/s^2 = 9.8054160 m/s^2 and R = 20926435 ft =
// 6378377 m.
#include "paraload/atmosphere/gravity.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace paraload {
namespace {

TEST(Gravity, SeaLevelIsGR) {
    // 32.17 ft/s^2 * 0.3048 = 9.805416 m/s^2.
    EXPECT_DOUBLE_EQ(gravity_at(0.0), 9.8054160);
    EXPECT_DOUBLE_EQ(kSeaLevelGravity, 32.17 * 0.3048);
}

TEST(Gravity, InverseSquareAtTheSampleAltitude) {
    // The sample starts at Z = 20000 ft = 6096 m:
    // G = 9.8054160 (6378377 / 6384473)^2 = 9.786700 m/s^2.
    const double expected = 9.8054160 * std::pow(6378377.0 / (6378377.0 + 6096.0), 2);
    EXPECT_NEAR(gravity_at(6096.0), expected, 1e-12);
    EXPECT_NEAR(gravity_at(6096.0), 9.786700, 1e-6);
    // Weaker with altitude, stronger below sea level.
    EXPECT_LT(gravity_at(6096.0), gravity_at(0.0));
    EXPECT_GT(gravity_at(-100.0), gravity_at(0.0));
}

TEST(Gravity, PotentialIsZeroAtSeaLevelAndItsDerivativeIsG) {
    EXPECT_EQ(gravity_potential(0.0), 0.0);
    // Central difference with h = 1 m: truncation h^2/6 |G''| ~ 2e-13 (G'' =
    // 6 GR / R^2 = 1.4e-12 /m^2), rounding eps * Phi / h ~ 1e-10 at 100 km.
    const double h = 1.0;
    for (double z : {0.0, 6096.0, 30000.0, 100000.0}) {
        const double fd = (gravity_potential(z + h) - gravity_potential(z - h)) / (2 * h);
        EXPECT_NEAR(fd, gravity_at(z), 1e-8) << "z = " << z;
    }
    // Near the surface it is g z: at 10 m, 98.054 J/kg to 1.5e-6 relative
    // (the correction is z / R).
    EXPECT_NEAR(gravity_potential(10.0), 98.054160, 98.05416 * 2e-6);
}

}  // namespace
}  // namespace paraload
