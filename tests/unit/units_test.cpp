// Units of the case files (src/paraload/input/units.hpp): exact factors, the
// accepted spellings, and the refusals.
#include "paraload/input/units.hpp"

#include <bit>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

namespace paraload {
namespace {

double si(const std::string& text, Dimension d) {
    const auto r = parse_quantity(text, d);
    EXPECT_TRUE(r.si.has_value()) << text << ": " << r.error;
    return r.si.value_or(-12345.);
}

std::string error(const std::string& text, Dimension d) {
    const auto r = parse_quantity(text, d);
    EXPECT_FALSE(r.si.has_value()) << text << " read as " << r.si.value_or(0);
    return r.error;
}

std::uint64_t bits(double v) {
    return std::bit_cast<std::uint64_t>(v);
}

TEST(Units, ExactFactors) {
    EXPECT_EQ(si("1 ft", Dimension::length), 0.3048);
    EXPECT_EQ(si("1 in", Dimension::length), 0.0254);
    EXPECT_EQ(si("1 lbm", Dimension::mass), 0.45359237);
    EXPECT_EQ(si("1 lbf", Dimension::force), 4.4482216152605);
    EXPECT_EQ(si("1 slug", Dimension::mass), 4.4482216152605 / 0.3048);
    EXPECT_EQ(si("1 kt", Dimension::speed), 1852.0 / 3600.0);
    EXPECT_EQ(si("1 ft/s", Dimension::speed), 0.3048);
    EXPECT_EQ(si("1 lbf/ft", Dimension::stiffness), 4.4482216152605 / 0.3048);
    EXPECT_EQ(si("1 lbf/in", Dimension::stiffness), 4.4482216152605 / 0.0254);
    EXPECT_EQ(si("1 lbf*s/ft", Dimension::damping), 4.4482216152605 / 0.3048);
    EXPECT_EQ(si("1 slug*ft^2", Dimension::inertia), 4.4482216152605 / 0.3048 * 0.3048 * 0.3048);
    EXPECT_EQ(si("1 ft^2", Dimension::area), 0.3048 * 0.3048);
    EXPECT_EQ(si("1 lbf*ft", Dimension::torque), 4.4482216152605 * 0.3048);
    EXPECT_EQ(si("1 deg", Dimension::angle), std::numbers::pi / 180.0);
    EXPECT_EQ(si("1 deg/s", Dimension::angular_rate), std::numbers::pi / 180.0);
}

// Issue 12: these were refused.
TEST(Units, MetricMultiplesTheDegreeSignAndFeetSquared) {
    EXPECT_EQ(si("2 km", Dimension::length), 2000.0);
    EXPECT_EQ(si("5 mm", Dimension::length), 5 * 0.001);
    EXPECT_EQ(si("2 min", Dimension::time), 120.0);
    EXPECT_EQ(si("25 ms", Dimension::time), 25 * 0.001);
    EXPECT_EQ(si("36 km/h", Dimension::speed), 36 * (1000.0 / 3600.0));
    EXPECT_EQ(si("133 ft^2", Dimension::area), 133 * (0.3048 * 0.3048));
    EXPECT_EQ(si("133 ft²", Dimension::area), 133 * (0.3048 * 0.3048));
    EXPECT_EQ(si("-76 °", Dimension::angle), si("-76 deg", Dimension::angle));
    EXPECT_EQ(si("-76°", Dimension::angle), si("-76 deg", Dimension::angle));
    EXPECT_EQ(si("5 °/s", Dimension::angular_rate), si("5 deg/s", Dimension::angular_rate));
    EXPECT_EQ(unit_list(Dimension::time), "s, min or ms");
    EXPECT_EQ(unit_list(Dimension::speed), "m/s, ft/s, kt or km/h");
}

// A bare number is refused for angles in case files: the hint says so.
TEST(Units, AnAngleWithoutAUnitAsksForDegOrRad) {
    EXPECT_EQ(error("-60", Dimension::angle),
              "expected an angle in rad or deg (such as \"45 deg\"), found \"-60\" without a "
              "unit (write \"-60 deg\" or \"-60 rad\")");
    EXPECT_EQ(error("5", Dimension::angular_rate),
              "expected an angular rate in rad/s or deg/s (such as \"9 deg/s\"), found \"5\" "
              "without a unit (write \"5 deg/s\" or \"5 rad/s\")");
}

TEST(Units, AHugeValueIsNotEchoedWhole) {
    const std::string huge = "1" + std::string(5000, '0') + " m";
    const std::string e = error(huge, Dimension::length);
    EXPECT_LT(e.size(), 200u) << e;
    EXPECT_NE(e.find("…"), std::string::npos) << e;
}

TEST(Units, SiUnitsAreIdentity) {
    EXPECT_EQ(bits(si("187.452 m/s", Dimension::speed)), bits(187.452));
    EXPECT_EQ(bits(si("0.1 m", Dimension::length)), bits(0.1));
    EXPECT_EQ(bits(si("-0 rad", Dimension::angle)), bits(-0.0));
    EXPECT_EQ(si("24404760 kg*m^2", Dimension::inertia), 24404760.0);
    EXPECT_EQ(si("5837561 N/m", Dimension::stiffness), 5837561.0);
    EXPECT_EQ(si("2e6 N*m", Dimension::torque), 2e6);
}

// "45 deg" must give the deck reader's 45 * (pi/180), bit for bit.
TEST(Units, DegreesAsTheDeckReaderConverts) {
    constexpr double k = std::numbers::pi / 180.0;
    for (const double d : {-76.0, 90.0, 45.0, 0.01, 12.345678901234567, 179.99999}) {
        char text[64];
        std::snprintf(text, sizeof text, "%.17g deg", d);
        EXPECT_EQ(bits(si(text, Dimension::angle)), bits(d * k)) << text;
    }
}

TEST(Units, Spellings) {
    const double ns = si("2 N·s/m", Dimension::damping);
    EXPECT_EQ(si("2 N*s/m", Dimension::damping), ns);
    EXPECT_EQ(si("2 N s/m", Dimension::damping), ns);
    EXPECT_EQ(si("2 N s / m", Dimension::damping), ns);
    const double kgm2 = si("3 kg·m²", Dimension::inertia);
    EXPECT_EQ(si("3 kg*m^2", Dimension::inertia), kgm2);
    EXPECT_EQ(si("3 kg m2", Dimension::inertia), kgm2);
    EXPECT_EQ(si("3 kg m^2", Dimension::inertia), kgm2);
    const double slug = si("3 slug·ft²", Dimension::inertia);
    EXPECT_EQ(si("3 slug*ft^2", Dimension::inertia), slug);
    EXPECT_EQ(si("3 slug ft2", Dimension::inertia), slug);
    EXPECT_EQ(si("4 m^2", Dimension::area), 4.0);
    EXPECT_EQ(si("4 m²", Dimension::area), 4.0);
    EXPECT_EQ(si("4 m2", Dimension::area), 4.0);
    EXPECT_EQ(si("5 ft²", Dimension::area), si("5 ft^2", Dimension::area));
    EXPECT_EQ(si("6 N·m", Dimension::torque), 6.0);
    EXPECT_EQ(si("6 N m", Dimension::torque), 6.0);
    EXPECT_EQ(si("7 lbf·ft", Dimension::torque), si("7 ft*lbf", Dimension::torque));
    // Blanks around the number, a '+', no blank before the unit.
    EXPECT_EQ(si("  +50 ft ", Dimension::length), 50 * 0.3048);
    EXPECT_EQ(si("50ft", Dimension::length), 50 * 0.3048);
    EXPECT_EQ(si("1.5e3 lbf", Dimension::force), 1500 * 4.4482216152605);
}

TEST(Units, EveryUnitIsFoundByItsNameWithItsDimension) {
    for (const Unit& u : units()) {
        const Unit* found = find_unit(u.name);
        ASSERT_NE(found, nullptr) << u.name;
        EXPECT_EQ(found, &u) << u.name;
        EXPECT_GT(u.factor, 0);
    }
    EXPECT_EQ(find_unit("furlong"), nullptr);
    EXPECT_EQ(find_unit("n"), nullptr);  // case-sensitive
    EXPECT_EQ(si_unit(Dimension::inertia), "kg·m²");
    EXPECT_EQ(si_unit(Dimension::damping), "N·s/m");
    EXPECT_EQ(si_unit(Dimension::dimensionless), "");
    EXPECT_EQ(unit_list(Dimension::length), "m, ft, in, km or mm");
    EXPECT_EQ(unit_list(Dimension::angle), "rad or deg");
}

TEST(Units, UnknownUnit) {
    EXPECT_EQ(
        error("50 furlong", Dimension::length),
        "expected a length in m, ft, in, km or mm (such as \"50 ft\"), found \"50 furlong\", whose "
        "unit \"furlong\" is unknown");
}

TEST(Units, WrongDimension) {
    EXPECT_EQ(
        error("50 s", Dimension::length),
        "expected a length in m, ft, in, km or mm (such as \"50 ft\"), found \"50 s\", which is a "
        "time");
    EXPECT_EQ(error("9 deg", Dimension::angular_rate),
              "expected an angular rate in rad/s or deg/s (such as \"9 deg/s\"), found \"9 deg\", "
              "which is an angle");
}

TEST(Units, NoNumberOrNoUnit) {
    EXPECT_EQ(
        error("fifty ft", Dimension::length),
        "expected a length in m, ft, in, km or mm (such as \"50 ft\"), found \"fifty ft\", which "
        "does not start with a number");
    EXPECT_EQ(
        error("50", Dimension::length),
        "expected a length in m, ft, in, km or mm (such as \"50 ft\"), found \"50\" without a unit "
        "(write a bare number, without quotes, for m)");
    EXPECT_EQ(
        error("inf m", Dimension::length),
        "expected a length in m, ft, in, km or mm (such as \"50 ft\"), found \"inf m\", whose "
        "number is not finite");
    EXPECT_EQ(error("0.5", Dimension::dimensionless),
              "expected a number (without quotes: this quantity has no unit), found the string "
              "\"0.5\"");
}

TEST(Units, ConvertToSi) {
    const auto r = convert_to_si(30, "ft^2", Dimension::area);
    ASSERT_TRUE(r.si.has_value());
    EXPECT_EQ(*r.si, 30 * (0.3048 * 0.3048));
    EXPECT_FALSE(convert_to_si(30, "ft", Dimension::area).si.has_value());
    EXPECT_EQ(convert_to_si(30, "ft", Dimension::area).error,
              "expected an area in m² or ft² (such as \"133 ft²\"), found the unit \"ft\", which "
              "is a length");
}

}  // namespace
}  // namespace paraload
