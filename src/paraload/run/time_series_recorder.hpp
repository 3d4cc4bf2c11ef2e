// A time series of a run in SI, column by column: one std::vector<double>
// per quantity (time, both bodies' position, pitch and their rates, the
// riser's tension, damping force, length, the load factors, dynamic
// pressures, angles of attack, speeds, Mach numbers, the decelerator's drag
// area), each with its name and unit. What Python's `Result.series` returns.
//
// When it records (chosen by the caller):
//   - every accepted state (the step hook: the start of every step, both
//     sides of a located event, the end of the run);
//   - every printed row (the row hook: the print schedule's rows and the
//     final one, skipped when it repeats the row before it, as in the CSV);
//   - at chosen times, a sorted list: for each time, the first accepted
//     state at or after it, so an entry's T may lie past the time asked for
//     by up to one step (the hooks give no state between accepted ones).
//     One entry per chosen time the run reaches, in order; a state that
//     reaches several of them is recorded once for each. For entries
//     exactly at given times, make those times the print schedule (DT, DTP)
//     and record every row.
//
// Angles are in radians and angular rates in rad/s; a column has the
// FORTRAN name of its CSV column where the CSV has it in the same units
// (TENS [N], X [m]), and the FORTRAN variable's where the CSV prints degrees
// (THE for THEDEG, ALP for ALPDEG). Load factors are in earth g's of GR,
// as the listing's NA, NN, NAP, NNP.
//
//   TimeSeriesRecorder series = TimeSeriesRecorder::every_row(model);
//   RunOutputs outputs;
//   outputs.recorders = {&series};
//   outputs.keep_blocks = false;
//   run_case(model, 1, settings, outputs);
//   const std::vector<double>& tension = series.column("TENS");
//
// Memory grows only with the entries recorded: nothing is kept for a hook
// the recorder ignores; the rows' and the chosen times' expected counts are
// reserved at construction.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>
#include <vector>

#include "paraload/dynamics/model.hpp"
#include "paraload/run/recorder.hpp"

