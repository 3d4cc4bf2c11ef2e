// Where both drivers send what they make (run/recorder.hpp): each accepted
// state to the observer and the recorders, each printed row to the
// recorders and, when the caller keeps them, to RunResult::blocks.
#pragma once

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "paraload/dynamics/model.hpp"
#include "paraload/run/print_record_builder.hpp"
#include "paraload/run/print_record_storage.hpp"
#include "paraload/run/print_schedule.hpp"
#include "paraload/run/recorder.hpp"
#include "paraload/run/run_control.hpp"
#include "paraload/run/run_result.hpp"

namespace paraload::run_internal {

class RowSink {
  public:
    RowSink(const Model& m, RunResult& r, const RunOutputs& o) : m_(m), r_(r), o_(o) {
        if (o_.keep_blocks) {
            r_.blocks.reserve(expected_blocks(m.input.run));
            storage_.ahead_of(r_.blocks);
        }
        wants_rows_ = o_.keep_blocks;
        for (const Recorder* rec : o_.recorders) wants_rows_ = wants_rows_ || rec->wants_rows();
        for (Recorder* rec : o_.recorders)
            if (!rec->sample_times().empty()) samplers_.push_back({rec, rec->sample_times(), 0});
    }

    // The earliest chosen time not yet sampled; +inf when none.
    double next_sample() const {
        double t = HUGE_VAL;
        for (const Sampler& s : samplers_)
            if (s.next < s.times.size()) t = std::min(t, s.times[s.next]);
        return t;
    }

    // The chosen times before t1 inside a step, each from `at(t)` (the
    // state and evaluation there, one evaluation for all who want it).
    template <typename At>
    void sample_inside(double t1, At&& at) {
        for (double ts = next_sample(); ts < t1; ts = next_sample()) {
            const auto [s, e] = at(ts);
            sample_due(ts, s, e);
        }
    }

    // Whether anyone takes a row's content; if not, a driver need not
    // evaluate the model for it (skip_row() counts it instead).
    bool wants_rows() const { return wants_rows_; }
    void skip_row() { ++r_.rows; }

    // After the result's initial geometry is set, before the first row.
    void begin() {
        for (Recorder* rec : o_.recorders) rec->begin(r_);
    }

    // An accepted state; the chosen times up to it are sampled there.
    void step(double t, const State& s, const Evaluation& e) {
        if (o_.observer && o_.observer->on_step) o_.observer->on_step(t, s, e);
        for (Recorder* rec : o_.recorders) rec->step(t, s, e);
        sample_due(t, s, e);
    }

    void row(double t, const State& s, const Evaluation& e, bool final) {
        if (final) {
            r_.final_block = r_.rows;
            r_.final_time = t;
            r_.final_altitude = s.forebody.z;
            r_.final_range = s.forebody.x;
        }
        ++r_.rows;
        if (o_.keep_blocks) {
            r_.blocks.push_back(build_print_record(m_, t, s, e));
            storage_.ahead_of(r_.blocks);
        }
        for (Recorder* rec : o_.recorders) rec->row(t, s, e, final);
    }

    void end() {
        for (Recorder* rec : o_.recorders) rec->end(r_);
    }

  private:
    // Each sampler's chosen times up to t, answered with (t, s, e).
    void sample_due(double t, const State& s, const Evaluation& e) {
        for (Sampler& sm : samplers_)
            for (; sm.next < sm.times.size() && sm.times[sm.next] <= t; ++sm.next)
                sm.recorder->sample(t, s, e);
    }

    const Model& m_;
    RunResult& r_;
    const RunOutputs& o_;
    StoragePopulator storage_;
    bool wants_rows_ = true;
    struct Sampler {
        Recorder* recorder;
        std::span<const double> times;
        std::size_t next;
    };
    std::vector<Sampler> samplers_;
};

}  // namespace paraload::run_internal
