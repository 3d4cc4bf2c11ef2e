// A time series of a run, column by column: one std::vector<double> per
// column of the CSV (`paraload run --csv`), with the CSV's names, units and
// values, bit for bit. What Python's `Result.series` returns.
//
// The columns are kPrintColumnTable's (run/print_record.hpp), the one table
// the CSV, the listing and this series share: T, X, XD, XDD, VD, GAMDEG,
// ... VG. Each row is build_print_record()'s, as the CSV writes it, so the
// values are SI except where the CSV's (FORTRAN, six-letter) name says
// degrees: GAMDEG, THEDEG, PHIDDE, THEDDD, ... in deg, deg/s or deg/s2, and
// the load factors NA, NN, NAP, NNP in earth g's, as in the CSV.
//
// When it records (chosen by the caller):
//   - every accepted state (the step hook: the start of every step, both
//     sides of a located event, the end of the run);
//   - every printed row (the row hook: the print schedule's rows and the
//     final one, skipped when it repeats the row before it, as in the CSV);
//   - at chosen times, a sorted list (Recorder::sample_times): one entry per
//     chosen time the run reaches, in order. Under dopri5 and ros34pw2 the
//     entry is the state at the time itself, from the step's dense output
//     (one evaluation there, as for a printed row); under rk4, the first
//     step at or after it, so its T may lie past the time by up to a step.
//     A time before the start is answered by the start.
//
//   TimeSeriesRecorder series = TimeSeriesRecorder::every_row(model);
//   RunOutputs outputs;
//   outputs.recorders = {&series};
//   outputs.keep_blocks = false;
//   run_case(model, 1, settings, outputs);
//   const std::vector<double>& tension = series.column("TENS");
//
// The model must outlive the run that records (the rows are built from
// it), not the reading of the columns afterwards. Memory grows only with
// the entries recorded: nothing is kept for a hook the recorder ignores;
// the rows' and the chosen times' expected counts are reserved at
// construction.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "paraload/dynamics/model.hpp"
#include "paraload/run/print_record.hpp"
#include "paraload/run/recorder.hpp"

namespace paraload {

inline constexpr std::size_t kSeriesColumns = kPrintColumnTable.size();

// The index in kPrintColumnTable of the column named `name` (its CSV name
// without the unit: "TENS", "GAMDEG"), or nothing.
std::optional<std::size_t> find_series_column(std::string_view name);

class TimeSeriesRecorder : public Recorder {
  public:
    enum class Sampling { every_step, every_row, chosen_times };

    static TimeSeriesRecorder every_step(const Model& model);
    // Reserves the rows the model's print schedule will make (capped).
    static TimeSeriesRecorder every_row(const Model& model);
    // `times` [s] sorted (non-decreasing) and finite, else
    // std::invalid_argument naming the first bad entry.
    static TimeSeriesRecorder at_times(const Model& model, std::vector<double> times);

    void step(double t, const State& s, const Evaluation& e) override;
    void row(double t, const State& s, const Evaluation& e, bool final) override;
    bool wants_rows() const override { return sampling_ == Sampling::every_row; }
    std::span<const double> sample_times() const override {
        return sampling_ == Sampling::chosen_times ? std::span<const double>(times_)
                                                   : std::span<const double>();
    }
    void sample(double t, const State& s, const Evaluation& e) override;

    Sampling sampling() const { return sampling_; }
    std::size_t size() const { return columns_[0].size(); }
    // Column `i` of kPrintColumnTable.
    const std::vector<double>& column(std::size_t i) const { return columns_[i]; }
    // std::out_of_range for a name not in kPrintColumnTable.
    const std::vector<double>& column(std::string_view name) const;
    // The chosen times (chosen_times only); entry i answers times()[i].
    const std::vector<double>& times() const { return times_; }
    // Room for `n` entries in every column (an adaptive run's step count
    // is not known ahead; a caller that knows it may say so).
    void reserve(std::size_t n);

  private:
    TimeSeriesRecorder(const Model& model, Sampling sampling)
        : model_(&model), sampling_(sampling) {}
    void append(const PrintRecord& r);
    bool repeats_last(const PrintRecord& r) const;

    const Model* model_;
    Sampling sampling_;
    std::array<std::vector<double>, kSeriesColumns> columns_;
    std::vector<double> times_;
};

}  // namespace paraload
