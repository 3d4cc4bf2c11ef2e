// Infinite mass: with the decelerator's speed held (a forebody far heavier
// than the canopy's drag can slow), the opening force of each stage reaches
// C_o q S_i, and the time from the stage's start until the drag area first
// reaches S_i is the fill time n D0 sqrt(lambda_i - lambda_(i-1)) / V^e.
// Reefing cutters fire at their times from line stretch, located to 1e-9 s.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <boost/math/tools/toms748_solve.hpp>

#include "opening_driver.hpp"

namespace paraload::test {
namespace {

constexpr double kSpeed = 60.;    // [m/s], held
constexpr double kDensity = 0.9;  // [kg/m^3]
constexpr double kQ = 0.5 * kDensity * kSpeed * kSpeed;

using Impulse = std::array<double, 1>;

ReefStage stage(double s, double n, double e, double j, double co, double td, double cutter) {
    ReefStage r;
    r.drag_area = s;
    r.fill_constant = n;
    r.velocity_exponent = e;
    r.growth_exponent = j;
    r.overinflation = co;
    r.deflation_time = td;
    if (cutter > 0.)
        r.disreef = {{TriggerQuantity::time_from_line_stretch, TriggerSense::rises_above, cutter}};
    return r;
}

OpeningSequence reefed_main() {
    OpeningSequence seq;
    seq.canopy.nominal_diameter = 35.;
    seq.canopy.initial_drag_area = 3.;
    seq.canopy.stages = {stage(120., 5., 1., 2., 1.4, 0.3, 6.),
                         stage(380., 7., 1., 1., 1.25, 0.6, 12.),
                         stage(1100., 9., 0.9, 2., 1.15, 1.2, 0.)};
    seq.line_length = 40.;
    return seq;
}

struct StageRecord {
    int stage = -1;
    double start = 0;
    double start_area = 0;
    double peak_force = 0;
    double reached_steady = -1;  // first time S >= S_i, located
};

struct HeldSpeedRun {
    std::vector<StageRecord> stages;
    std::vector<LocatedEvent> events;
    double impulse = 0;
};

HeldSpeedRun run_held_speed(const OpeningSequence& seq, double line_stretch_time, double t_end) {
    HeldSpeedRun out;
    FlightSample f;
    f.airspeed = kSpeed;
    f.dynamic_pressure = kQ;
    OpeningState phase = start_at_line_stretch(seq, line_stretch_time, f);
    OpeningRun<Impulse> run;
    run.sequence = &seq;
    run.rhs = [&](const Impulse&, Impulse& d, double t, const OpeningState& ph) {
        d[0] = kQ * opening_drag_area(seq, ph, t).drag_area;
    };
    run.sample = [f](double, const Impulse&, const OpeningState&) { return f; };
    run.observe = [&](double t0, double t1, const std::function<Impulse(double)>&,
                      const OpeningState& ph) {
        if (out.stages.empty() || out.stages.back().stage != ph.stage ||
            out.stages.back().start != ph.stage_start.time)
            out.stages.push_back(
                {ph.stage, ph.stage_start.time, ph.stage_start.drag_area, 0., -1.});
        StageRecord& r = out.stages.back();
        const double s_i = seq.canopy.stages[ph.stage].drag_area;
        auto area = [&](double t) { return opening_drag_area(seq, ph, t).drag_area; };
        for (int i = 0; i <= 200; ++i) {
            const double t = t0 + (t1 - t0) * i / 200.;
            r.peak_force = std::max(r.peak_force, kQ * area(t));
        }
        if (r.reached_steady < 0. && area(t0) < s_i && area(t1) >= s_i) {
            std::uintmax_t iterations = 200;
            const auto root = boost::math::tools::toms748_solve(
                [&](double t) { return area(t) - s_i; }, t0, t1,
                [](double a, double b) { return b - a < 1e-13; }, iterations);
            r.reached_steady = 0.5 * (root.first + root.second);
        }
    };
    double t = line_stretch_time;
    Impulse impulse{0.};
    while (t < t_end)
        if (auto e = run.advance(t, impulse, t_end, phase)) out.events.push_back(*e);
    out.impulse = impulse[0];
    return out;
}

double fill_time(const OpeningSequence& seq, int k, double lambda_before) {
    const ReefStage& s = seq.canopy.stages[k];
    const double dl = s.drag_area / seq.canopy.stages.back().drag_area - lambda_before;
    return s.fill_constant * seq.canopy.nominal_diameter * std::sqrt(dl) /
           std::pow(kSpeed, s.velocity_exponent);
}

TEST(InfiniteMass, EachStageReachesCoQSAndItsSteadyAreaAtTheFillTime) {
    const OpeningSequence seq = reefed_main();
    const double t_ls = 1.5;
    const HeldSpeedRun r = run_held_speed(seq, t_ls, 30.);
    ASSERT_EQ(r.stages.size(), 3u);
    const double full = seq.canopy.stages.back().drag_area;
    double lambda_before = seq.canopy.initial_drag_area / full;
    for (int k = 0; k < 3; ++k) {
        const StageRecord& s = r.stages[k];
        const ReefStage& in = seq.canopy.stages[k];
        EXPECT_EQ(s.stage, k);
        EXPECT_NEAR(s.peak_force, in.overinflation * kQ * in.drag_area,
                    1e-9 * in.overinflation * kQ * in.drag_area)
            << "stage " << k;
        EXPECT_NEAR(s.reached_steady - s.start, fill_time(seq, k, lambda_before), 1e-11)
            << "stage " << k;
        // Each reefed stage had relaxed to steady before its cutter fired.
        if (k > 0) {
            EXPECT_EQ(s.start_area, seq.canopy.stages[k - 1].drag_area);
        }
        lambda_before = in.drag_area / full;
    }
    // The cutters: 6 s and 12 s from line stretch.
    std::vector<double> disreefs;
    for (const LocatedEvent& e : r.events)
        if (e.kind == OpeningEventKind::disreef) disreefs.push_back(e.time);
    ASSERT_EQ(disreefs.size(), 2u);
    EXPECT_NEAR(disreefs[0], t_ls + 6., 1e-9);
    EXPECT_NEAR(disreefs[1], t_ls + 12., 1e-9);
    EXPECT_EQ(r.events.back().kind, OpeningEventKind::steady);
}

TEST(InfiniteMass, SkippedStageFillsStraightToTheNext) {
    OpeningSequence seq = reefed_main();
    seq.canopy.stages[1].skipped = true;
    const HeldSpeedRun r = run_held_speed(seq, 0., 30.);
    ASSERT_EQ(r.stages.size(), 2u);
    EXPECT_EQ(r.stages[1].stage, 2);
    EXPECT_NEAR(r.stages[1].start, 6., 1e-9);
    const double lambda_1 = 120. / 1100.;
    EXPECT_NEAR(r.stages[1].reached_steady - r.stages[1].start, fill_time(seq, 2, lambda_1), 1e-11);
    EXPECT_NEAR(r.stages[1].peak_force, 1.15 * kQ * 1100., 1e-9 * kQ * 1100.);
}

TEST(InfiniteMass, DisreefDuringOverinflationStartsFromTheAreaReached) {
    // The first cutter fires while stage 1 is still above its steady area:
    // the drag area is continuous there and stage 2 fills from it.
    OpeningSequence seq = reefed_main();
    const StageTiming first = stage_timing(seq.canopy, 0, {0., 3., kSpeed});
    const double cut = first.peak_time + 0.1;  // inside the 0.3 s relaxation
    seq.canopy.stages[0].disreef[0].value = cut;
    const HeldSpeedRun r = run_held_speed(seq, 0., 30.);
    ASSERT_GE(r.stages.size(), 2u);
    const double reached = 1.4 * 120. * std::pow(1.4, -0.1 / 0.3);
    EXPECT_NEAR(r.stages[1].start, cut, 1e-9);
    EXPECT_NEAR(r.stages[1].start_area, reached, 1e-6);
    EXPECT_NEAR(r.stages[1].reached_steady - r.stages[1].start, fill_time(seq, 1, reached / 1100.),
                1e-8);
}

}  // namespace
}  // namespace paraload::test
