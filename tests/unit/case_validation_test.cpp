#include "paraload/input/validation.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

namespace paraload {
namespace {

constexpr double kRad = std::numbers::pi / 180.0;

// The manual's sample run (SAMPLE-DECK-NOTES.md), built by hand so that these
// tests do not depend on the deck reader.
Case sample_case() {
    Case c;
    auto& inf = c.decelerator.inflation;
    inf.time = {0, 2, 10, 14, 30, 38, 1000};
    inf.area = {2.7871, 371.612, 371.612, 1114.836, 1114.836, 3307.347, 3307.347};
    inf.added_mass = {146, 876, 876, 2919, 2919, 8756, 8756};
    inf.pitch_inertia = std::vector<double>(7, 566732.76);
    c.gust = {{0, 1000}, {0, 0}};
    const std::vector<double> fore_alpha = {0,          45 * kRad,  80 * kRad, 90 * kRad,
                                            110 * kRad, 135 * kRad, 180 * kRad};
    const std::vector<double> decel_alpha = {0,         10 * kRad, 20 * kRad, 30 * kRad,
                                             45 * kRad, 90 * kRad, 180 * kRad};
    const auto table = [](const std::vector<double>& alpha, const std::vector<double>& row) {
        Table2D t{{0, 10}, alpha, {}};
        t.values = row;
        t.values.insert(t.values.end(), row.begin(), row.end());
        return t;
    };
    c.forebody.aero = {table(fore_alpha, {4.85, 2.3, -0.68, -1.0, -1.2, -1.1, -0.55}),
                       table(fore_alpha, {0, 8.5, 16.5, 17.0, 15.8, 10.0, 0}),
                       table(fore_alpha, {0, -1.0, -0.6, -0.3, 0.4, 1.3, 0}),
                       table(fore_alpha, std::vector<double>(7, 0.0))};
    c.decelerator.aero = {table(decel_alpha, {0.5, 0.5, 0.48, 0.45, 0.40, 0.20, 0}),
                          table(decel_alpha, {0, 0.069, 0.13, 0.18, 0.20, 0.10, 0}),
                          table(decel_alpha, {0, -0.1, -0.19, -0.26, -0.29, -0.15, 0}),
                          table(decel_alpha, std::vector<double>(7, -0.1))};
    c.riser.spring_constant = {{0, 44482216.2}, {437817.1, 437817.1}};

    c.initial = {0, 6096, 90 * kRad, 0, 187.452, -76 * kRad, -76 * kRad, -76 * kRad, 187.452, 0};
    c.reaction_control = {0, 9 * kRad, 8 * kRad, 0.01};
    c.decelerator.confluence_offset_input = 68.115;
    c.forebody.reference_area = 12.3561;
    c.forebody.reference_length = 3.9624;
    c.forebody.mass = 90482.2;
    c.forebody.pitch_inertia = 24404760;
    c.riser.length = 15.24;
    c.riser.damping = 875.63;
    c.decelerator.reference_length = 46.025;
    c.decelerator.mass = 2262.055;
    c.decelerator.pitch_inertia_input = 566732.76;
    c.decelerator.inflation_duration = 2;
    c.run = {0, 0.025, 0.025, 2, 2, 14, 14, 0};
    c.bridle = {36.576, 6.096, -12.192, 24.384, 1.98118, 1.98118, 1459390, 5837561};
    c.suspension = {69.7992, 69.7992, 30.48};
    return c;
}

// validate_case() must find exactly one problem, on `field`, with `message`.
void expect_one(const Case& c, const std::string& field, const std::string& message) {
    const auto problems = validate_case(c);
    std::string all;
    for (const auto& p : problems) all += "\n" + p.to_string();
    ASSERT_EQ(problems.size(), 1u) << all;
    EXPECT_EQ(problems[0].field, field);
    EXPECT_EQ(problems[0].message, message);
    EXPECT_TRUE(problems[0].file.empty());
    EXPECT_TRUE(problems[0].location.empty());
}

TEST(CaseValidation, SampleCaseIsValid) {
    const auto problems = validate_case(sample_case());
    EXPECT_TRUE(problems.empty()) << problems.front().to_string();
}

TEST(CaseValidation, PositiveInputs) {
    const auto check = [](const char* field, auto set) {
        for (double bad : {0.0, -1.5}) {
            Case c = sample_case();
            set(c, bad);
            char found[32];
            std::snprintf(found, sizeof found, "%g", bad);
            SCOPED_TRACE(field);
            expect_one(c, field, std::string("expected a number > 0, found ") + found);
        }
    };
    check("M", [](Case& c, double v) { c.forebody.mass = v; });
    check("S", [](Case& c, double v) { c.forebody.reference_area = v; });
    check("D", [](Case& c, double v) { c.forebody.reference_length = v; });
    check("LTR", [](Case& c, double v) { c.riser.length = v; });
    check("MP", [](Case& c, double v) { c.decelerator.mass = v; });
    check("DP", [](Case& c, double v) { c.decelerator.reference_length = v; });
    check("KH1", [](Case& c, double v) { c.bridle.leg1_stiffness = v; });
    check("KH2", [](Case& c, double v) { c.bridle.leg2_stiffness = v; });
    check("DT1", [](Case& c, double v) { c.run.step1 = v; });
    check("DT2", [](Case& c, double v) { c.run.step2 = v; });
    check("KKS(2)", [](Case& c, double v) { c.riser.spring_constant.y[1] = v; });
    check("IIYP(3)", [](Case& c, double v) { c.decelerator.inflation.pitch_inertia[2] = v; });
}

TEST(CaseValidation, IyNotPositiveIsOneProblem) {
    Case c = sample_case();
    c.forebody.pitch_inertia = 0;
    expect_one(c, "IY", "expected a number > 0, found 0");
}

TEST(CaseValidation, NonNegativeInputs) {
    const auto check = [](const char* field, auto set, const std::string& found) {
        Case c = sample_case();
        set(c);
        SCOPED_TRACE(field);
        expect_one(c, field, "expected a number ≥ 0, found " + found);
    };
    check(
        "C", [](Case& c) { c.riser.damping = -1; }, "-1");
    check(
        "TOR", [](Case& c) { c.reaction_control.max_torque = -5; }, "-5");
    check(
        "DTVC", [](Case& c) { c.reaction_control.valve_close_time = -0.01; }, "-0.01");
    check(
        "V", [](Case& c) { c.initial.speed = -187.452; }, "-187.452");
    check(
        "VP", [](Case& c) { c.initial.decel_speed = -1; }, "-1");
    check(
        "SSPI(3)", [](Case& c) { c.decelerator.inflation.area[2] = -2; }, "-2");
    check(
        "MMA(1)", [](Case& c) { c.decelerator.inflation.added_mass[0] = -146; }, "-146");
    // rates are reported in the deck's deg/s
    check(
        "THEDL",
        [](Case& c) {
            c.reaction_control.rate_off = -8 * kRad;
            c.reaction_control.rate_on = 9 * kRad;
        },
        "-8");
}

TEST(CaseValidation, ZeroIsAllowedWhereNonNegative) {
    Case c = sample_case();
    c.riser.damping = 0;
    c.reaction_control = {0, 0, 0, 0};
    c.decelerator.inflation.added_mass[0] = 0;
    EXPECT_TRUE(validate_case(c).empty());
    // An altitude below HHH (the run would end at once) is refused since
    // issue 12: see InputRanges in input_schema_test.cpp.
}

TEST(CaseValidation, PrintStepsAtLeastOne) {
    Case c = sample_case();
    c.run.print_every1 = 0;
    expect_one(c, "DTP1", "expected a whole number of steps ≥ 1, found 0");
    c = sample_case();
    c.run.print_every2 = -3;
    expect_one(c, "DTP2", "expected a whole number of steps ≥ 1, found -3");
}

TEST(CaseValidation, ThrusterRatesOrdered) {
    Case c = sample_case();
    c.reaction_control.rate_on = 7 * kRad;
    expect_one(c, "THEDU",
               "expected THEDU ≥ THEDL = 8 deg/s, found 7 deg/s (the thruster would turn off "
               "above the rate that turns it on)");
    c.reaction_control.rate_on = 8 * kRad;  // equal is allowed
    EXPECT_TRUE(validate_case(c).empty());
}

TEST(CaseValidation, EndTimeAfterStart) {
    Case c = sample_case();
    c.run.start_time = 20;
    expect_one(c, "TTT", "expected TTT > T = 20, found 14 (end time TTT before the start T)");
    c.run.end_time = 20;
    expect_one(c, "TTT", "expected TTT > T = 20, found 20 (end time TTT before the start T)");
}

TEST(CaseValidation, InertiaAboutOriginExceedsOffsetTerm) {
    Case c = sample_case();
    c.forebody.cg_axial = 20;  // M * 400 = 36192880 > IY
    expect_one(c, "IY",
               "expected IY > M*(XBAR^2 + ZBAR^2) = 36192880 (IY is about the body-axes origin, "
               "not the c.g.; otherwise the forebody's mass matrix is singular), found 24404760");
    c.forebody.cg_axial = 10;  // M * 100 = 9048220 < IY
    c.forebody.cg_lateral = 3;
    EXPECT_TRUE(validate_case(c).empty());
}

TEST(CaseValidation, BridleLegsFormTriangle) {
    Case c = sample_case();
    c.bridle.leg1_length = 10;  // 10 + 6.096 < DL = 36.576
    expect_one(c, "LH1,LH2",
               "expected LH1 + LH2 > DL and |LH1 - LH2| < DL, with DL = 36.576 the distance "
               "between the attach points, found LH1 = 10, LH2 = 6.096 (bridle legs cannot form "
               "a triangle with the attach points)");
    c.bridle.leg1_length = 50;  // 50 - 6.096 > DL
    EXPECT_EQ(validate_case(c).size(), 1u);
    EXPECT_EQ(validate_case(c).at(0).field, "LH1,LH2");
}

TEST(CaseValidation, BridleOrientationOfFigure6) {
    Case c = sample_case();
    std::swap(c.bridle.attach1_axial, c.bridle.attach2_axial);
    expect_one(c, "A1BAR,A2BAR,B1BAR,B2BAR",
               "expected the body-axes origin to the right of the line from attach point 1 "
               "(24.384, 1.98118) to attach point 2 (-12.192, 1.98118) (manual Figure 6), found "
               "it on the left; swap the attach points");
    c = sample_case();
    c.bridle.attach1_lateral = 0;
    c.bridle.attach2_lateral = 0;  // origin on the line through both points
    expect_one(c, "A1BAR,A2BAR,B1BAR,B2BAR",
               "expected the body-axes origin to the right of the line from attach point 1 "
               "(-12.192, 0) to attach point 2 (24.384, 0) (manual Figure 6), found it on that "
               "line; move an attach point");
}

TEST(CaseValidation, BridleAttachPoints) {
    Case c = sample_case();
    c.bridle.attach1_axial = 0;
    c.bridle.attach1_lateral = 0;
    auto problems = validate_case(c);
    ASSERT_GE(problems.size(), 1u);
    EXPECT_EQ(problems[0].field, "A1BAR,B1BAR");
    EXPECT_EQ(problems[0].message,
              "expected attach point 1 away from the body-axes origin, found it at the origin");

    c = sample_case();
    c.bridle.attach2_axial = c.bridle.attach1_axial;
    problems = validate_case(c);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].field, "A1BAR,A2BAR,B1BAR,B2BAR");
    EXPECT_EQ(problems[0].message,
              "expected two distinct attach points, found both at (-12.192, 1.98118)");
}

