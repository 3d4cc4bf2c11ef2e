// A sequence of decelerators on one forebody: a drogue, released, then the
// main (docs/inflation.md §8). Each phase is a run of its own case (a case
// file's [[runs]] entries under [sequence]); a phase ends when its
// decelerator is released (decelerator.opening.release, EndReason::released)
// and the next starts there: at that time, with the forebody's state, and
// its own decelerator trailing the forebody along the flight path, at line
// stretch or with its pack just released (decelerator.opening.start). The
// released decelerator is not followed further.
#pragma once

#include <string>
#include <vector>

#include "paraload/case.hpp"
#include "paraload/dynamics/state.hpp"
#include "paraload/run/recorder.hpp"

namespace paraload {

// The next phase's case: `next` starting at `time` [s] from the forebody's
// state `forebody` (its [initial] and run.start_time replaced; the
// decelerator along the forebody's flight path at its speed, not turning).
Case next_phase_case(const Case& next, double time, const BodyState& forebody);

// Keeps the last accepted state of a run: where the next phase starts (and
// what a failed run's report shows).
class EndStateRecorder : public Recorder {
  public:
    void step(double t, const State& s, const Evaluation&) override {
        time_ = t;
        state_ = s;
        seen_ = true;
    }
    bool wants_rows() const override { return false; }
    bool seen() const { return seen_; }
    double time() const { return time_; }
    const State& state() const { return state_; }

  private:
    double time_ = 0;
    State state_{};
    bool seen_ = false;
};

}  // namespace paraload
