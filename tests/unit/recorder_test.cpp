// Recorders chosen by the caller (run/recorder.hpp): the CSV streamed by a
// recorder is the CSV written from the kept blocks, byte for byte; a
// summary-only run keeps no block and gives the same summary; its memory
// does not grow with the run's length.
#include <gtest/gtest.h>

#include <atomic>
#include <sstream>
#include <string>

#include "paraload/dynamics/model.hpp"
#include "paraload/integrate/integrator_settings.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/io/output/csv_writer.hpp"
#include "paraload/run/recorder.hpp"
#include "paraload/run/run_control.hpp"
#include "paraload/run/run_summary.hpp"

namespace paraload {
namespace {

const std::string kSample = std::string(PARALOAD_TEST_DATA) + "/validation/data/sample.deck";

Case sample_case() {
    return read_deck_file(kSample).runs.front();
}

struct Variant {
    const char* name;
    ModelOptions options;
    IntegratorSettings settings;
};

std::vector<Variant> setups() {
    return {{"rk4-1973", ModelOptions::listing_1973(), IntegratorSettings::rk4()},
            {"rk4-manual", ModelOptions::manual(), IntegratorSettings::rk4()},
            {"dopri5", ModelOptions::manual(), IntegratorSettings::dopri5(1e-6, 1e-6)},
            {"ros34pw2", ModelOptions::manual(), IntegratorSettings::ros34pw2(1e-6, 1e-6)}};
}

TEST(Recorders, StreamedCsvIsTheCsvOfTheKeptBlocks) {
    for (const Variant& s : setups()) {
        SCOPED_TRACE(s.name);
        const Model m = build_model(sample_case(), s.options);
        std::ostringstream streamed;
        CsvRecorder csv(m, streamed, 3);
        RunOutputs outputs;
        outputs.recorders = {&csv};
        RunResult r = run_case(m, 3, s.settings, outputs);
        ASSERT_FALSE(r.blocks.empty());
        std::ostringstream written;
        write_csv_rows(written, r);
        EXPECT_EQ(streamed.str(), written.str());
    }
}

void expect_same_peak(const Peak& a, const Peak& b) {
    EXPECT_EQ(a.magnitude, b.magnitude);
    EXPECT_EQ(a.value, b.value);
    EXPECT_EQ(a.time, b.time);
}

TEST(Recorders, SummaryOnlyKeepsNoBlockAndGivesTheSameSummary) {
    for (const Variant& s : setups()) {
        SCOPED_TRACE(s.name);
        const Model m = build_model(sample_case(), s.options);
        SummaryRecorder kept_summary(m), bare_summary(m);
        RunOutputs kept, bare;
        kept.recorders = {&kept_summary};
        bare.recorders = {&bare_summary};
        bare.keep_blocks = false;
        const RunResult with = run_case(m, 1, s.settings, kept);
        const RunResult without = run_case(m, 1, s.settings, bare);
        EXPECT_TRUE(without.blocks.empty());
        EXPECT_EQ(without.blocks.capacity(), 0u);
        EXPECT_EQ(without.rows, with.rows);
        EXPECT_EQ(with.rows, static_cast<int>(with.blocks.size()));
        EXPECT_EQ(without.final_block, with.final_block);
        // Adaptive runs evaluate nothing for rows no one records; the rest of
        // the work is the same.
        const bool adaptive = s.settings.method != IntegrationMethod::rk4;
        EXPECT_GT(with.stats.print_evaluations, 0);
        if (adaptive) {
            EXPECT_EQ(without.stats.print_evaluations, 0);
        }
        EXPECT_EQ(with.rhs_evaluations - with.stats.print_evaluations,
                  without.rhs_evaluations - without.stats.print_evaluations);
        const RunSummary a = kept_summary.finish(with, 0.), b = bare_summary.finish(without, 0.);
        for (auto p : {&RunSummary::tension, &RunSummary::axial_load, &RunSummary::normal_load,
                       &RunSummary::decel_axial_load, &RunSummary::decel_normal_load,
                       &RunSummary::dynamic_pressure, &RunSummary::decel_dynamic_pressure,
                       &RunSummary::alpha, &RunSummary::decel_alpha})
            expect_same_peak(a.*p, b.*p);
        EXPECT_EQ(a.end_time, b.end_time);
        EXPECT_EQ(a.end_altitude, b.end_altitude);
        EXPECT_EQ(a.end_range, b.end_range);
        // The final block's T, Z, X as the listing prints them.
        ASSERT_GE(with.final_block, 0);
        const PrintRecord& f = with.blocks[static_cast<std::size_t>(with.final_block)];
        EXPECT_EQ(a.end_time, f.time);
        EXPECT_EQ(a.end_altitude, f.altitude);
    }
}

// The runaway: a step of 1e-9 s to T = 1e9 s. With only the summary
// it holds no row, however many it makes; stopped after 200 000 steps.
TEST(Recorders, SummaryOnlyLongRunHoldsNothingPerStep) {
    Case c = sample_case();
    c.run.step1 = c.run.step2 = 1e-9;
    c.run.end_time = 1e4;  // the longest run the schema accepts is 1e5 s
    c.run.step_switch_time = 1e9;
    c.run.end_altitude = -1e7;
    const Model m = build_model(c, ModelOptions::manual());
    std::atomic<bool> stop{false};
    IntegratorSettings s = IntegratorSettings::rk4();
    s.stop_request = &stop;
    long steps = 0;
    StepObserver count{[&](double, const State&, const Evaluation&) {
        if (++steps >= 200000) stop = true;
    }};
    SummaryRecorder summary(m);
    RunOutputs outputs;
    outputs.observer = &count;
    outputs.recorders = {&summary};
    outputs.keep_blocks = false;
    const RunResult r = run_case(m, 1, s, outputs);
    EXPECT_EQ(r.end_reason, EndReason::interrupted);
    EXPECT_GE(r.steps, 199999);
    EXPECT_EQ(r.blocks.capacity(), 0u);
    EXPECT_GT(r.rows, 1000);  // rows were made (every 2 steps) and not kept
    EXPECT_LT(r.events.size(), 10u);
    EXPECT_LT(r.diagnostics.size(), 30u);
    EXPECT_EQ(summary.finish(r, 0.).observed_states, steps);
}

}  // namespace
}  // namespace paraload
