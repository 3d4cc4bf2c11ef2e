// The run summary: its peaks are the maxima over every step (checked
// against a run that prints every step), its JSON reads back, and a slack
// bridle leg gives intervals that match the printed LT0 to one step.
#include "paraload/run/run_summary.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "paraload/dynamics/model.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/io/output/summary_json.hpp"
#include "paraload/run/print_record_builder.hpp"
#include "paraload/run/run_control.hpp"

namespace paraload {
namespace {

const char* const kDeck = PARALOAD_TEST_DATA "/validation/data/sample.deck";

Case sample_case() {
    return read_deck_file(kDeck).runs.at(0);
}

Case printing_every_step(Case c) {
    c.run.print_every1 = 1;
    c.run.print_every2 = 1;
    return c;
}

struct Observed {
    RunResult result;
    RunSummary summary;
};

Observed run_observed(const Case& c, const ModelOptions& options) {
    const Model model = build_model(c, options);
    SummaryRecorder recorder(model);
    const StepObserver observer = recorder.observer();
    const auto start = std::chrono::steady_clock::now();
    Observed o;
    o.result = run_case(model, 1, &observer);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    o.summary = recorder.finish(o.result, wall);
    return o;
}

// The largest |field| over the printed blocks, its signed value and time
// (the first block reaching it, as the recorder keeps the first).
Peak block_peak(const RunResult& r, double PrintRecord::*field) {
    Peak p;
    for (const PrintRecord& b : r.blocks) {
        const double v = b.*field;
        if (!p.observed || std::abs(v) > p.magnitude) {
            p = {std::abs(v), v, b.time, true};
        }
    }
    return p;
}

struct Quantity {
    const char* name;
    double PrintRecord::*field;
    Peak RunSummary::*peak;
};
const Quantity kQuantities[] = {
    {"TENS", &PrintRecord::riser_tension, &RunSummary::tension},
    {"NA", &PrintRecord::axial_load_g, &RunSummary::axial_load},
    {"NN", &PrintRecord::normal_load_g, &RunSummary::normal_load},
    {"NAP", &PrintRecord::decel_axial_load_g, &RunSummary::decel_axial_load},
    {"NNP", &PrintRecord::decel_normal_load_g, &RunSummary::decel_normal_load},
    {"DYPR", &PrintRecord::dynamic_pressure, &RunSummary::dynamic_pressure},
    {"DYPRP", &PrintRecord::decel_dynamic_pressure, &RunSummary::decel_dynamic_pressure},
    {"ALPDEG", &PrintRecord::angle_of_attack_deg, &RunSummary::alpha},
    {"ALPPDE", &PrintRecord::decel_angle_of_attack_deg, &RunSummary::decel_alpha},
};

// Under the manual's equations the right-hand side is a function of the
// state, so the printed block and the step's first call evaluate the same
// state identically: with DTP = 1 every accepted state is printed and the
// peaks must be the blocks' maxima exactly, times included.
TEST(Summary, PeaksAreTheMaximaOfARunPrintingEveryStepManualEquations) {
    const Observed o = run_observed(printing_every_step(sample_case()), ModelOptions::manual());
    ASSERT_GT(o.result.blocks.size(), 500u);
    for (const Quantity& q : kQuantities) {
        const Peak expected = block_peak(o.result, q.field);
        const Peak& got = o.summary.*q.peak;
        EXPECT_TRUE(got.observed) << q.name;
        EXPECT_EQ(got.magnitude, expected.magnitude) << q.name;
        EXPECT_EQ(got.value, expected.value) << q.name;
        EXPECT_EQ(got.time, expected.time) << q.name;
    }
    EXPECT_EQ(o.summary.tension.magnitude, o.result.peak_tension);
    EXPECT_EQ(o.summary.tension.time, o.result.peak_tension_time);
    // One observed state per step plus the final one.
    EXPECT_EQ(o.summary.observed_states, o.result.steps + 1);
    EXPECT_EQ(o.summary.steps, o.result.steps);
    EXPECT_EQ(o.summary.rhs_evaluations, o.result.rhs_evaluations);
}

// Under the 1973 call sequence a printed step calls SUBR once to print
// (label 101), and the step's first call then evaluates the same state again,
// starting from the bridle memory the print call left (the lagged
// iteration, one pass per call): the two evaluations of one state differ in
// everything that depends on the tether (TENS, LT, the accelerations, so NA,
// NN, NAP, NNP), and agree exactly in what depends on the state alone (DYPR,
// DYPRP, ALPDEG, ALPPDE). The recorder sees the step's evaluation (the one
// the integrator uses). So: the state-only peaks equal the blocks' exactly;
// the tether-dependent ones differ from the blocks' by no more than the
// largest difference between the two evaluations of one state (measured on
// the sample: 1e-3 of the peak for TENS, 2.7 % for NAP); and every peak
// equals the maximum over an independent record of the observed evaluations.
TEST(Summary, PeaksMatchTheBlocksUnderThe1973CallSequence) {
    const Case c = printing_every_step(sample_case());
    const Model model = build_model(c, ModelOptions::listing_1973());
    SummaryRecorder recorder(model);
    std::vector<PrintRecord> seen;
    const StepObserver both = combine_observers(
        {recorder.observer(), StepObserver{[&](double t, const State& s, const Evaluation& e) {
             seen.push_back(build_print_record(model, t, s, e));
         }}});
    const RunResult result = run_case(model, 1, &both);
    const RunSummary summary = recorder.finish(result, 0);
    EXPECT_EQ(summary.tension.magnitude, result.peak_tension);
    EXPECT_EQ(summary.tension.time, result.peak_tension_time);

    // The block printed at each observed state: every step's start, then the
    // final block (DTP = 1 also prints a block just before it, at the same T,
    // from the memory of the previous step).
    ASSERT_EQ(seen.size(), static_cast<std::size_t>(result.steps) + 1);
    ASSERT_EQ(result.final_block, static_cast<int>(result.blocks.size()) - 1);
    std::vector<const PrintRecord*> printed;
    for (std::size_t i = 0; i + 1 < seen.size(); ++i) printed.push_back(&result.blocks.at(i));
    printed.push_back(&result.blocks.back());
    for (std::size_t i = 0; i < seen.size(); ++i) ASSERT_EQ(seen[i].time, printed[i]->time) << i;

    const std::set<std::string> state_only{"DYPR", "DYPRP", "ALPDEG", "ALPPDE"};
    for (const Quantity& q : kQuantities) {
        double gap = 0;  // the largest difference between the two evaluations of one state
        Peak expected;   // over the independent record
        for (std::size_t i = 0; i < seen.size(); ++i) {
            gap = std::max(gap, std::abs(seen[i].*q.field - printed[i]->*q.field));
            const double v = seen[i].*q.field;
            if (!expected.observed || std::abs(v) > expected.magnitude)
                expected = {std::abs(v), v, seen[i].time, true};
        }
        const Peak& got = summary.*q.peak;
        EXPECT_EQ(got.magnitude, expected.magnitude) << q.name;
        EXPECT_EQ(got.value, expected.value) << q.name;
        EXPECT_EQ(got.time, expected.time) << q.name;

        const Peak blocks = block_peak(result, q.field);
        if (state_only.count(q.name)) {
            EXPECT_EQ(gap, 0.0) << q.name;
            EXPECT_EQ(got.magnitude, blocks.magnitude) << q.name;
            EXPECT_EQ(got.time, blocks.time) << q.name;
        } else {
            EXPECT_GT(gap, 0.0) << q.name << ": the 1973 print call no longer differs?";
            EXPECT_LE(gap, 0.03 * blocks.magnitude) << q.name;
            EXPECT_LE(std::abs(got.magnitude - blocks.magnitude), gap) << q.name;
        }
    }
}

// With the sample's own print schedule (every other step) the summary sees
// the steps in between: its peaks are never below the printed ones.
TEST(Summary, PeaksCoverStepsThatAreNotPrinted) {
    const Observed o = run_observed(sample_case(), ModelOptions::manual());
    const Observed every = run_observed(printing_every_step(sample_case()), ModelOptions::manual());
    for (const Quantity& q : kQuantities) {
        EXPECT_GE((o.summary.*q.peak).magnitude, block_peak(o.result, q.field).magnitude) << q.name;
        // Printing does not change a pure run: the same peaks either way.
        EXPECT_EQ((o.summary.*q.peak).magnitude, (every.summary.*q.peak).magnitude) << q.name;
    }
}

TEST(Summary, EndOfRunAndWork) {
    const Observed o = run_observed(sample_case(), ModelOptions::listing_1973());
    const RunSummary& s = o.summary;
    EXPECT_EQ(s.end_reason, EndReason::end_time);
    const PrintRecord& last = o.result.blocks.at(static_cast<std::size_t>(o.result.final_block));
    EXPECT_EQ(s.end_time, last.time);
    EXPECT_GT(s.end_time, sample_case().run.end_time);
    EXPECT_EQ(s.end_altitude, last.altitude);
    EXPECT_EQ(s.end_range, last.range);
    EXPECT_GT(s.wall_time, 0);
    // The HEADER card, "MAIN PAR. DEPLOY ... GAM=-76 DEG", trailing blanks removed.
    EXPECT_EQ(s.title.rfind("MAIN PAR. DEPLOY THRU 1ST STAGE OF REEFING", 0), 0u) << s.title;
    EXPECT_EQ(s.title.back(), 'G');
    EXPECT_EQ(s.diagnostics.size(), o.result.diagnostics.size());
}

// After a numerical failure there is no final block: the end is the last
// finite observed state, and the failure's time comes from the fatal
// diagnostic. (Made by hand: whether a given step size fails depends on the
// physics, which is not what this tests.)
TEST(Summary, NumericalFailureEndsAtTheLastFiniteState) {
    const Model model = build_model(sample_case(), ModelOptions::manual());
    SummaryRecorder recorder(model);
    Evaluation e{};
    State s{};
    s.forebody.x = 40;
    s.forebody.z = 5900;
    recorder.on_step(0.8, s, e);
    s.forebody.x = 42.5;
    s.forebody.z = 5911.5;
    recorder.on_step(1.0, s, e);
    s.forebody.z = std::nan("");
    recorder.on_step(1.2, s, e);
    RunResult r;
    r.end_reason = EndReason::numerical_failure;
    r.final_block = -1;
    r.diagnostics.push_back(
        {Diagnostic::Severity::fatal, 1.1, 0, "non-finite", "numerical failure at T = 1.1 s"});
    const RunSummary sum = recorder.finish(r, 0);
    EXPECT_EQ(sum.end_reason, EndReason::numerical_failure);
    EXPECT_EQ(sum.end_time, 1.0);
    EXPECT_EQ(sum.end_altitude, 5911.5);
    EXPECT_EQ(sum.end_range, 42.5);
    EXPECT_EQ(sum.failure_time, 1.1);
    std::ostringstream out;
    write_summary_json(out, {sum}, {"x.deck", "manual", {}});
    const nlohmann::json j = nlohmann::json::parse(out.str())["runs"][0];
    EXPECT_EQ(j.at("end_reason"), "numerical_failure");
    EXPECT_EQ(j.at("failure_time_s").get<double>(), 1.1);
    EXPECT_EQ(j.at("diagnostics")[0].at("severity"), "fatal");
    std::ostringstream text;
    print_summary(text, sum);
    EXPECT_NE(text.str().find("ended by numerical failure at T = 1.1000 s"), std::string::npos)
        << text.str();
}

TEST(Summary, CountsNonConvergedBridleIterations) {
    // A case whose evaluations do not converge cannot be made cheaply from
    // the sample; drive the recorder directly with hand-made evaluations.
    const Model model = build_model(sample_case(), ModelOptions::manual());
    SummaryRecorder recorder(model);
    Evaluation e{};
    const State s{};
    e.tether.converged = false;
    recorder.on_step(0.0, s, e);
    recorder.on_step(0.025, s, e);
    e.tether.converged = true;
    recorder.on_step(0.05, s, e);
    RunResult r;
    for (int i = 0; i < 20; ++i)
        r.diagnostics.push_back(
            {Diagnostic::Severity::warning, 0.0, 0, "bridle-not-converged", "x"});
    EXPECT_EQ(recorder.finish(r, 0).not_converged_observed, 2);
    EXPECT_EQ(recorder.finish(r, 0).not_converged_all_calls, 20);
    r.diagnostics.push_back({Diagnostic::Severity::warning, 0.05, 0, "bridle-not-converged-count",
                             "bridle iteration did not converge at 57 calls in all (the first 20 "
                             "listed)"});
    EXPECT_EQ(recorder.finish(r, 0).not_converged_all_calls, 57);
}

TEST(Summary, IntervalsOpenAndCloseAtObservedStates) {
    const Model model = build_model(sample_case(), ModelOptions::manual());
    SummaryRecorder recorder(model);
    const State s{};
    Evaluation e{};
    e.tether.riser.LT = 10;
    e.tether.unstretched_length = 9;
    auto at = [&](double t, BridleConfiguration c, bool riser_slack) {
        e.tether.configuration = c;
        e.tether.riser.LT = riser_slack ? 8 : 10;
        recorder.on_step(t, s, e);
    };
    using BC = BridleConfiguration;
    at(0.0, BC::both_legs, false);
    at(0.1, BC::at_attach_point2, false);  // leg 1 slack from 0.1
    at(0.2, BC::at_attach_point1, true);   // leg 2 slack from 0.2, riser slack
    at(0.3, BC::both_legs, true);
    at(0.4, BC::both_legs, false);
    at(0.5, BC::at_attach_point1, false);  // still slack at the end
    const RunSummary sum = recorder.finish(RunResult{}, 0);
    ASSERT_EQ(sum.bridle_slack.size(), 3u);
    EXPECT_EQ(sum.bridle_slack[0].leg, SlackLeg::leg1);
    EXPECT_EQ(sum.bridle_slack[0].start, 0.1);
    EXPECT_EQ(sum.bridle_slack[0].end, 0.2);
    EXPECT_EQ(sum.bridle_slack[1].leg, SlackLeg::leg2);
    EXPECT_EQ(sum.bridle_slack[1].start, 0.2);
    EXPECT_EQ(sum.bridle_slack[1].end, 0.3);
    EXPECT_FALSE(sum.bridle_slack[1].open_at_end);
    EXPECT_EQ(sum.bridle_slack[2].start, 0.5);
    EXPECT_EQ(sum.bridle_slack[2].end, 0.5);
    EXPECT_TRUE(sum.bridle_slack[2].open_at_end);
    ASSERT_EQ(sum.riser_slack.size(), 1u);
    EXPECT_EQ(sum.riser_slack[0].start, 0.2);
    EXPECT_EQ(sum.riser_slack[0].end, 0.4);
}

// The sample with an initial pitch rate THED = 60 deg/s: the forebody
// swings, and bridle leg LH1 goes slack at about 0.05 s. Printing every step,
// the intervals must match where the printed LT0 leaves and returns to LTR
// (LT0 = LTR with both legs taut, LTR + the taut leg's length otherwise), to
// one step.
TEST(Summary, SlackBridleLegIntervalsMatchTheCsvLt0) {
    Case c = printing_every_step(sample_case());
    c.initial.pitch_rate = 60.0 * std::numbers::pi / 180.0;
    const Observed o = run_observed(c, ModelOptions::manual());
    const RunSummary& s = o.summary;
    ASSERT_FALSE(s.bridle_slack.empty());
    EXPECT_NEAR(s.bridle_slack.front().start, 0.05, 0.026);

    // The intervals seen in the printed LT0 column.
    struct Seen {
        double start, end;
        double lt0;
    };
    std::vector<Seen> seen;
    bool open = false;
    const double ltr = c.riser.length;
    for (const PrintRecord& b : o.result.blocks) {
        const bool slack = b.riser_unstretched_length != ltr;
        if (open && (!slack || b.riser_unstretched_length != seen.back().lt0)) {
            seen.back().end = b.time;
            open = false;
        }
        if (slack && !open) {
            seen.push_back({b.time, b.time, b.riser_unstretched_length});
            open = true;
        }
    }
    if (open) seen.back().end = o.result.blocks.back().time;

    ASSERT_EQ(s.bridle_slack.size(), seen.size());
    const double step = std::max(c.run.step1, c.run.step2) + 1e-9;
    for (std::size_t i = 0; i < seen.size(); ++i) {
        EXPECT_NEAR(s.bridle_slack[i].start, seen[i].start, step) << "interval " << i;
        EXPECT_NEAR(s.bridle_slack[i].end, seen[i].end, step) << "interval " << i;
        const double taut_leg =
            s.bridle_slack[i].leg == SlackLeg::leg1 ? c.bridle.leg2_length : c.bridle.leg1_length;
        EXPECT_NEAR(seen[i].lt0, ltr + taut_leg, 1e-9) << "interval " << i;
    }
}

TEST(Summary, JsonReadsBackWithTheRequiredKeys) {
    const Observed o = run_observed(sample_case(), ModelOptions::listing_1973());
    RunSummary second = o.summary;
    second.run_number = 2;
    second.bridle_slack.push_back({0.05, 0.375, SlackLeg::leg1, false});
    second.riser_slack.push_back({1.0, 1.25, true});
    std::ostringstream out;
    write_summary_json(out, {o.summary, second}, {"sample.deck", "1973", {}});
    const nlohmann::json doc = nlohmann::json::parse(out.str());
    EXPECT_EQ(doc.at("file"), "sample.deck");
    EXPECT_EQ(doc.at("equations"), "1973");
    ASSERT_EQ(doc.at("runs").size(), 2u);
    for (const char* key :
         {"peak_tension_N", "peak_tension_time_s", "end_reason", "end_time_s", "steps",
          "rhs_evaluations", "print_evaluations", "peak_axial_load_g", "peak_axial_load_time_s",
          "decelerator_peak_dynamic_pressure_Pa", "bridle_slack_intervals", "riser_slack_intervals",
          "bridle_iterations_not_converged", "end_altitude_m", "end_range_m", "wall_time_s",
          "diagnostics"})
        EXPECT_TRUE(doc["runs"][0].contains(key)) << key;

    const nlohmann::json& j = doc["runs"][0];
    const RunSummary& s = o.summary;
    EXPECT_EQ(j.at("run").get<int>(), 1);
    EXPECT_EQ(j.at("title").get<std::string>(), s.title);
    EXPECT_EQ(j.at("peak_tension_N").get<double>(), s.tension.magnitude);
    EXPECT_EQ(j.at("peak_tension_time_s").get<double>(), s.tension.time);
    EXPECT_EQ(j.at("peak_axial_load_g").get<double>(), s.axial_load.magnitude);
    EXPECT_EQ(j.at("peak_axial_load_signed_g").get<double>(), s.axial_load.value);
    EXPECT_EQ(j.at("peak_axial_load_time_s").get<double>(), s.axial_load.time);
    EXPECT_EQ(j.at("peak_normal_load_g").get<double>(), s.normal_load.magnitude);
    EXPECT_EQ(j.at("decelerator_peak_axial_load_g").get<double>(), s.decel_axial_load.magnitude);
    EXPECT_EQ(j.at("decelerator_peak_normal_load_time_s").get<double>(), s.decel_normal_load.time);
    EXPECT_EQ(j.at("peak_dynamic_pressure_Pa").get<double>(), s.dynamic_pressure.magnitude);
    EXPECT_EQ(j.at("decelerator_peak_dynamic_pressure_Pa").get<double>(),
              s.decel_dynamic_pressure.magnitude);
    EXPECT_EQ(j.at("max_abs_alpha_deg").get<double>(), s.alpha.magnitude);
    EXPECT_EQ(j.at("decelerator_max_abs_alpha_signed_deg").get<double>(), s.decel_alpha.value);
    EXPECT_EQ(j.at("end_reason").get<std::string>(), "end_time");
    EXPECT_EQ(j.at("end_time_s").get<double>(), s.end_time);
    EXPECT_EQ(j.at("end_altitude_m").get<double>(), s.end_altitude);
    EXPECT_EQ(j.at("end_range_m").get<double>(), s.end_range);
    EXPECT_EQ(j.at("steps").get<long>(), s.steps);
    EXPECT_EQ(j.at("rhs_evaluations").get<long>(), s.rhs_evaluations);
    EXPECT_EQ(j.at("wall_time_s").get<double>(), s.wall_time);
    EXPECT_EQ(j.at("bridle_iterations_not_converged").get<long>(), s.not_converged_observed);
    EXPECT_EQ(j.at("diagnostics").size(), s.diagnostics.size());
    for (std::size_t i = 0; i < s.diagnostics.size(); ++i) {
        EXPECT_EQ(j["diagnostics"][i].at("code").get<std::string>(), s.diagnostics[i].code);
        EXPECT_EQ(j["diagnostics"][i].at("time_s").get<double>(), s.diagnostics[i].time);
        EXPECT_EQ(j["diagnostics"][i].at("message").get<std::string>(), s.diagnostics[i].message);
        EXPECT_TRUE(j["diagnostics"][i].at("severity") == "warning" ||
                    j["diagnostics"][i].at("severity") == "fatal");
    }

    const nlohmann::json& j2 = doc["runs"][1];
    ASSERT_EQ(j2.at("bridle_slack_intervals").size(), 1u);
    EXPECT_EQ(j2["bridle_slack_intervals"][0].at("start_s").get<double>(), 0.05);
    EXPECT_EQ(j2["bridle_slack_intervals"][0].at("end_s").get<double>(), 0.375);
    EXPECT_EQ(j2["bridle_slack_intervals"][0].at("slack_leg"), "LH1");
    ASSERT_EQ(j2.at("riser_slack_intervals").size(), 1u);
    EXPECT_EQ(j2["riser_slack_intervals"][0].at("end_s").get<double>(), 1.25);
    EXPECT_TRUE(j2["riser_slack_intervals"][0].at("open_at_end").get<bool>());
}

TEST(Summary, EventsInJsonAndInThePrintedBlock) {
    RunResult r;
    r.events = {{2.0, EventKind::inflation_breakpoint, "inflation table corner TTI(2) = 2 s", true},
                {2.5, EventKind::riser_slack, "riser slack (LT < LT0): no tension", true},
                {14.0, EventKind::end_time, "T = TTT = 14 s", true}};
    const RunSummary s =
        SummaryRecorder(build_model(sample_case(), ModelOptions::manual())).finish(r, 0.);
    ASSERT_EQ(s.events.size(), 3u);
    std::ostringstream out;
    write_summary_json(out, {s}, {});
    const nlohmann::json events = nlohmann::json::parse(out.str())["runs"][0].at("events");
    ASSERT_EQ(events.size(), 3u);
    EXPECT_EQ(events[1].at("time_s").get<double>(), 2.5);
    EXPECT_EQ(events[1].at("kind"), "riser-slack");
    EXPECT_EQ(events[1].at("description"), "riser slack (LT < LT0): no tension");
    EXPECT_TRUE(events[1].at("located").get<bool>());
    std::ostringstream text;
    print_summary(text, s);
    EXPECT_NE(text.str().find("events                 3 located: 1 inflation-breakpoint, 1 "
                              "riser-slack, 1 end-time\n"),
              std::string::npos)
        << text.str();
}

TEST(Summary, EndReasonNamesInJson) {
    RunSummary s;
    for (auto [reason, name] : {std::pair{EndReason::end_time, "end_time"},
                                {EndReason::end_altitude, "end_altitude"},
                                {EndReason::numerical_failure, "numerical_failure"}}) {
        s.end_reason = reason;
        std::ostringstream out;
        write_summary_json(out, {s}, {});
        EXPECT_EQ(nlohmann::json::parse(out.str())["runs"][0].at("end_reason"), name);
    }
}

TEST(Summary, PrintedBlockIsShortAndNamesThePeaks) {
    const Observed o = run_observed(sample_case(), ModelOptions::listing_1973());
    std::ostringstream out;
    print_summary(out, o.summary);
    const std::string text = out.str();
    const auto lines = std::count(text.begin(), text.end(), '\n');
    EXPECT_GE(lines, 8);
    EXPECT_LE(lines, 12);
    char tension[64];
    std::snprintf(tension, sizeof tension, "%.1f N at T = %.3f s", o.summary.tension.magnitude,
                  o.summary.tension.time);
    EXPECT_NE(text.find(tension), std::string::npos) << text;
    for (const char* word : {"ended by time", "axial g", "normal g", "dynamic pressure",
                             "max |alpha|", "slack", "steps", "evaluations"})
        EXPECT_NE(text.find(word), std::string::npos) << word << "\n" << text;
}

TEST(Summary, CombinedObserversAllSeeEveryStep) {
    long a = 0, b = 0;
    const StepObserver both = combine_observers(
        {StepObserver{[&](double, const State&, const Evaluation&) { ++a; }}, StepObserver{},
         StepObserver{[&](double, const State&, const Evaluation&) { ++b; }}});
    const Model model = build_model(sample_case(), ModelOptions::manual());
    const RunResult r = run_case(model, 1, &both);
    EXPECT_EQ(a, r.steps + 1);
    EXPECT_EQ(b, r.steps + 1);
}

}  // namespace
}  // namespace paraload
