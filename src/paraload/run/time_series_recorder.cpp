#include "paraload/run/time_series_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "paraload/run/print_record_builder.hpp"
#include "paraload/run/print_schedule.hpp"

namespace paraload {
namespace {

// The rows reserved ahead at most: a case with a tiny print interval would
// otherwise reserve up to a million rows of every column before the first.
constexpr std::size_t kMostReserved = std::size_t{1} << 16;

bool same_value(double a, double b) {
    return a == b || (std::isnan(a) && std::isnan(b));
}

}  // namespace

std::optional<std::size_t> find_series_column(std::string_view name) {
    for (std::size_t i = 0; i < kPrintColumnTable.size(); ++i)
        if (kPrintColumnTable[i].name == name) return i;
    return std::nullopt;
}

TimeSeriesRecorder TimeSeriesRecorder::every_step(const Model& model) {
    return TimeSeriesRecorder(model, Sampling::every_step);
}

TimeSeriesRecorder TimeSeriesRecorder::every_row(const Model& model) {
    TimeSeriesRecorder r(model, Sampling::every_row);
    r.reserve(std::min(run_internal::expected_blocks(model.input.run), kMostReserved));
    return r;
}

TimeSeriesRecorder TimeSeriesRecorder::at_times(const Model& model, std::vector<double> times) {
    for (std::size_t i = 0; i < times.size(); ++i) {
        if (!std::isfinite(times[i]))
            throw std::invalid_argument("time series: chosen time " + std::to_string(i) +
                                        " is not a finite number of seconds");
        if (i > 0 && times[i] < times[i - 1])
            throw std::invalid_argument("time series: chosen times must be sorted, but time " +
                                        std::to_string(i) + " (" + std::to_string(times[i]) +
                                        " s) is before time " + std::to_string(i - 1) + " (" +
                                        std::to_string(times[i - 1]) + " s)");
    }
    TimeSeriesRecorder r(model, Sampling::chosen_times);
    r.reserve(times.size());
    r.times_ = std::move(times);
    return r;
}

void TimeSeriesRecorder::reserve(std::size_t n) {
    for (std::vector<double>& c : columns_) c.reserve(n);
}

const std::vector<double>& TimeSeriesRecorder::column(std::string_view name) const {
    const std::optional<std::size_t> i = find_series_column(name);
    if (!i) throw std::out_of_range("time series: no column named " + std::string(name));
    return columns_[*i];
}

void TimeSeriesRecorder::append(const PrintRecord& r) {
    for (std::size_t i = 0; i < kSeriesColumns; ++i)
        columns_[i].push_back(r.*kPrintColumnTable[i].field);
}

bool TimeSeriesRecorder::repeats_last(const PrintRecord& r) const {
    if (size() == 0) return false;
    for (std::size_t i = 0; i < kSeriesColumns; ++i)
        if (!same_value(columns_[i].back(), r.*kPrintColumnTable[i].field)) return false;
    return true;
}

void TimeSeriesRecorder::step(double t, const State& s, const Evaluation& e) {
    if (sampling_ == Sampling::every_step) append(build_print_record(*model_, t, s, e));
}

void TimeSeriesRecorder::sample(double t, const State& s, const Evaluation& e) {
    if (sampling_ == Sampling::chosen_times) append(build_print_record(*model_, t, s, e));
}

void TimeSeriesRecorder::row(double t, const State& s, const Evaluation& e, bool final) {
    if (sampling_ != Sampling::every_row) return;
    const PrintRecord r = build_print_record(*model_, t, s, e);
    // The final row repeats the last scheduled one when an adaptive run ends
    // on the schedule (T = TTT): once is enough, as in the CSV.
    if (final && repeats_last(r)) return;
    append(r);
}

}  // namespace paraload