TEST(CaseValidation, SuspensionLinesFormTriangle) {
    Case c = sample_case();
    c.suspension.skirt_span = 200;
    expect_one(c, "LS1,LS2",
               "expected LS1 + LS2 > DLP and |LS1 - LS2| < DLP = 200, found LS1 = 69.7992, LS2 = "
               "69.7992 (suspension lines cannot form a triangle with the skirt span)");
    c = sample_case();
    c.suspension.line1_length = 100.3;  // 100.3 - 69.7992 > 30.48
    EXPECT_EQ(validate_case(c).at(0).field, "LS1,LS2");
}

TEST(CaseValidation, EveryValueFinite) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    Case c = sample_case();
    c.initial.altitude = nan;
    expect_one(c, "Z", "expected a finite number, found nan");
    c = sample_case();
    c.run.end_altitude = -inf;
    expect_one(c, "HHH", "expected a finite number, found -inf");
    c = sample_case();
    c.forebody.aero.normal.values[1 * 7 + 4] = inf;
    expect_one(c, "CCN(2,5)", "expected a finite number, found inf");
    c = sample_case();
    c.gust.y[1] = nan;
    expect_one(c, "VVG(2)", "expected a finite number, found nan");
}

TEST(CaseValidation, MachAbscissaeNotNegative) {
    Case c = sample_case();
    for (auto* t : {&c.decelerator.aero.axial, &c.decelerator.aero.normal,
                    &c.decelerator.aero.moment, &c.decelerator.aero.damping_moment}) {
        t->mach[0] = -1;
    }
    expect_one(c, "AAMP(1)", "expected a Mach number ≥ 0, found -1");
}

