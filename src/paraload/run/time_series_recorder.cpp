#include "paraload/run/time_series_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "paraload/math/constants.hpp"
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

const SeriesColumn* find_series_column(std::string_view name) {
    for (const SeriesColumn& c : kSeriesColumnTable)
        if (c.name == name) return &c;
    return nullptr;
}

TimeSeriesRecorder TimeSeriesRecorder::every_step() {
    return TimeSeriesRecorder(Sampling::every_step);
}

TimeSeriesRecorder TimeSeriesRecorder::every_row(const Model& model) {
    TimeSeriesRecorder r(Sampling::every_row);
    r.reserve(std::min(run_internal::expected_blocks(model.input.run), kMostReserved));
    return r;
}

TimeSeriesRecorder TimeSeriesRecorder::at_times(std::vector<double> times) {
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
    TimeSeriesRecorder r(Sampling::chosen_times);
    r.reserve(times.size());
    r.times_ = std::move(times);
    return r;
}

void TimeSeriesRecorder::reserve(std::size_t n) {
    for (std::vector<double>& c : columns_) c.reserve(n);
}

const std::vector<double>& TimeSeriesRecorder::column(std::string_view name) const {
    const SeriesColumn* c = find_series_column(name);
    if (!c) throw std::out_of_range("time series: no column named " + std::string(name));
    return column(c->quantity);
}

TimeSeriesRecorder::Values TimeSeriesRecorder::values_at(double t, const State& s,
                                                         const Evaluation& e) {
    // The quantities as build_print_record() forms them, before its
    // conversion to degrees, so that a row here is the CSV's row in SI.
    const BodyState& f = s.forebody;
    const BodyState& d = s.decelerator;
    const Acceleration& a = e.acceleration;
    const Attitudes& att = e.attitudes;
    const TetherSolution& w = e.tether;
    const double g = kSeaLevelGravity;
    Values v{};
    auto set = [&v](SeriesQuantity q, double x) { v[static_cast<std::size_t>(q)] = x; };
    using Q = SeriesQuantity;
    set(Q::time, t);
    set(Q::range, f.x);
    set(Q::horizontal_velocity, f.x_rate);
    set(Q::altitude, f.z);
    set(Q::vertical_velocity, f.z_rate);
    set(Q::pitch, f.pitch);
    set(Q::pitch_rate, f.pitch_rate);
    set(Q::decel_range, d.x);
    set(Q::decel_horizontal_velocity, d.x_rate);
    set(Q::decel_altitude, d.z);
    set(Q::decel_vertical_velocity, d.z_rate);
    set(Q::decel_pitch, d.pitch);
    set(Q::decel_pitch_rate, d.pitch_rate);
    set(Q::riser_tension, w.tension);
    set(Q::riser_damping_force, w.damping_force);
    set(Q::riser_length, w.riser.LT);
    set(Q::riser_length_rate, w.riser.LTD);
    set(Q::pull_off_angle, pull_off_angle(w));  // what complete_angles() would set
    set(Q::axial_load, (a.forebody.x * att.cos_pitch + a.forebody.z * att.sin_pitch) / g);
    set(Q::normal_load, (a.forebody.z * att.cos_pitch - a.forebody.x * att.sin_pitch) / g);
    set(Q::decel_axial_load,
        (a.decelerator.x * att.cos_decel_pitch + a.decelerator.z * att.sin_decel_pitch) / g);
    set(Q::decel_normal_load,
        (a.decelerator.z * att.cos_decel_pitch - a.decelerator.x * att.sin_decel_pitch) / g);
    set(Q::dynamic_pressure, e.forebody.dynamic_pressure);
    set(Q::decel_dynamic_pressure, e.decelerator.dynamic_pressure);
    set(Q::angle_of_attack, e.forebody.alpha);
    set(Q::decel_angle_of_attack, e.decelerator.alpha);
    set(Q::speed, e.forebody.speed);
    set(Q::decel_speed, e.decelerator.speed);
    set(Q::mach, e.forebody.mach);
    set(Q::decel_mach, e.decelerator.mach);
    set(Q::decel_drag_area, e.decel_coefficients.axial * e.inflation.area);
    set(Q::decel_reference_area, e.inflation.area);
    return v;
}

void TimeSeriesRecorder::append(const Values& v) {
    for (std::size_t i = 0; i < kSeriesColumns; ++i) columns_[i].push_back(v[i]);
}

bool TimeSeriesRecorder::repeats_last(const Values& v) const {
    if (size() == 0) return false;
    for (std::size_t i = 0; i < kSeriesColumns; ++i)
        if (!same_value(columns_[i].back(), v[i])) return false;
    return true;
}

void TimeSeriesRecorder::step(double t, const State& s, const Evaluation& e) {
    if (sampling_ == Sampling::every_step) {
        append(values_at(t, s, e));
        return;
    }
    if (sampling_ != Sampling::chosen_times || next_time_ >= times_.size() ||
        t < times_[next_time_])
        return;
    const Values v = values_at(t, s, e);
    while (next_time_ < times_.size() && t >= times_[next_time_]) {
        append(v);
        ++next_time_;
    }
}

void TimeSeriesRecorder::row(double t, const State& s, const Evaluation& e, bool final) {
    if (sampling_ != Sampling::every_row) return;
    const Values v = values_at(t, s, e);
    // The final row repeats the last scheduled one when an adaptive run ends
    // on the schedule (T = TTT): once is enough, as in the CSV.
    if (final && repeats_last(v)) return;
    append(v);
}

}  // namespace paraload
