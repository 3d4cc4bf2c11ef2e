// The opening's phase machine driven by a prescribed flight (analytic
// altitude, speed, load and payout against time): each armed event's
// switching function is stepped and its sign change located with TOMS 748,
// the earliest applied, as the library's drivers will do.
#include "paraload/inflation/opening_phases.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "paraload/integrate/event_location.hpp"

namespace paraload {
namespace {

FlightSample flight(double t) {
    FlightSample f;
    f.altitude = 5000. - 50. * t;
    f.airspeed = 80. - 2. * t;
    f.dynamic_pressure = 0.5 * f.airspeed * f.airspeed;  // rho = 1
    f.tension = 2000. * std::sin(0.5 * t) * std::sin(0.5 * t);
    f.payout_length = t > 1. ? 15. * (t - 1.) : 0.;
    return f;
}

struct Fired {
    double time;
    OpeningEventKind kind;
    OpeningState after;
};

std::vector<Fired> drive(const OpeningSequence& seq, OpeningState state, double t_end) {
    std::vector<Fired> out;
    double t = 0.;
    constexpr double kStep = 0.01;
    while (t < t_end) {
        const std::vector<OpeningEvent> events = armed_events(seq, state);
        double b = std::min(t + kStep, t_end);
        int fire = -1;
        double when = b;
        for (std::size_t i = 0; i < events.size(); ++i) {
            auto g = [&](double s) { return events[i].switching(s, flight(s)); };
            const double ga = g(t), gb = g(b);
            if (ga < 0. && gb >= 0.) {
                const SignChange c = locate_sign_change(g, t, b, ga, gb, 1e-13);
                if (c.after < when || fire < 0) {
                    when = c.after;
                    fire = static_cast<int>(i);
                }
            }
        }
        if (fire >= 0) {
            if (events[fire].action) events[fire].action(when, flight(when), state);
            out.push_back({when, events[fire].kind, state});
        }
        t = fire >= 0 ? when : b;
    }
    return out;
}

ReefStage stage(double s, double n, double co, double td) {
    ReefStage r;
    r.drag_area = s;
    r.fill_constant = n;
    r.growth_exponent = 2.;
    r.overinflation = co;
    r.deflation_time = td;
    return r;
}

OpeningSequence sequence() {
    OpeningSequence seq;
    seq.canopy.nominal_diameter = 30.;
    seq.canopy.initial_drag_area = 5.;
    seq.canopy.stages = {stage(100., 6., 1.3, 0.5), stage(300., 8., 1.2, 0.5),
                         stage(800., 10., 1.1, 1.)};
    seq.canopy.stages[0].disreef = {
        {TriggerQuantity::altitude, TriggerSense::falls_below, 4600.},
        {TriggerQuantity::time_from_line_stretch, TriggerSense::rises_above, 30.}};
    seq.canopy.stages[1].disreef = {
        {TriggerQuantity::time_from_line_stretch, TriggerSense::rises_above, 1.}};
    seq.canopy.stages[1].skipped = true;
    seq.deploy = {{TriggerQuantity::time, TriggerSense::rises_above, 1.}};
    seq.line_length = 30.;
    seq.extraction_time = 0.2;
    // q falls below 800 Pa at V = 40 m/s, t = 20 s.
    seq.release = {{TriggerQuantity::dynamic_pressure, TriggerSense::falls_below, 800.}};
    return seq;
}

TEST(OpeningPhases, StowedThroughReleasedWithEachTransitionAnEvent) {
    const OpeningSequence seq = sequence();
    ASSERT_TRUE(check_canopy_inflation(seq.canopy).empty());
    const std::vector<Fired> fired = drive(seq, OpeningState{}, 25.);
    std::vector<OpeningEventKind> kinds;
    for (const Fired& f : fired)
        if (f.kind != OpeningEventKind::drag_area_corner) kinds.push_back(f.kind);
    const std::vector<OpeningEventKind> expected = {OpeningEventKind::deploy,
                                                    OpeningEventKind::line_stretch,
                                                    OpeningEventKind::canopy_extraction,
                                                    OpeningEventKind::disreef,
                                                    OpeningEventKind::steady,
                                                    OpeningEventKind::release};
    ASSERT_EQ(kinds, expected);
    auto find = [&](OpeningEventKind k) {
        for (const Fired& f : fired)
            if (f.kind == k) return f;
        return Fired{};
    };
    EXPECT_NEAR(find(OpeningEventKind::deploy).time, 1., 1e-9);
    EXPECT_EQ(find(OpeningEventKind::deploy).after.phase, OpeningPhase::deploying);
    const Fired stretch = find(OpeningEventKind::line_stretch);
    EXPECT_NEAR(stretch.time, 3., 1e-9);  // 30 m at 15 m/s from t = 1 s
    EXPECT_EQ(stretch.after.phase, OpeningPhase::line_stretch);
    const Fired extraction = find(OpeningEventKind::canopy_extraction);
    EXPECT_NEAR(extraction.time, 3.2, 1e-9);
    EXPECT_EQ(extraction.after.phase, OpeningPhase::inflating);
    EXPECT_EQ(extraction.after.stage, 0);
    EXPECT_EQ(extraction.after.stage_start.drag_area, 5.);
    EXPECT_NEAR(extraction.after.stage_start.airspeed, 80. - 6.4, 1e-9);
    // Disreef at 4600 m (t = 8 s); stage 2 is skipped, so stage 3 starts from
    // stage 1's area then.
    const Fired disreef = find(OpeningEventKind::disreef);
    EXPECT_NEAR(disreef.time, 8., 1e-9);
    EXPECT_EQ(disreef.after.stage, 2);
    const StageTiming first = stage_timing(seq.canopy, 0, extraction.after.stage_start);
    const double reached = stage_drag_area(seq.canopy, 0, extraction.after.stage_start, first,
                                           disreef.time - extraction.time)
                               .drag_area;
    EXPECT_DOUBLE_EQ(disreef.after.stage_start.drag_area, reached);
    EXPECT_NEAR(disreef.after.stage_start.airspeed, 64., 1e-8);
    const Fired steady = find(OpeningEventKind::steady);
    EXPECT_NEAR(steady.time, disreef.time + disreef.after.timing.end_time, 1e-9);
    EXPECT_EQ(steady.after.phase, OpeningPhase::steady);
    const Fired release = find(OpeningEventKind::release);
    EXPECT_NEAR(release.time, 20., 1e-9);
    EXPECT_EQ(release.after.phase, OpeningPhase::released);
    EXPECT_EQ(opening_drag_area(seq, release.after, 21.).drag_area, 0.);
    EXPECT_EQ(opening_drag_area(seq, steady.after, 15.).drag_area, 800.);
}

TEST(OpeningPhases, DragAreaIsContinuousAcrossEveryTransitionAfterExtraction) {
    const OpeningSequence seq = sequence();
    const std::vector<Fired> fired = drive(seq, OpeningState{}, 25.);
    OpeningState before{};
    for (const Fired& f : fired) {
        if (f.kind == OpeningEventKind::disreef || f.kind == OpeningEventKind::steady ||
            f.kind == OpeningEventKind::drag_area_corner) {
            EXPECT_NEAR(opening_drag_area(seq, before, f.time).drag_area,
                        opening_drag_area(seq, f.after, f.time).drag_area, 1e-9)
                << phase_name(f.after.phase) << " at " << f.time;
        }
        before = f.after;
    }
}

TEST(OpeningPhases, CornersOfTheDragLawAreDeclaredAtThePeakAndTheEndOfRelaxation) {
    const OpeningSequence seq = sequence();
    const OpeningState s = start_at_line_stretch(seq, 2., flight(2.));
    int corners = 0;
    for (const OpeningEvent& e : armed_events(seq, s)) {
        if (e.kind != OpeningEventKind::drag_area_corner) continue;
        ++corners;
        EXPECT_TRUE(e.time_only);
        const double root = e.switching(0., flight(0.));
        EXPECT_TRUE(std::fabs(-root - (2. + s.timing.peak_time)) < 1e-12 ||
                    std::fabs(-root - (2. + s.timing.end_time)) < 1e-12);
    }
    EXPECT_EQ(corners, 2);
}

TEST(OpeningPhases, TheOneSeventyThreeStartInflatesAtOnce) {
    OpeningSequence seq = sequence();
    const OpeningState s = start_at_line_stretch(seq, 0., flight(0.));
    EXPECT_EQ(s.phase, OpeningPhase::inflating);
    EXPECT_EQ(s.stage, 0);
    EXPECT_EQ(s.stage_start.airspeed, 80.);
    // A single stage with nothing to fill is steady at once.
    seq.canopy.stages = {stage(800., 10., 1., 0.)};
    seq.canopy.initial_drag_area = 800.;
    EXPECT_EQ(start_at_line_stretch(seq, 0., flight(0.)).phase, OpeningPhase::steady);
}

TEST(OpeningTriggers, FireOnACrossingNotOnBeingArmedInside) {
    // A load trigger "falls below 1500 N": at t = 0 the load is 0 (already
    // below), so it fires only after the load has risen above and come back
    // down: sin^2(t/2) = 0.75 on the way down, t = 4 pi / 3.
    OpeningSequence seq = sequence();
    seq.canopy.stages[0].disreef = {{TriggerQuantity::load, TriggerSense::falls_below, 1500.}};
    OpeningState s = start_at_line_stretch(seq, 0., flight(0.));
    const std::vector<Fired> fired = drive(seq, s, 6.);
    double disreef = -1;
    for (const Fired& f : fired)
        if (f.kind == OpeningEventKind::disreef) disreef = f.time;
    EXPECT_NEAR(disreef, 4. * M_PI / 3., 1e-9);
}

TEST(OpeningTriggers, DescribedAndChecked) {
    const Trigger cutter{TriggerQuantity::time_from_line_stretch, TriggerSense::rises_above, 4.};
    EXPECT_EQ(describe(cutter), "cutter 4 s after line stretch");
    EXPECT_EQ(describe({TriggerQuantity::altitude, TriggerSense::falls_below, 3000.}),
              "altitude falls below 3000 m");
    EXPECT_DOUBLE_EQ(trigger_switching(cutter, 10., 5., FlightSample{}), 1.);
    std::vector<std::string> problems;
    check_trigger({TriggerQuantity::load, TriggerSense::rises_above, -1.}, "release[0]", problems);
    check_trigger({TriggerQuantity::altitude, TriggerSense::rises_above, NAN}, "deploy[1]",
                  problems);
    ASSERT_EQ(problems.size(), 2u);
    EXPECT_EQ(problems[0].rfind("release[0].value", 0), 0u);
    EXPECT_EQ(problems[1].rfind("deploy[1].value", 0), 0u);
}

}  // namespace
}  // namespace paraload

namespace paraload {
namespace {

TEST(OpeningInputs, SequenceProblemsNameTheCanopyAndTheTriggers) {
    OpeningSequence seq = sequence();
    EXPECT_TRUE(check_opening_sequence(seq).empty());
    seq.canopy.stages[2].overinflation = 0.5;
    seq.extraction_time = -1.;
    seq.release[0].value = -3.;  // a dynamic pressure below zero
    const std::vector<std::string> p = check_opening_sequence(seq);
    ASSERT_EQ(p.size(), 3u);
    EXPECT_EQ(p[0].rfind("canopy.stages[2].overinflation:", 0), 0u);
    EXPECT_EQ(p[1].rfind("extraction_time:", 0), 0u);
    EXPECT_EQ(p[2].rfind("release[0].value:", 0), 0u);
}

}  // namespace
}  // namespace paraload
