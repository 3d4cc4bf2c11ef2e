// The 1962 U.S. Standard Atmosphere (DENSM) against the standard's printed
// tables at the layer boundaries, continuity across the boundaries, and the
// single-precision DENSM against the double-precision version.
//
// The standard's tables are in geopotential altitude H; the functions take
// geometric altitude z = r0 H / (r0 - H), r0 = 6356766 m.
#include "paraload/atmosphere/standard_atmosphere_1962.hpp"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

namespace paraload {
namespace {

constexpr double kR0 = 6356766.0;  // [m], the standard's effective earth radius

double geometric(double geopotential_m) {
    return kR0 * geopotential_m / (kR0 - geopotential_m);
}

double rel(double a, double b) {
    return std::fabs(a - b) / std::fabs(b);
}

// One row of the standard's table. Each tolerance is ONE unit in the last
// printed digit: the table itself is rounded to half a unit, and DENSM's
// constants carry their own rounding -- its exponents B are about 7e-6 low
// relative to g0 M0 / (R* L) with the standard's constants (e.g. layer 0:
// 5.255886 against 9.80665 / (287.0531 * 0.0065) = 5.2559144), which moves
// its pressures up to ~1e-5 relative; at 32 km it gives 868.014 where the
// table prints 868.02.
struct Row {
    double H;             // geopotential altitude [m]
    double T, T_tol;      // [K]
    double p, p_tol;      // [Pa]
    double rho, rho_tol;  // [kg/m^3], 0 tolerance = not printed here
};

// U.S. Standard Atmosphere 1962, Table I (SI), at the layer bases.
const Row kRows[] = {
    {0.0, 288.15, 0.01, 101325.0, 1.0, 1.2250, 1e-4},
    {11000.0, 216.65, 0.01, 22632.0, 1.0, 0.36392, 1e-5},
    {20000.0, 216.65, 0.01, 5474.9, 0.1, 0.088035, 1e-6},
    {32000.0, 228.65, 0.01, 868.02, 0.01, 0.013225, 1e-6},
    {47000.0, 270.65, 0.01, 110.91, 0.01, 0.0014275, 1e-7},
    {52000.0, 270.65, 0.01, 59.00, 0.01, 0.0, 0.0},
    {61000.0, 252.65, 0.01, 18.21, 0.01, 0.0, 0.0},
    {79000.0, 180.65, 0.01, 1.0377, 1e-4, 0.0, 0.0},
};

// The single-precision DENSM adds its own constants to the budget: RHO =
// .003483647 P / T where 1/R = 28.9644 / 8314.32 = .0034836764 (-8.4e-6
// relative), 47.88025 lbf/ft^2 -> Pa (exact 47.880259), REAL arithmetic
// (~1e-7 per operation). 2.5e-5 relative covers them (measured up to 1.9e-5
// between 11 and 20 km).
constexpr double kSinglePrecisionBudget = 2.5e-5;

TEST(Atmosphere, DoublePrecisionMatchesTheStandardAtLayerBases) {
    for (const Row& r : kRows) {
        SCOPED_TRACE("H = " + std::to_string(r.H));
        const AtmosphereSample s = standard_atmosphere_1962(geometric(r.H));
        EXPECT_NEAR(s.temperature, r.T, r.T_tol);
        EXPECT_NEAR(s.pressure, r.p, r.p_tol);
        if (r.rho_tol > 0) {
            EXPECT_NEAR(s.density, r.rho, r.rho_tol);
        }
        // Equation of state with the standard's R = 8314.32 / 28.9644.
        EXPECT_NEAR(s.density, s.pressure / (8314.32 / 28.9644 * s.temperature), 1e-12 * s.density);
    }
}

TEST(Atmosphere, SinglePrecisionMatchesTheStandardAtLayerBases) {
    for (const Row& r : kRows) {
        SCOPED_TRACE("H = " + std::to_string(r.H));
        const AtmosphereSample s = densm_single_precision(geometric(r.H));
        EXPECT_NEAR(s.temperature, r.T, r.T_tol + kSinglePrecisionBudget * r.T);
        EXPECT_NEAR(s.pressure, r.p, r.p_tol + kSinglePrecisionBudget * r.p);
        if (r.rho_tol > 0) {
            EXPECT_NEAR(s.density, r.rho, r.rho_tol + kSinglePrecisionBudget * r.rho);
        }
    }
}

TEST(Atmosphere, SeaLevelSpeedOfSound) {
    // a0 = sqrt(1.4 * 287.0531 * 288.15) = 340.294 m/s; table: 340.29.
    EXPECT_NEAR(standard_atmosphere_1962(0.0).speed_of_sound, 340.29, 0.01);
    // DENSM: 20.04679 * sqrt(288.15) = 340.2944.
    EXPECT_NEAR(densm_single_precision(0.0).speed_of_sound, 340.29, 0.01);
}

TEST(Atmosphere, MidLayerFollowsTheStandardLapseRate) {
    // H = 5 km: T = 288.15 - 6.5 * 5 = 255.65 K exactly (linear in H);
    // p = 101325 (255.65 / 288.15)^5.255876 = 54019.9 Pa (table: 54020, i.e.
    // 5.4020E+4, printed to 5 digits).
    const AtmosphereSample s = standard_atmosphere_1962(geometric(5000.0));
    EXPECT_NEAR(s.temperature, 255.65, 0.01);
    EXPECT_NEAR(s.pressure, 54020.0, 2.0);
}

TEST(Atmosphere, MidLayerBetween61And79KmFollowsTheHydrostaticLaw) {
    // H = 70 km lies in the layer 61-79 km with L = -4.0 K/km from
    // T = 252.65 K, p = 18.2099 Pa (the layer base, checked above):
    //   T = 252.65 - 4.0 * 9 = 216.65 K
    //   p = 18.2099 (216.65 / 252.65)^(g0 M0 / (R* |L|))
    //     exponent = 9.80665 / (287.0531 * 0.004) = 8.54081
    //     p = 18.2099 * 0.857510^8.54081 = 18.2099 * 0.269033 = 4.8991 Pa.
    // This test found an OCR misreading: the listing's DENSM DATA B(7) reads
    // 3.540804; the exponent of this layer is 8.540804 (an OCR '3' for '8');
    // with 3.540804 the pressure at 70 km is 10.57 Pa and the layer's top
    // (79 km) comes out 5.35 times the next layer's base 1.0377 Pa.
    for (auto f : {&standard_atmosphere_1962, &densm_single_precision}) {
        const AtmosphereSample s = f(geometric(70000.0));
        EXPECT_NEAR(s.temperature, 216.65, 0.01);
        EXPECT_NEAR(s.pressure, 4.8991, 0.001);
    }
}

// The values just below and just above a layer base z_b (geometric):
// 0.1 mm either side, over which the smooth variation is below 2e-8 relative
// (density scale height > 6 km).
struct Sides {
    AtmosphereSample below, above;
};
Sides either_side(double z_b) {
    return {standard_atmosphere_1962(z_b - 1e-4), standard_atmosphere_1962(z_b + 1e-4)};
}

// Boundaries of the layers the standard tabulates above (11, 20, 32, 47,
// 52, 61, 79 km), as DENSM's HB places them [ft geopotential -> m]: the
// round-number H may lie a millimetre off (79 km = 259186.3517 ft, HB(8) =
// 259186.35 ft), more than the 0.1 mm probe.
const double kBoundaries[] = {36089.239 * 0.3048, 65616.798 * 0.3048, 104986.88 * 0.3048,
                              154199.48 * 0.3048, 170603.67 * 0.3048, 200131.23 * 0.3048,
                              259186.35 * 0.3048};

TEST(Atmosphere, TemperatureIsContinuousAcrossLayerBoundaries) {
    // T(H) of the standard is continuous by definition (piecewise linear);
    // each layer's A = L * ft / T_b should carry T_b to the next base to 8
    // digits. Relative jump < 1e-6.
    // (The double-precision standard uses A(1) = -0.0065 * 0.3048 / 288.15 =
    // -.68755856E-5; the listing's DENSM, kept for the 1973 equations because
    // the sample favours it, reads -.68755356E-5 and so ends the troposphere
    // at 216.6505 K, a 2.4e-6 jump: the single-precision check below allows it.)
    for (double H : kBoundaries) {
        SCOPED_TRACE("H = " + std::to_string(H));
        const Sides s = either_side(geometric(H));
        EXPECT_LT(rel(s.above.temperature, s.below.temperature), 1e-6);
        EXPECT_LT(rel(s.above.speed_of_sound, s.below.speed_of_sound), 1e-6);
    }
}

TEST(Atmosphere, PressureAndDensityAreContinuousAcrossLayerBoundaries) {
    // DENSM's base pressures PB and exponents B were rounded independently:
    // its isothermal exponents are 6.8e-6 relative off g0/(R T) and carry a
    // 1.0e-5 relative pressure jump at 20 km. A jump below 5e-5 relative
    // (half a unit of the table's 5th digit for a value near 1) is consistent
    // with the tables; anything larger is a wrong constant.
    for (double H : kBoundaries) {
        SCOPED_TRACE("H = " + std::to_string(H));
        const Sides s = either_side(geometric(H));
        EXPECT_LT(rel(s.above.pressure, s.below.pressure), 5e-5);
        EXPECT_LT(rel(s.above.density, s.below.density), 5e-5);
    }
}

TEST(Atmosphere, SinglePrecisionIsContinuousAcrossLayerBoundaries) {
    // REAL arithmetic resolves z to ~0.01 ft at 80 km, so step 0.05 m either
    // side; the smooth variation over 0.1 m is below 2e-5 relative in p and
    // rho, 4e-6 in T. Tolerances: T 1e-5, p and rho 1e-4.
    for (double H : kBoundaries) {
        SCOPED_TRACE("H = " + std::to_string(H));
        const double z = geometric(H);
        const AtmosphereSample lo = densm_single_precision(z - 0.05);
        const AtmosphereSample hi = densm_single_precision(z + 0.05);
        EXPECT_LT(rel(hi.temperature, lo.temperature), 1e-5);
        EXPECT_LT(rel(hi.pressure, lo.pressure), 1e-4);
        EXPECT_LT(rel(hi.density, lo.density), 1e-4);
    }
}

TEST(Atmosphere, UpperLayersAreContinuous) {
    // DENSM's remaining bases (HB, feet geopotential) above 79 km. Same
    // tolerances as the single-precision check (T 1e-5, p and rho 1e-4: the
    // upper exponents are up to 4e-4 relative off, the temperature A's up to
    // 4e-5). This test found these OCR digit confusions of
    // the listing's DATA statements (now read as below), each shown by the
    // jump it made at the boundary named:
    //  - tb[11] = 350.65 should be 360.65 (1962 standard: 360.65 K at 120 km
    //    geometric; a[10] = .12120769E-4 carries 260.65 K exactly to 360.65):
    //    T jumps -2.8 % at HB(12) = 386406.39 ft and +2.9 % at HB(13).
    //  - a[13] = .28386537E-5 should be .28886537E-5 ('3' for '8'): with it
    //    1110.65 K reaches 1210.65 K at HB(15) and B(14) = -3.2456979 =
    //    -g/(R T_b A) holds; as read T jumps 1.4e-3 at HB(15).
    //  - a[14] = .18535746E-5 should be .18635746E-5 ('5' for '6': that
    //    value agrees with B(15) = -4.6155949 = -g/(R T_b A) to 4e-5, as the
    //    neighbouring layers' constants do): T jumps 5.6e-4 at HB(16).
    //  - pb[18] = .94176667E-7 should be .84176667E-7 ('9' for '8'): p jumps
    //    -10.6 % at HB(19) and +11.9 % at HB(20).
    const double hb_ft[] = {291153.40, 323002.75, 354753.59, 386406.39, 480781.04,
                            512046.16, 543215.48, 605263.45, 728243.91, 939894.75,
                            1234619.4, 1520799.4, 1798726.4, 2068776.5};
    for (double h : hb_ft) {
        SCOPED_TRACE("HB = " + std::to_string(h) + " ft");
        const double z = geometric(h * 0.3048);
        const Sides s = either_side(z);
        EXPECT_LT(rel(s.above.temperature, s.below.temperature), 1e-5);
        EXPECT_LT(rel(s.above.pressure, s.below.pressure), 1e-4);
        EXPECT_LT(rel(s.above.density, s.below.density), 1e-4);
    }
}

TEST(Atmosphere, SinglePrecisionAgreesWithDoubleButIsNotIt) {
    // The manual's sample prints RHO = 0.6531 at Z = 6096 m (T = 0).
    const AtmosphereSample d = standard_atmosphere_1962(6096.0);
    const AtmosphereSample f = densm_single_precision(6096.0);
    EXPECT_NEAR(d.density, 0.6531, 5e-5);
    EXPECT_NEAR(f.density, 0.6531, 5e-5);
    // Agreement within DENSM's constant budget (see kSinglePrecisionBudget),
    // not 1e-6: the RHO constant alone is 8.4e-6 off.
    EXPECT_LT(rel(f.density, d.density), kSinglePrecisionBudget);
    EXPECT_LT(rel(f.pressure, d.pressure), kSinglePrecisionBudget);
    // DENSM keeps the listing's first-layer lapse A(1) = -.68755356E-5
    // (the sample favours it) where the standard's is -.68755856E-5: at
    // 20 000 ft that is 1.0e-5 K/288 K = 1.1e-6 in T, half that in the
    // speed of sound.
    EXPECT_LT(rel(f.temperature, d.temperature), 1.5e-6);
    EXPECT_LT(rel(f.speed_of_sound, d.speed_of_sound), 1e-6);
    // ...but it is a different computation: REAL arithmetic and the listed
    // constants leave a difference far above double rounding (1e-15).
    EXPECT_GT(rel(f.density, d.density), 1e-7);
    // And the single-precision results are REAL values.
    EXPECT_EQ(f.temperature, static_cast<double>(static_cast<float>(f.temperature)));
}

TEST(Atmosphere, BelowSeaLevelIsFiniteAndDenser) {
    // z = -100 m (H = -100.0016 m): T = 288.15 + 0.65 = 288.80 K, p ~ 102532 Pa,
    // rho ~ 1.2368 kg/m^3 (the troposphere's law continued downward).
    for (auto f : {&standard_atmosphere_1962, &densm_single_precision}) {
        const AtmosphereSample s = f(-100.0), s0 = f(0.0);
        EXPECT_TRUE(std::isfinite(s.pressure) && std::isfinite(s.density) &&
                    std::isfinite(s.speed_of_sound) && std::isfinite(s.temperature));
        EXPECT_GT(s.density, s0.density);
        EXPECT_GT(s.pressure, s0.pressure);
        EXPECT_NEAR(s.temperature, 288.80, 0.01);
        EXPECT_NEAR(s.density, 1.2368, 1e-3);
    }
}

}  // namespace
}  // namespace paraload
