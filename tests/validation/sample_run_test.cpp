// The manual's sample run (deployment of the Space Shuttle booster's main
// parachute through the first reefing stage) under the 1973 equations,
// against the values the manual prints.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <utility>

#include "paraload/dynamics/model.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/run/run_control.hpp"
#include "reference_csv.hpp"

namespace paraload {
namespace {
using namespace paraload::test;

const std::string kData = std::string(PARALOAD_TEST_DATA) + "/validation/data/";

RunResult run_sample(const ModelOptions& options) {
    const Deck deck = read_deck_file(kData + "sample.deck");
    EXPECT_EQ(deck.runs.size(), 1u);
    return run_case(build_model(deck.runs.at(0), options), 1);
}

double field(const PrintRecord& r, const std::string& name) {
    for (const auto& c : kPrintColumnTable)
        if (c.name == name) return r.*(c.field);
    throw std::runtime_error("no column " + name);
}

// Values READING-NOTES.md identifies as misprinted in the manual (block
// index, column): MASS 90492.20 (the mass is constant), QZP 155424
// (neighbours give ~165424), DCG 108.53, MU 0.02 at T = 0.
const std::set<std::pair<int, std::string>> kMisprints{
    {3, "M"}, {3, "QZP"}, {2, "DCG"}, {0, "MUDEG"}};

TEST(SampleRun, PrintedBlocksMatchTheManual) {
    const RunResult result = run_sample(ModelOptions::listing_1973());
    const auto reference = read_reference_rows(kData + "manual_sample_rows.csv");
    ASSERT_EQ(reference.size(), 6u);
    ASSERT_GE(result.blocks.size(), 6u);
    int compared = 0, identical = 0;
    for (int b = 0; b < 6; ++b) {
        EXPECT_NEAR(result.blocks[b].time, 0.05 * b, 1e-9);
        for (const auto& [name, printed] : reference[b]) {
            if (!printed.legible() || kMisprints.count(std::make_pair(b, name))) continue;
            ++compared;
            const double ours = field(result.blocks[b], name);
            if (identical_at_print_precision(ours, printed)) {
                ++identical;
                continue;
            }
            EXPECT_TRUE(within_tolerance(ours, printed))
                << "T = " << result.blocks[b].time << " " << name << ": printed " << printed.text
                << ", paraload " << ours;
        }
    }
    EXPECT_EQ(compared, 494);
    // READING-NOTES.md: the best reconstruction found reaches 436; the riser
    // tension runs 0.06-0.10 % high from T = 0.05 s and no reading of the
    // damaged listing closes that gap.
    EXPECT_GE(identical, 430) << identical << " of " << compared << " identical";
    RecordProperty("identical_values", identical);
}

TEST(SampleRun, InitialGeometryMatchesTheManual) {
    const RunResult result = run_sample(ModelOptions::listing_1973());
    const auto rows = read_reference_rows(kData + "manual_initial_geometry.csv");
    ASSERT_EQ(rows.size(), 46u);
    std::size_t i = 0;
    for (const auto& row : rows) {
        const GeometryColumn& col = kGeometryColumnTable.at(i++);
        EXPECT_EQ(row.at("name").text, std::string(col.name));
        const PrintedValue& printed = row.at("value");
        const double ours = result.geometry.*(col.field);
        EXPECT_TRUE(identical_at_print_precision(ours, printed))
            << col.name << ": printed " << printed.text << ", paraload " << ours;
    }
}

TEST(SampleRun, RunsTheFirstReefingStageWithoutWarnings) {
    const RunResult result = run_sample(ModelOptions::listing_1973());
    EXPECT_EQ(result.end_reason, EndReason::end_time);
    // TTT = 14 s, DT = 0.025 s, a block every 2 steps: blocks at 0 ... 14.0,
    // then the constraint's repeated block at 14.025 s (the listing tests
    // T > TTT before a step, so it stops at the first T above 14).
    ASSERT_EQ(result.final_block, static_cast<int>(result.blocks.size()) - 1);
    EXPECT_NEAR(result.blocks.back().time, 14.025, 1e-9);
    EXPECT_EQ(result.steps, 561);
    // Four calls per step, one per printed block, one for the final block.
    EXPECT_EQ(result.rhs_evaluations, 4 * 561 + static_cast<long>(result.blocks.size()));
    for (const Diagnostic& d : result.diagnostics) ADD_FAILURE() << d.code << ": " << d.message;
}

TEST(SampleRun, ManualEquationsRunTheSameCase) {
    const RunResult manual = run_sample(ModelOptions::manual());
    const RunResult listed = run_sample(ModelOptions::listing_1973());
    EXPECT_EQ(manual.end_reason, EndReason::end_time);
    for (const Diagnostic& d : manual.diagnostics) ADD_FAILURE() << d.code << ": " << d.message;
    ASSERT_EQ(manual.blocks.size(), listed.blocks.size());
    // Both start from the same state; at T = 0 the converged bridle gives the
    // tension of the unlagged geometry (READING-NOTES: 4053.5 N, where the
    // lagged pass prints 3485.7 N).
    EXPECT_NEAR(manual.blocks[0].riser_tension, 4053.5, 0.5);
    EXPECT_NEAR(listed.blocks[0].riser_tension, 3485.7, 0.05);
}

}  // namespace
}  // namespace paraload