TEST(CaseValidation, AngleOfAttackAbscissaeWithinHalfTurn) {
    Case c = sample_case();
    for (auto* t : {&c.forebody.aero.axial, &c.forebody.aero.normal, &c.forebody.aero.moment,
                    &c.forebody.aero.damping_moment}) {
        t->alpha[6] = 190 * kRad;
    }
    expect_one(c, "AALPE(7)", "expected an angle of attack in [0, 180] degrees, found 190");
}

TEST(CaseValidation, TablesWellFormed) {
    Case c = sample_case();
    c.decelerator.inflation.time[3] = 5;
    expect_one(c, "TTI(4)", "expected abscissae in increasing order, found 5 after TTI(3) = 10");
    c = sample_case();
    c.decelerator.inflation.area.pop_back();
    expect_one(c, "SSPI", "expected 7 values (one per TTI point), found 6");
    c = sample_case();
    c.riser.spring_constant = {{}, {}};
    expect_one(c, "TTENS", "expected at least one point, found none");
    c = sample_case();
    c.forebody.aero.moment.values.pop_back();
    expect_one(c, "CCM", "expected 2 x 7 = 14 values, found 13");
    c = sample_case();
    c.forebody.aero.damping_moment.alpha[1] = 40 * kRad;
    expect_one(c, "CCMQ", "expected the AAM x AALPE grid of CCA, found a different grid");
}

TEST(CaseValidation, SinglePointTablesAreConstants) {
    Case c = sample_case();
    c.gust = {{0}, {3.5}};
    c.riser.spring_constant = {{0}, {437817.1}};
    EXPECT_TRUE(validate_case(c).empty());
}

}  // namespace
}  // namespace paraload
