// Speed, relative wind, Mach number, dynamic pressure, flight-path angle and
// angle of attack of a body (SUBR).
#include "paraload/dynamics/flight_condition.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace paraload {
namespace {

// The sample at T = 0: V = 615 ft/s = 187.452 m/s, GAM = -76 deg, THE = 90 deg,
// RHO = 0.6531 (printed), the decelerator at THEP = GAMP = -76 deg.
constexpr double kV = 187.452, kRho = 0.6531, kSound = 316.0;

// flight_condition() with the pitch's sine and cosine, as the equations of
// motion pass them.
FlightCondition condition(const BodyState& b, double gust, double rho, double sound,
                          const AngleConstants& k, bool listing) {
    return flight_condition(b, std::sin(b.pitch), std::cos(b.pitch), gust, rho, sound, k, listing);
}

BodyState body(double pitch, double gamma, double speed) {
    BodyState b;
    b.pitch = pitch;
    b.x_rate = speed * std::cos(gamma);
    b.z_rate = speed * std::sin(gamma);
    return b;
}

TEST(FlightCondition, SampleForebodyAtTimeZero) {
    // alpha = theta - gamma = 90 - (-76) = 166 deg (printed ALPHA 166.00);
    // q = rho V^2 / 2 = 0.5 * 0.6531 * 187.452^2 = 11474.40 N/m^2.
    const double q = 0.5 * kRho * kV * kV;
    {
        const double d = 1.0 / 57.2958;  // the listing's degrees
        const FlightCondition f = condition(body(90 * d, -76 * d, kV), 0.0, kRho, kSound,
                                            AngleConstants::listing_1973(), true);
        EXPECT_NEAR(f.alpha / d, 166.00, 0.005);
        EXPECT_NEAR(flight_path_angle(body(90 * d, -76 * d, kV)) / d, -76.0, 1e-9);
        EXPECT_NEAR(f.dynamic_pressure, q, 1e-9 * q);
        EXPECT_NEAR(f.dynamic_pressure, 11474.40, 0.01);
        EXPECT_NEAR(f.speed, kV, 1e-12);
        EXPECT_NEAR(f.mach, kV / kSound, 1e-12);
    }
    {
        const double d = std::numbers::pi / 180.0;
        const FlightCondition f =
            condition(body(90 * d, -76 * d, kV), 0.0, kRho, kSound, AngleConstants::exact(), false);
        EXPECT_NEAR(f.alpha / d, 166.0, 1e-10);
        EXPECT_NEAR(f.dynamic_pressure, q, 1e-9 * q);
    }
}

TEST(FlightCondition, DeceleratorAlongItsPathListingConstantsGiveATinyNegativeAlpha) {
    // THEP = GAMP = -76 deg: ALPP = (6.283185 + THEP) - (ANGP + 6.2831854)
    // = -4e-7 rad: the manual prints ALPHAP -0.00 at T = 0.
    const double d = 1.0 / 57.2958;
    const FlightCondition f = condition(body(-76 * d, -76 * d, kV), 0.0, kRho, kSound,
                                        AngleConstants::listing_1973(), true);
    EXPECT_LT(f.alpha, 0.0);
    EXPECT_NEAR(f.alpha, 6.283185 - 6.2831854, 1e-12);
}

TEST(FlightCondition, DeceleratorAlongItsPathExactConstantsGiveZeroAlpha) {
    const double d = std::numbers::pi / 180.0;
    const FlightCondition f =
        condition(body(-76 * d, -76 * d, kV), 0.0, kRho, kSound, AngleConstants::exact(), false);
    // theta - atan2(V sin g, V cos g): zero, to at most one rounding of atan2.
    EXPECT_NEAR(f.alpha, 0.0, 1e-15);
}

TEST(FlightCondition, GustChangesAirspeedAndAlphaButNotVOrGamma) {
    // A 20 m/s horizontal gust VG: the relative wind is (XD - VG, ZD).
    const double d = std::numbers::pi / 180.0;
    const BodyState b = body(90 * d, -76 * d, kV);
    const AngleConstants k = AngleConstants::exact();
    const FlightCondition calm = condition(b, 0.0, kRho, kSound, k, false);
    const FlightCondition gust = condition(b, 20.0, kRho, kSound, k, false);
    EXPECT_EQ(gust.speed, calm.speed);
    // XD = 187.452 cos(-76 deg) = 45.349; XD - VG = 25.349; ZD = -181.884.
    const double u = b.x_rate - 20.0;
    const double w = std::hypot(u, b.z_rate);
    EXPECT_NEAR(gust.airspeed, w, 1e-12);
    EXPECT_NEAR(gust.airspeed, 183.642, 1e-3);
    EXPECT_NEAR(gust.mach, w / kSound, 1e-12);
    EXPECT_NEAR(gust.dynamic_pressure, 0.5 * kRho * w * w, 1e-8);
    // alpha = 90 deg - atan2(ZD, XD - VG) = 90 + 82.066 = 172.066 deg.
    EXPECT_NEAR(gust.alpha, 90 * d - std::atan2(b.z_rate, u), 1e-12);
    EXPECT_NEAR(gust.alpha / d, 172.066, 1e-3);
    EXPECT_LT(gust.airspeed, calm.airspeed);
}

TEST(FlightCondition, ZeroSpeedIsFinite) {
    const BodyState b = body(0.3, 0.0, 0.0);
    for (bool listing : {true, false}) {
        const AngleConstants k = listing ? AngleConstants::listing_1973() : AngleConstants::exact();
        const FlightCondition f = condition(b, 0.0, kRho, kSound, k, listing);
        EXPECT_EQ(f.speed, 0.0);
        EXPECT_EQ(f.airspeed, 0.0);
        EXPECT_EQ(f.mach, 0.0);
        EXPECT_EQ(f.dynamic_pressure, 0.0);
        EXPECT_TRUE(std::isfinite(flight_path_angle(b)));
        EXPECT_TRUE(std::isfinite(f.alpha));
    }
}

}  // namespace
}  // namespace paraload

