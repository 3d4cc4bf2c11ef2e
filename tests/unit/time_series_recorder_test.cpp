// The time series (run/time_series_recorder.hpp): its every-row series is
// the CSV's rows, every column the same bits; its every-step series has one
// entry per accepted state, in time order, and its peak tension is within
// the summary's located peak; at chosen times it records the first accepted
// state at or after each.
#include "paraload/run/time_series_recorder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "paraload/integrate/integrator_settings.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/io/output/csv_writer.hpp"
#include "paraload/run/run_control.hpp"
#include "paraload/run/run_summary.hpp"

namespace paraload {
namespace {

const std::string kSample = std::string(PARALOAD_TEST_DATA) + "/validation/data/sample.deck";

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

Model sample_model(const ModelOptions& options) {
    return build_model(read_deck_file(kSample).runs.front(), options);
}

// The CSV's rows as numbers, in kPrintColumnTable's order (RUN dropped).
std::vector<std::vector<double>> parse_csv(const std::string& text) {
    std::vector<std::vector<double>> rows;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        std::vector<double> row;
        std::size_t start = line.find(',') + 1;  // after RUN
        while (start != 0) {
            const std::size_t end = line.find(',', start);
            row.push_back(std::strtod(line.substr(start, end - start).c_str(), nullptr));
            start = end == std::string::npos ? 0 : end + 1;
        }
        EXPECT_EQ(row.size(), static_cast<std::size_t>(kPrintColumns)) << line;
        rows.push_back(std::move(row));
    }
    return rows;
}

TEST(TimeSeriesRecorder, ColumnsAreTheCsvsFoundByName) {
    for (std::size_t i = 0; i < kSeriesColumns; ++i)
        EXPECT_EQ(find_series_column(kPrintColumnTable[i].name), i) << kPrintColumnTable[i].name;
    ASSERT_TRUE(find_series_column("GAMDEG"));  // the flight-path angle, in degrees
    EXPECT_EQ(kPrintColumnTable[*find_series_column("GAMDEG")].unit, "deg");
    EXPECT_EQ(find_series_column("THE"), std::nullopt);  // radians: not a CSV column
    const Model m = sample_model(ModelOptions::listing_1973());
    const TimeSeriesRecorder r = TimeSeriesRecorder::every_step(m);
    EXPECT_THROW((void)r.column("THE"), std::out_of_range);
    EXPECT_THROW((void)r.column("TENS [N]"), std::out_of_range);
}

TEST(TimeSeriesRecorder, EveryRowIsTheCsv) {
    for (const Variant& v : setups()) {
        SCOPED_TRACE(v.name);
        const Model m = sample_model(v.options);
        std::ostringstream csv_text;
        CsvRecorder csv(m, csv_text, 1);
        TimeSeriesRecorder series = TimeSeriesRecorder::every_row(m);
        RunOutputs outputs;
        outputs.recorders = {&csv, &series};
        outputs.keep_blocks = false;
        const RunResult r = run_case(m, 1, v.settings, outputs);
        const std::vector<std::vector<double>> rows = parse_csv(csv_text.str());
        ASSERT_GT(rows.size(), 10u);
        ASSERT_EQ(series.size(), rows.size());
        // Reserved from the print schedule: room for the rows, not for the steps.
        const std::size_t room = series.column("T").capacity();
        EXPECT_GE(room, series.size());
        EXPECT_LE(room, series.size() + 8);
        EXPECT_LE(static_cast<int>(series.size()), r.rows);
        for (std::size_t p = 0; p < kSeriesColumns; ++p) {
            SCOPED_TRACE(std::string(kPrintColumnTable[p].name));
            const std::vector<double>& x = series.column(p);
            ASSERT_EQ(x.size(), rows.size());
            for (std::size_t i = 0; i < rows.size(); ++i) {
                const double csv = rows[i][p];
                if (std::isnan(csv)) {
                    EXPECT_TRUE(std::isnan(x[i])) << "row " << i;
                } else {
                    // The same bits (the CSV's text reads back to its double).
                    EXPECT_EQ(std::bit_cast<std::uint64_t>(x[i]), std::bit_cast<std::uint64_t>(csv))
                        << "row " << i << ": " << x[i] << " against " << csv;
                }
            }
        }
    }
}

TEST(TimeSeriesRecorder, EveryStepHasEachAcceptedStateInTimeOrder) {
    for (const Variant& v : setups()) {
        SCOPED_TRACE(v.name);
        const Model m = sample_model(v.options);
        long accepted = 0;
        double peak_seen = 0;
        const StepObserver count{[&](double, const State&, const Evaluation& e) {
            ++accepted;
            if (std::abs(e.tether.tension) > peak_seen) peak_seen = std::abs(e.tether.tension);
        }};
        TimeSeriesRecorder series = TimeSeriesRecorder::every_step(m);
        SummaryRecorder summary(m);
        RunOutputs outputs;
        outputs.observer = &count;
        outputs.recorders = {&series, &summary};
        outputs.keep_blocks = false;
        const RunResult r = run_case(m, 1, v.settings, outputs);
        ASSERT_GT(accepted, 100);
        EXPECT_EQ(static_cast<long>(series.size()), accepted);
        EXPECT_GE(static_cast<long>(series.size()), r.steps);
        for (std::size_t c = 0; c < kSeriesColumns; ++c)
            EXPECT_EQ(series.column(c).size(), series.size()) << kPrintColumnTable[c].name;
        const std::vector<double>& t = series.column("T");
        EXPECT_TRUE(std::is_sorted(t.begin(), t.end()));
        EXPECT_EQ(t.front(), m.input.run.start_time);
        const std::vector<double>& tension = series.column("TENS");
        const double peak = *std::max_element(tension.begin(), tension.end());
        EXPECT_EQ(peak, peak_seen);
        const RunSummary s = summary.finish(r, 0.);
        ASSERT_TRUE(s.tension.observed);
        EXPECT_GT(peak, 0.);
        EXPECT_LE(peak, s.tension.magnitude);
    }
}

// Chosen times: an adaptive run answers each with the state at the time
// itself, from its dense output (a printed row's time gives that row bit for
// bit); rk4 with the first step at or after it.
TEST(TimeSeriesRecorder, ChosenTimesAreSampledOnTheDenseOutput) {
    for (const Variant& v : setups()) {
        SCOPED_TRACE(v.name);
        const Model m = sample_model(v.options);
        const RunControl& rc = m.input.run;
        const bool adaptive = v.settings.method != IntegrationMethod::rk4;
        // The printed rows' times, from a first run.
        TimeSeriesRecorder rows = TimeSeriesRecorder::every_row(m);
        {
            RunOutputs o;
            o.recorders = {&rows};
            o.keep_blocks = false;
            (void)run_case(m, 1, v.settings, o);
        }
        const std::vector<double>& row_t = rows.column("T");
        ASSERT_GT(row_t.size(), 40u);
        const std::size_t r1 = row_t.size() / 5, r2 = row_t.size() / 2;  // at 0.2 and 0.5 of it
        // Before the start, at it, two off the print grid, one repeated, two
        // printed rows' times, and one after the end (never reached).
        const double t0 = rc.start_time, span = rc.end_time - rc.start_time;
        const std::vector<double> asked{
            t0 - 1,           t0,        t0 + 0.1234567 * span, row_t[r1], t0 + 0.31 * span,
            t0 + 0.31 * span, row_t[r2], rc.end_time + 10};
        TimeSeriesRecorder chosen = TimeSeriesRecorder::at_times(m, asked);
        TimeSeriesRecorder all = TimeSeriesRecorder::every_step(m);
        RunOutputs outputs;
        outputs.recorders = {&chosen, &all};
        outputs.keep_blocks = false;
        const RunResult r = run_case(m, 1, v.settings, outputs);
        ASSERT_EQ(chosen.times(), asked);
        ASSERT_EQ(chosen.size(), asked.size() - 1);  // the run ends before the last
        // Reserved once for the times asked, never regrown by the steps.
        for (std::size_t c = 0; c < kSeriesColumns; ++c)
            EXPECT_EQ(chosen.column(c).capacity(), asked.size()) << kPrintColumnTable[c].name;
        const auto same = [](double a, double b) {
            return a == b || (std::isnan(a) && std::isnan(b));
        };
        const std::vector<double>& every_t = all.column("T");
        ASSERT_LT(every_t.back(), asked.back());
        EXPECT_EQ(chosen.column("T")[0], t0);  // before the start: the start
        for (std::size_t i = 1; i < chosen.size(); ++i) {
            SCOPED_TRACE(i);
            if (adaptive) {
                EXPECT_EQ(chosen.column("T")[i], asked[i]);
                continue;
            }
            const auto j = static_cast<std::size_t>(
                std::lower_bound(every_t.begin(), every_t.end(), asked[i]) - every_t.begin());
            ASSERT_LT(j, every_t.size());
            EXPECT_GE(chosen.column("T")[i], asked[i]);
            for (std::size_t c = 0; c < kSeriesColumns; ++c)
                EXPECT_TRUE(same(chosen.column(c)[i], all.column(c)[j]))
                    << kPrintColumnTable[c].name;
        }
        if (adaptive) {
            // At a printed row's time, the row itself.
            for (const auto& [i, row] : {std::pair<std::size_t, std::size_t>{3, r1}, {6, r2}})
                for (std::size_t c = 0; c < kSeriesColumns; ++c)
                    EXPECT_TRUE(same(chosen.column(c)[i], rows.column(c)[row]))
                        << i << ' ' << kPrintColumnTable[c].name;
            // Off the grid, between the accepted states around it.
            for (const std::size_t i : {2u, 4u}) {
                const auto j = static_cast<std::size_t>(
                    std::lower_bound(every_t.begin(), every_t.end(), asked[i]) - every_t.begin());
                ASSERT_GT(j, 0u);
                const double z = chosen.column("Z")[i], za = all.column("Z")[j - 1],
                             zb = all.column("Z")[j];
                EXPECT_LE(z, std::max(za, zb) + 1e-9);
                EXPECT_GE(z, std::min(za, zb) - 1e-9);
            }
            // One evaluation a time inside a step, counted as output's.
            EXPECT_GT(r.stats.print_evaluations, 0);
        }
    }
}

TEST(TimeSeriesRecorder, UnsortedOrNonFiniteTimesAreRefused) {
    const Model m = sample_model(ModelOptions::listing_1973());
    EXPECT_THROW(TimeSeriesRecorder::at_times(m, {0., 2., 1.}), std::invalid_argument);
    EXPECT_THROW(TimeSeriesRecorder::at_times(m, {0., std::nan("")}), std::invalid_argument);
    EXPECT_THROW(TimeSeriesRecorder::at_times(m, {-HUGE_VAL}), std::invalid_argument);
    try {
        (void)TimeSeriesRecorder::at_times(m, {0., 2., 1.});
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("time 2"), std::string::npos) << e.what();
    }
    EXPECT_EQ(TimeSeriesRecorder::at_times(m, {}).size(), 0u);
}

}  // namespace
}  // namespace paraload
