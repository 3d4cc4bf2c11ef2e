// The stage law of reef_stages.hpp: fill time, power-law growth from the
// area reached, the overinflation peak and its relaxation, the fill constant
// to the peak, a stage starting above its steady area, the diameter.
#include "paraload/inflation/reef_stages.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace paraload {
namespace {

ReefStage stage(double s, double n, double e, double j, double co, double td) {
    ReefStage r;
    r.drag_area = s;
    r.fill_constant = n;
    r.velocity_exponent = e;
    r.growth_exponent = j;
    r.overinflation = co;
    r.deflation_time = td;
    r.disreef = {{TriggerQuantity::time_from_line_stretch, TriggerSense::rises_above, 5.}};
    return r;
}

// Two reefed stages and full open: 10 %, 30 %, 100 % of 1000 m^2.
CanopyInflation three_stage() {
    CanopyInflation c;
    c.nominal_diameter = 36.;
    c.stages = {stage(100., 6., 1., 2., 1.3, 0.4), stage(300., 8., 1., 1., 1.2, 0.5),
                stage(1000., 10., 0.9, 3., 1.1, 1.)};
    return c;
}

TEST(ReefStages, FillTimeIsNDiameterRootDeltaLambdaOverSpeedToTheExponent) {
    const CanopyInflation c = three_stage();
    // Stage 1 from nothing: dlambda = 0.1.
    StageTiming t = stage_timing(c, 0, {0., 0., 70.});
    EXPECT_DOUBLE_EQ(t.delta_lambda, 0.1);
    EXPECT_NEAR(t.fill_time, 6. * 36. * std::sqrt(0.1) / 70., 1e-15);
    // Stage 3 from 250 m^2 reached (not the stage's 300): dlambda = 0.75, V^0.9.
    t = stage_timing(c, 2, {4., 250., 40.});
    EXPECT_DOUBLE_EQ(t.delta_lambda, 0.75);
    EXPECT_NEAR(t.fill_time, 10. * 36. * std::sqrt(0.75) / std::pow(40., 0.9), 1e-13);
}

TEST(ReefStages, GrowsFromTheAreaReachedThroughSteadyToThePeakAndRelaxes) {
    const CanopyInflation c = three_stage();
    const StageStart start{2., 120., 50.};  // stage 2 starts above stage 1's 100 m^2
    const StageTiming t = stage_timing(c, 1, start);
    // X = (C_o lambda - lambda_start) / dlambda, t_p = t_f X^(1/j) (j = 1).
    const double x = (1.2 * 0.3 - 0.12) / (0.3 - 0.12);
    EXPECT_NEAR(t.overfill, x, 1e-14);
    EXPECT_NEAR(t.peak_time, t.fill_time * x, 1e-14);
    EXPECT_NEAR(t.end_time, t.peak_time + 0.5, 1e-14);
    auto s = [&](double tau) { return stage_drag_area(c, 1, start, t, tau).drag_area; };
    EXPECT_EQ(s(0.), 120.);
    EXPECT_NEAR(s(0.5 * t.fill_time), 120. + 180. * 0.5, 1e-12);
    EXPECT_NEAR(s(t.fill_time), 300., 1e-12);
    // Continuous at the peak and at the end of the relaxation.
    EXPECT_NEAR(s(t.peak_time * (1. - 1e-12)), 1.2 * 300., 1e-8);
    EXPECT_NEAR(s(t.peak_time), 1.2 * 300., 1e-12);
    EXPECT_NEAR(s(t.end_time * (1. - 1e-12)), 300., 1e-8);
    EXPECT_EQ(s(t.end_time), 300.);
    EXPECT_EQ(s(t.end_time + 10.), 300.);
    // Half-way through the relaxation: C_o S_i C_o^(-1/2).
    EXPECT_NEAR(s(t.peak_time + 0.25), 360. / std::sqrt(1.2), 1e-12);
}

TEST(ReefStages, RateIsTheDerivativeOfTheDragArea) {
    const CanopyInflation c = three_stage();
    for (int k = 0; k < 3; ++k) {
        const StageStart start{0., k == 0 ? 0. : c.stages[k - 1].drag_area, 45.};
        const StageTiming t = stage_timing(c, k, start);
        for (double f : {0.1, 0.5, 0.9, 1.05, 1.3}) {
            const double tau = f * t.end_time;
            const double h = 1e-6 * t.end_time;
            const double numeric = (stage_drag_area(c, k, start, t, tau + h).drag_area -
                                    stage_drag_area(c, k, start, t, tau - h).drag_area) /
                                   (2. * h);
            const double rate = stage_drag_area(c, k, start, t, tau).rate;
            EXPECT_NEAR(rate, numeric, 1e-6 * std::fabs(numeric) + 1e-9)
                << "stage " << k << " tau " << tau;
        }
    }
}

TEST(ReefStages, FillConstantToThePeakGivesTheSameHistory) {
    CanopyInflation steady = three_stage();
    CanopyInflation peak = steady;
    const StageStart start{1., 100., 60.};
    const StageTiming reference = stage_timing(steady, 2, start);
    // n_p from n: t_p = n_p D0 sqrt(dl) / V^e.
    peak.stages[2].fill_constant =
        steady.stages[2].fill_constant *
        std::pow(reference.overfill, 1. / steady.stages[2].growth_exponent);
    peak.stages[2].fill_constant_to = FillConstantReference::peak;
    const StageTiming converted = stage_timing(peak, 2, start);
    EXPECT_NEAR(converted.fill_time, reference.fill_time, 1e-13);
    EXPECT_NEAR(converted.peak_time, reference.peak_time, 1e-13);
    EXPECT_NEAR(converted.peak_time,
                peak.stages[2].fill_constant * 36. * std::sqrt(0.9) / std::pow(60., 0.9), 1e-13);
    EXPECT_NEAR(fill_constant_to_steady(peak.stages[2].fill_constant, reference.overfill,
                                        steady.stages[2].growth_exponent),
                steady.stages[2].fill_constant, 1e-13);
    for (double tau : {0.1, 0.7, 1.9, 3.}) {
        EXPECT_NEAR(stage_drag_area(peak, 2, start, converted, tau).drag_area,
                    stage_drag_area(steady, 2, start, reference, tau).drag_area, 1e-9);
    }
}

TEST(ReefStages, StageStartingAboveItsSteadyAreaRelaxesWithoutAJump) {
    // Disreefed at a peak of 1.3 x 100 into a stage of 120 m^2.
    CanopyInflation c = three_stage();
    c.stages[1].drag_area = 120.;
    const StageStart start{3., 130., 50.};
    const StageTiming t = stage_timing(c, 1, start);
    EXPECT_EQ(t.fill_time, 0.);
    EXPECT_EQ(t.end_time, c.stages[1].deflation_time);
    EXPECT_EQ(stage_drag_area(c, 1, start, t, 0.).drag_area, 130.);
    EXPECT_NEAR(stage_drag_area(c, 1, start, t, 0.25).drag_area, 130. * std::sqrt(120. / 130.),
                1e-12);
    EXPECT_EQ(stage_drag_area(c, 1, start, t, 0.5).drag_area, 120.);
}

TEST(ReefStages, NoAirspeedNoFill) {
    const CanopyInflation c = three_stage();
    const StageStart start{0., 10., 0.};
    const StageTiming t = stage_timing(c, 0, start);
    EXPECT_TRUE(std::isinf(t.fill_time));
    EXPECT_EQ(stage_drag_area(c, 0, start, t, 100.).drag_area, 10.);
}

TEST(ReefStages, WithoutOverinflationThePeakIsTheFillAndThereIsNoRelaxation) {
    CanopyInflation c = three_stage();
    c.stages[0].overinflation = 1.;
    const StageTiming t = stage_timing(c, 0, {0., 0., 30.});
    EXPECT_EQ(t.overfill, 1.);
    EXPECT_EQ(t.peak_time, t.fill_time);
    EXPECT_EQ(t.end_time, t.fill_time);
}

TEST(ReefStages, DiameterFromTheDragArea) {
    const CanopyInflation c = three_stage();
    EXPECT_DOUBLE_EQ(canopy_diameter(c, 1000.), 36.);
    EXPECT_DOUBLE_EQ(canopy_diameter(c, 250.), 18.);
    EXPECT_DOUBLE_EQ(canopy_diameter_rate(c, 250., 10.), 18. * 10. / 500.);
    EXPECT_EQ(canopy_diameter(c, 0.), 0.);
}

TEST(ReefStages, BadInputsAreNamed) {
    EXPECT_TRUE(check_canopy_inflation(three_stage()).empty());
    CanopyInflation c = three_stage();
    c.stages[1].overinflation = 0.9;
    c.stages[0].disreef.clear();
    c.stages[2].drag_area = 200.;  // below stage 2's 300
    c.stages[1].growth_exponent = 0.;
    const std::vector<std::string> p = check_canopy_inflation(c);
    auto has = [&](const std::string& text) {
        for (const std::string& m : p)
            if (m.find(text) != std::string::npos) return true;
        return false;
    };
    EXPECT_TRUE(has("stages[1].overinflation")) << p.size();
    EXPECT_TRUE(has("stages[0].disreef"));
    EXPECT_TRUE(has("stages[2].drag_area"));
    EXPECT_TRUE(has("stages[1].growth_exponent"));
    EXPECT_EQ(p.size(), 4u);
    CanopyInflation none;
    EXPECT_FALSE(check_canopy_inflation(none).empty());
    c = three_stage();
    c.stages.back().skipped = true;
    EXPECT_FALSE(check_canopy_inflation(c).empty());
}

}  // namespace
}  // namespace paraload
