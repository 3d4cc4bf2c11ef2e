// Inflation by stages driving the model (decelerator.opening): the
// reduction to the sample's inflation table, the cutters and the drag
// area's corners located as events, a dynamic-pressure disreef located on
// the dense output, the infinite-mass check, and the fixed-step run's
// events at step resolution (docs/inflation.md, §6).
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "heavy_opening_case.hpp"
#include "paraload/dynamics/model.hpp"
#include "paraload/inflation/inflation_schedule.hpp"
#include "paraload/io/case/case_file.hpp"
#include "paraload/run/run_control.hpp"
#include "paraload/run/run_summary.hpp"
#include "text_file.hpp"

namespace paraload {
namespace {

using paraload::test::read_text;
using paraload::test::replaced;

const std::string kExamples = std::string(PARALOAD_TEST_DATA) + "/../examples";

IntegratorSettings dopri5() {
    IntegratorSettings s;
    s.method = IntegrationMethod::dopri5;
    return s;
}

struct Sample {
    double t, drag_area, reference_area, airspeed, q, tension, added_mass;
};

struct Observed {
    RunResult result;
    std::vector<Sample> steps;
};

Observed run(const CaseRun& cr, const IntegratorSettings& s) {
    const Model m = build_model(cr.input, cr.options);
    Observed r;
    StepObserver obs;
    obs.on_step = [&](double t, const State&, const Evaluation& e) {
        r.steps.push_back({t, e.decel_drag_area_at_zero_incidence, e.inflation.area,
                           e.decelerator.airspeed, e.decelerator.dynamic_pressure, e.tether.tension,
                           e.inflation.added_mass});
    };
    r.result = run_case(m, 1, s, &obs);
    return r;
}

std::vector<const Event*> of_kind(const RunResult& r, EventKind k) {
    std::vector<const Event*> out;
    for (const Event& e : r.events)
        if (e.kind == k) out.push_back(&e);
    return out;
}

// The sample's table (examples/sample_manual.toml) and C_A at zero incidence.
constexpr double kFt2 = 0.09290304;
constexpr double kCa0 = 0.5;
constexpr double kD0 = 151 * 0.3048;
InflationSchedule sample_table() {
    InflationSchedule s;
    s.time = {0, 2, 10, 14, 30, 38, 1000};
    for (double a : {30., 4000., 4000., 12000., 12000., 35600., 35600.}) s.area.push_back(a * kFt2);
    s.added_mass = std::vector<double>(7, 0.);
    s.pitch_inertia = std::vector<double>(7, 1.);
    return s;
}

// With e = 0 the fill time is n D0 sqrt(dlambda), whatever the speed: the
// stages with j = 1, C_o = 1, n = t_f / (D0 sqrt(dlambda)) and cutters at
// 10 s and 30 s are the table's three linear ramps.
std::string reduction_case() {
    std::string text = read_text(kExamples + "/reefed_main.toml");
    const double s_full = 17800;
    const double dl[3] = {(2000 - 15) / s_full, 4000 / s_full, 11800 / s_full};
    const double tf[3] = {2, 4, 8};
    const char* old_n[3] = {"fill_constant = 24.39", "fill_constant = 22.49",
                            "fill_constant = 12.77"};
    for (int i = 0; i < 3; ++i) {
        char n[96];
        std::snprintf(n, sizeof n, "velocity_exponent = 0\nfill_constant = %.17g",
                      tf[i] / (kD0 * std::sqrt(dl[i])));
        text = replaced(text, old_n[i], n);
    }
    return text;
}

TEST(OpeningModel, StagesReproduceTheSampleTablesDragArea) {
    const CaseFile f = parse_case_toml(reduction_case(), "reduction.toml");
    const InflationSchedule table = sample_table();
    for (const auto& settings : {dopri5(), IntegratorSettings{}}) {
        const Observed r = run(f.runs.front(), settings);
        ASSERT_EQ(r.result.end_reason, EndReason::end_time);
        ASSERT_GT(r.steps.size(), 100u);
        double worst = 0;
        for (const Sample& s : r.steps) {
            const double table_s = kCa0 * inflation_at(table, s.t).area;
            worst = std::max(worst, std::fabs(s.drag_area - table_s));
            // The model's reference area is S / C_A0.
            EXPECT_NEAR(s.reference_area * kCa0, s.drag_area, 1e-12 * s.drag_area);
        }
        EXPECT_LT(worst, 1e-9 * 17800 * kFt2) << "method " << static_cast<int>(settings.method);
    }
}

TEST(OpeningModel, CuttersAndCornersAreLocatedEvents) {
    const CaseFile f = parse_case_toml(reduction_case(), "reduction.toml");
    const Observed r = run(f.runs.front(), dopri5());
    const auto stages = of_kind(r.result, EventKind::opening_stage);
    ASSERT_EQ(stages.size(), 3u);  // line stretch, two disreefs
    EXPECT_EQ(stages[0]->time, 0.);
    EXPECT_NEAR(stages[1]->time, 10., 1e-9);
    EXPECT_NEAR(stages[2]->time, 30., 1e-9);
    const auto corners = of_kind(r.result, EventKind::opening_corner);
    ASSERT_EQ(corners.size(), 2u);
    EXPECT_NEAR(corners[0]->time, 2., 1e-9);
    EXPECT_NEAR(corners[1]->time, 14., 1e-9);
    const auto steady = of_kind(r.result, EventKind::opening_steady);
    ASSERT_EQ(steady.size(), 1u);
    EXPECT_NEAR(steady[0]->time, 38., 1e-9);
    for (const Event& e : r.result.events) EXPECT_TRUE(e.located);
    // An accepted state lies at each event: the step was landed there.
    for (const Event* e : stages) {
        bool landed = false;
        for (const Sample& s : r.steps) landed = landed || s.t == e->time;
        EXPECT_TRUE(landed) << e->description;
    }
}

TEST(OpeningModel, FixedStepRunReportsTheEventsAtTheirSteps) {
    const CaseFile f = parse_case_toml(reduction_case(), "reduction.toml");
    const Observed r = run(f.runs.front(), IntegratorSettings{});
    const auto stages = of_kind(r.result, EventKind::opening_stage);
    ASSERT_EQ(stages.size(), 3u);
    EXPECT_NEAR(stages[1]->time, 10., 1e-9);  // DT = 0.025 s divides 10 s and 30 s
    EXPECT_NEAR(stages[2]->time, 30., 1e-9);
    EXPECT_FALSE(stages[1]->located);
}

// A disreef on the decelerator's dynamic pressure, located on the dense
// output: the q at the event is the trigger's value, and the stage before
// held to it.
TEST(OpeningModel, DynamicPressureDisreefIsLocated) {
    std::string text = read_text(kExamples + "/reefed_main.toml");
    text = replaced(text, "disreef = { time_from_line_stretch = \"10 s\" }",
                    "disreef = { dynamic_pressure_below = \"6 kPa\" }");
    const CaseFile f = parse_case_toml(text, "q.toml");
    const Observed r = run(f.runs.front(), dopri5());
    const auto stages = of_kind(r.result, EventKind::opening_stage);
    ASSERT_EQ(stages.size(), 3u);
    const double t = stages[1]->time;
    EXPECT_GT(t, 2.);
    EXPECT_LT(t, 30.);
    // q just before and just after the event straddle 6 kPa.
    double before = NAN, after = NAN;
    for (const Sample& s : r.steps) {
        if (s.t < t) before = s.q;
        if (s.t >= t && std::isnan(after)) after = s.q;
    }
    EXPECT_GT(before, 6000.);
    EXPECT_LE(after, 6000. * (1 + 1e-6));
    EXPECT_NEAR(after, 6000., 6000. * 1e-6);
}

// Infinite mass: a forebody a thousand times heavier is not slowed by the
// opening (gravity, on, still speeds it up); with one stage (C_o = 1.3, j = 2) the decelerator's
// drag q S peaks at C_o q S_i at t_p, and S first reaches S_i at
// t_f = n D0 sqrt(dlambda) / V0.
TEST(OpeningModel, InfiniteMassReachesOverinflationAtTheFillTime) {
    std::string text = test::heavy_one_stage_case();
    text = replaced(text, "end_time = \"45 s\"", "end_time = \"3.2 s\"");
    // Tail first along the path (alpha 180 deg): the heavy forebody cannot
    // turn, and the sample's 166 deg would have the riser pull from behind
    // the bridle.
    text = replaced(text, "pitch = \"90 deg\"", "pitch = \"104 deg\"");
    const CaseFile f = parse_case_toml(text, "heavy.toml");
    const Observed r = run(f.runs.front(), dopri5());
    ASSERT_EQ(r.result.end_reason, EndReason::end_time);
    const double v0 = r.steps.front().airspeed;
    const double s_full = 17800 * kFt2, s0 = 15 * kFt2;
    const double dl = (s_full - s0) / s_full;
    const double tf = 10 * kD0 * std::sqrt(dl) / v0;
    const double overfill = (1.3 - s0 / s_full) / dl;
    const double tp = tf * std::pow(overfill, 0.5);
    const auto corners = of_kind(r.result, EventKind::opening_corner);
    ASSERT_EQ(corners.size(), 1u);
    EXPECT_NEAR(corners[0]->time, tp, 1e-9);
    // The peak: S is C_o S_i at the corner, the drag C_o q S_i, and the
    // riser carries it (the decelerator moves with the forebody). Gravity
    // is on, so q goes on rising past the peak: the drag is compared at it.
    const Sample* at_peak = nullptr;
    for (const Sample& s : r.steps)
        if (s.t == corners[0]->time) at_peak = &s;
    ASSERT_NE(at_peak, nullptr);
    EXPECT_NEAR(at_peak->drag_area, 1.3 * s_full, 1e-9 * s_full);
    const double force = 1.3 * at_peak->q * s_full;
    EXPECT_NEAR(at_peak->tension, force, 0.05 * force);
    // S first reaches S_i at t_f.
    double reached = NAN;
    for (std::size_t i = 1; i < r.steps.size(); ++i)
        if (std::isnan(reached) && r.steps[i].drag_area >= s_full) {
            const Sample& a = r.steps[i - 1];
            const Sample& b = r.steps[i];
            // S is quadratic in t: the crossing from S0 + (S_i - S0)(t/t_f)^2.
            const double ka = std::sqrt((a.drag_area - s0) / (s_full - s0));
            const double kb = std::sqrt((b.drag_area - s0) / (s_full - s0));
            reached = a.t + (1 - ka) / (kb - ka) * (b.t - a.t);
        }
    EXPECT_NEAR(reached, tf, 1e-9);
}

// A cutter at 0 s fires at the start: the second stage starts at once,
// from the initial drag area and at the initial airspeed.
TEST(OpeningModel, CutterAtTheStartFiresAtOnce) {
    std::string text = read_text(kExamples + "/reefed_main.toml");
    text = replaced(text, "disreef = { time_from_line_stretch = \"10 s\" }",
                    "disreef = { time_from_line_stretch = 0 }");
    text = replaced(text, "end_time = \"45 s\"", "end_time = \"5 s\"");
    const CaseFile f = parse_case_toml(text, "zero.toml");
    for (const auto& settings : {dopri5(), IntegratorSettings{}}) {
        const Observed r = run(f.runs.front(), settings);
        const auto stages = of_kind(r.result, EventKind::opening_stage);
        ASSERT_EQ(stages.size(), 2u);
        EXPECT_EQ(stages[1]->time, 0.);
        EXPECT_NE(stages[1]->description.find("stage 2 of 3 from S = 1.39355 m^2 at V = 187.452"),
                  std::string::npos)
            << stages[1]->description;
        // t_f = 22.49 D0 sqrt((6000 - 15) / 17800) / 187.45 m/s = 3.2 s: S_2 by the end.
        EXPECT_NEAR(r.steps.back().drag_area, 6000 * kFt2, 1e-9 * 6000 * kFt2);
    }
}

// The summary's phases: one per stage and the steady end, each starting at
// its event, their peaks within the run's.
TEST(OpeningModel, SummaryListsThePhases) {
    const CaseFile f = read_case_file(kExamples + "/reefed_main.toml");
    const Model m = build_model(f.runs.front().input, f.runs.front().options);
    SummaryRecorder recorder(m);
    const StepObserver obs = recorder.observer();
    const RunResult r = run_case(m, 1, dopri5(), &obs);
    const RunSummary s = recorder.finish(r, 0.);
    ASSERT_EQ(s.phases.size(), 4u);
    const char* names[] = {"reefed stage 1", "reefed stage 2", "full open", "steady"};
    const auto starts = of_kind(r, EventKind::opening_stage);
    const auto steady = of_kind(r, EventKind::opening_steady);
    ASSERT_EQ(starts.size(), 3u);
    ASSERT_EQ(steady.size(), 1u);
    double largest = 0;
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(s.phases[i].name, names[i]);
        EXPECT_EQ(s.phases[i].start, i < 3 ? starts[i]->time : steady[0]->time);
        EXPECT_GE(s.phases[i].tension.time, s.phases[i].start);
        if (i < 3) {
            EXPECT_LE(s.phases[i].tension.time, s.phases[i + 1].start);
        }
        largest = std::max(largest, s.phases[i].tension.magnitude);
    }
    // The phases see the accepted states; the run's peak is located between them.
    EXPECT_LE(largest, r.peak_tension);
    EXPECT_GT(largest, 0.999 * r.peak_tension);
    EXPECT_EQ(s.phases[0].tension.magnitude, largest);  // the first stage's opening shock
}

// The case without an opening runs the table exactly as before: the opening
// changes nothing the table model computes (same events, same peak).
TEST(OpeningModel, TheTableModelIsUntouched) {
    const CaseFile f = read_case_file(kExamples + "/sample_manual.toml");
    const Observed r = run(f.runs.front(), dopri5());
    EXPECT_TRUE(of_kind(r.result, EventKind::opening_stage).empty());
    EXPECT_EQ(of_kind(r.result, EventKind::inflation_breakpoint).size(), 2u);
    for (const Sample& s : r.steps) EXPECT_EQ(s.drag_area, 0.);
}

}  // namespace
}  // namespace paraload
