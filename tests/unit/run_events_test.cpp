// The events a run reports (run/run_events.hpp): the tables' corners and
// TDTC as known times, and a fixed-step run reporting each at the first
// step that passes it; and its evaluations split by purpose.
#include "paraload/run/run_events.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/run/run_control.hpp"

namespace paraload {
namespace {

const char* const kDeck = PARALOAD_TEST_DATA "/validation/data/sample.deck";

Case sample_case() {
    return read_deck_file(kDeck).runs.at(0);
}

TEST(RunEvents, TableCornersAreTheSlopeChangesInsideTheRun) {
    const std::vector<double> x{0., 2., 10., 20., 30.};
    const std::vector<double> y{1., 2., 3., 4., 4.};  // slopes 0.5, 0.125, 0.1, 0
    const std::vector<double> straight{0., 2., 10., 20., 30.};
    const auto corners = run_internal::table_corners(x, {&y}, 0., 25.);
    ASSERT_EQ(corners.size(), 3u);  // 2, 10 and 20 (0 and 30 are outside (0, 25))
    EXPECT_EQ(corners[0], (std::pair<double, int>{2., 2}));
    EXPECT_EQ(corners[2], (std::pair<double, int>{20., 4}));
    // A straight column has no corner but at the held end (x = 30, outside).
    EXPECT_TRUE(run_internal::table_corners(x, {&straight}, 0., 25.).empty());
}

TEST(RunEvents, KnownStopsOfTheSampleAreItsInflationCorners) {
    const Model m = build_model(sample_case(), ModelOptions::listing_1973());
    const auto stops = run_internal::known_stops(m);
    ASSERT_EQ(stops.size(), 2u);
    EXPECT_EQ(stops[0].time, 2.0);
    EXPECT_EQ(stops[0].kind, EventKind::inflation_breakpoint);
    EXPECT_EQ(stops[1].time, 10.0);
}

TEST(RunEvents, FixedStepRunReportsTableCornersAtTheStepThatPassesThem) {
    const Model m = build_model(sample_case(), ModelOptions::listing_1973());
    const RunResult r = run_case(m, 1);
    std::vector<const Event*> corners;
    for (const Event& e : r.events)
        if (e.kind == EventKind::inflation_breakpoint) corners.push_back(&e);
    ASSERT_EQ(corners.size(), 2u);
    // DT = 0.025 s from T = 0: the steps ending just past 2 s and 10 s.
    EXPECT_NEAR(corners[0]->time, 2.025, 1e-12);
    EXPECT_NEAR(corners[1]->time, 10.025, 1e-12);
    EXPECT_FALSE(corners[0]->located);
    EXPECT_NE(corners[0]->description.find("TTI(2) = 2 s"), std::string::npos);
    // Evaluations by purpose: four a step, one a printed block.
    EXPECT_EQ(r.stats.step_evaluations, 4 * r.steps);
    EXPECT_EQ(r.stats.print_evaluations, static_cast<long>(r.blocks.size()));
    EXPECT_EQ(r.stats.step_evaluations + r.stats.print_evaluations, r.stats.evaluations);
}

}  // namespace
}  // namespace paraload