namespace paraload {
namespace {

TEST(FlightCondition, FlightPathAngleIsTheInertialVelocitysDirection) {
    // GAM, formed for the printout only: atan2(ZD, XD) exactly, as SUBR
    // formed it at every call, whatever the gust.
    for (const double gamma : {-76., 0., 30., 179., -179.}) {
        const BodyState b = body(0.1, gamma * std::numbers::pi / 180., kV);
        EXPECT_EQ(flight_path_angle(b), std::atan2(b.z_rate, b.x_rate)) << gamma;
        EXPECT_NEAR(flight_path_angle(b), gamma * std::numbers::pi / 180., 1e-14);
    }
}

}  // namespace
}  // namespace paraload

namespace paraload {
namespace {

TEST(FlightCondition, ManualAlphaFromTheRotatedWindIsThePitchLessTheWindAngleWrapped) {
    // One atan2 of the relative wind in body axes against theta -
    // atan2(ZD, u) wrapped by remainder: the same angle, to a few roundings
    // (1e-15 rad at these magnitudes), including attitudes and winds where
    // the difference wraps past +-pi.
    const AngleConstants k = AngleConstants::exact();
    const double d = std::numbers::pi / 180.0;
    for (const double pitch : {-179.9, -120., -76., 0., 45., 90., 166., 179.9, 350.}) {
        for (const double gamma : {-179.9, -90., -76., -1., 0., 30., 90., 179.9}) {
            BodyState b = body(pitch * d, gamma * d, kV);
            const double gust = 12.5;
            const FlightCondition f = condition(b, gust, kRho, kSound, k, false);
            const double reference =
                std::remainder(b.pitch - std::atan2(b.z_rate, b.x_rate - gust), 2 * k.pi);
            // Near +-pi either end of the interval is the same angle.
            double diff = f.alpha - reference;
            if (diff > k.pi) diff -= 2 * k.pi;
            if (diff < -k.pi) diff += 2 * k.pi;
            EXPECT_NEAR(diff, 0.0, 4e-15) << pitch << " " << gamma;
            EXPECT_LE(std::fabs(f.alpha), k.pi) << pitch << " " << gamma;
        }
    }
}

TEST(FlightCondition, ManualAlphaWithoutRelativeWindIsTheWrappedPitch) {
    // theta - atan2(0, 0) = theta: not 0 or +-pi from atan2 of a zero
    // vector (the gust cancels the horizontal speed exactly).
    const AngleConstants k = AngleConstants::exact();
    for (const double pitch : {-3.0, -0.3, 0.0, 0.3, 3.0, 7.0}) {
        BodyState b;
        b.pitch = pitch;
        b.x_rate = 20.0;
        b.z_rate = 0.0;
        const FlightCondition f = condition(b, 20.0, kRho, kSound, k, false);
        EXPECT_EQ(f.alpha, std::remainder(pitch, 2 * k.pi)) << pitch;
    }
}

}  // namespace
}  // namespace paraload