namespace paraload {

// The columns, in the order of kSeriesColumnTable.
enum class SeriesQuantity : std::size_t {
    time,
    range,
    horizontal_velocity,
    altitude,
    vertical_velocity,
    pitch,
    pitch_rate,
    decel_range,
    decel_horizontal_velocity,
    decel_altitude,
    decel_vertical_velocity,
    decel_pitch,
    decel_pitch_rate,
    riser_tension,
    riser_damping_force,
    riser_length,
    riser_length_rate,
    pull_off_angle,
    axial_load,
    normal_load,
    decel_axial_load,
    decel_normal_load,
    dynamic_pressure,
    decel_dynamic_pressure,
    angle_of_attack,
    decel_angle_of_attack,
    speed,
    decel_speed,
    mach,
    decel_mach,
    decel_drag_area,
    decel_reference_area,
    count,
};

inline constexpr std::size_t kSeriesColumns = static_cast<std::size_t>(SeriesQuantity::count);

struct SeriesColumn {
    std::string_view name;          // FORTRAN name
    std::string_view unit;          // SI, as kPrintColumnTable writes units ("m/s2"); "" if none
    std::string_view print_column;  // the CSV column it matches (in degrees there when the
                                    // unit here is rad or rad/s)
    SeriesQuantity quantity;
};

inline constexpr std::array<SeriesColumn, kSeriesColumns> kSeriesColumnTable{{
    {"T", "s", "T", SeriesQuantity::time},
    {"X", "m", "X", SeriesQuantity::range},
    {"XD", "m/s", "XD", SeriesQuantity::horizontal_velocity},
    {"Z", "m", "Z", SeriesQuantity::altitude},
    {"ZD", "m/s", "ZD", SeriesQuantity::vertical_velocity},
    {"THE", "rad", "THEDEG", SeriesQuantity::pitch},
    {"THED", "rad/s", "THEDDE", SeriesQuantity::pitch_rate},
    {"XP", "m", "XP", SeriesQuantity::decel_range},
    {"XPD", "m/s", "XPD", SeriesQuantity::decel_horizontal_velocity},
    {"ZP", "m", "ZP", SeriesQuantity::decel_altitude},
    {"ZPD", "m/s", "ZPD", SeriesQuantity::decel_vertical_velocity},
    {"THEP", "rad", "THPDEG", SeriesQuantity::decel_pitch},
    {"THEPD", "rad/s", "THPDDE", SeriesQuantity::decel_pitch_rate},
    {"TENS", "N", "TENS", SeriesQuantity::riser_tension},
    {"DAMP", "N", "DAMP", SeriesQuantity::riser_damping_force},
    {"LT", "m", "LT", SeriesQuantity::riser_length},
    {"LTD", "m/s", "LTD", SeriesQuantity::riser_length_rate},
    {"PHI", "rad", "PHIDEG", SeriesQuantity::pull_off_angle},
    {"NA", "g", "NA", SeriesQuantity::axial_load},
    {"NN", "g", "NN", SeriesQuantity::normal_load},
    {"NAP", "g", "NAP", SeriesQuantity::decel_axial_load},
    {"NNP", "g", "NNP", SeriesQuantity::decel_normal_load},
    {"DYPR", "N/m2", "DYPR", SeriesQuantity::dynamic_pressure},
    {"DYPRP", "N/m2", "DYPRP", SeriesQuantity::decel_dynamic_pressure},
    {"ALP", "rad", "ALPDEG", SeriesQuantity::angle_of_attack},
    {"ALPP", "rad", "ALPPDE", SeriesQuantity::decel_angle_of_attack},
    {"V", "m/s", "V", SeriesQuantity::speed},
    {"VP", "m/s", "VP", SeriesQuantity::decel_speed},
    {"AM", "", "AM", SeriesQuantity::mach},
    {"AMP", "", "AMP", SeriesQuantity::decel_mach},
    {"CAAP", "m2", "CAAP", SeriesQuantity::decel_drag_area},
    {"SPI", "m2", "SPI", SeriesQuantity::decel_reference_area},
}};

// The column of kSeriesColumnTable named `name`, or nullptr.
const SeriesColumn* find_series_column(std::string_view name);

class TimeSeriesRecorder : public Recorder {
  public:
    enum class Sampling { every_step, every_row, chosen_times };

    static TimeSeriesRecorder every_step();
    // Reserves the rows the model's print schedule will make (capped).
    static TimeSeriesRecorder every_row(const Model& model);
    // `times` [s] sorted (non-decreasing) and finite, else
    // std::invalid_argument naming the first bad entry.
    static TimeSeriesRecorder at_times(std::vector<double> times);

    void step(double t, const State& s, const Evaluation& e) override;
    void row(double t, const State& s, const Evaluation& e, bool final) override;
    bool wants_rows() const override { return sampling_ == Sampling::every_row; }

    Sampling sampling() const { return sampling_; }
    std::size_t size() const { return columns_[0].size(); }
    const std::vector<double>& column(SeriesQuantity q) const {
        return columns_[static_cast<std::size_t>(q)];
    }
    // std::out_of_range for a name not in kSeriesColumnTable.
    const std::vector<double>& column(std::string_view name) const;
    // The chosen times (chosen_times only); entry i answers times()[i].
    const std::vector<double>& times() const { return times_; }
    // Room for `n` entries in every column (an adaptive run's step count
    // is not known ahead; a caller that knows it may say so).
    void reserve(std::size_t n);

  private:
    explicit TimeSeriesRecorder(Sampling sampling) : sampling_(sampling) {}
    using Values = std::array<double, kSeriesColumns>;
    static Values values_at(double t, const State& s, const Evaluation& e);
    void append(const Values& v);
    bool repeats_last(const Values& v) const;

    Sampling sampling_;
    std::array<std::vector<double>, kSeriesColumns> columns_;
    std::vector<double> times_;
    std::size_t next_time_ = 0;
};

}  // namespace paraload
