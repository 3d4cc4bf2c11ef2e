// Progress of a long run on a terminal: after about a second of wall time,
// one line `run N: T = 12.3 / 14.0 s`, rewritten in place with '\r' and
// cleared when the run finishes. When the stream is not a terminal (a file,
// a pipe, a CI log) the same text as one whole line every five seconds of
// wall time, so that a long run shows it is alive and short runs stay
// silent.
//
//   Progress progress(std::cerr);  // checks isatty(fileno(stderr))
//   progress.begin_run(run_number, model.input.run.end_time);
//   const StepObserver observer = progress.observer();  // or combine_observers
//   run_case(model, run_number, &observer);
//   progress.finish();  // before writing anything else to the stream
#pragma once

#include <functional>
#include <ostream>
#include <string>

#include "paraload/run/run_control.hpp"

namespace paraload {

// isatty(fileno(stderr)).
bool stderr_is_terminal();

struct ProgressOptions {
    double delay = 1.0;     // [s] of wall time before the line first appears
    double interval = 0.1;  // [s] at least between two rewrites
    // Not a terminal: one whole line (ending '\n') every log_interval [s] of
    // wall time, the first after log_interval; 0: nothing at all.
    double log_interval = 5.0;
};

class Progress {
  public:
    using TerminalCheck = std::function<bool()>;
    using Clock = std::function<double()>;  // wall time [s], any origin

    // `is_terminal` is asked once, here; the default checks stderr. `clock`
    // defaults to std::chrono::steady_clock. `out` must outlive this.
    explicit Progress(std::ostream& out, TerminalCheck is_terminal = stderr_is_terminal,
                      ProgressOptions options = {}, Clock clock = {});
    ~Progress();  // clears the line if it is shown

    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

    // Starts a run (its number and TTT). The delay counts from the
    // construction, not from each run, so a deck of many short runs shows
    // its progress too. Clears the previous run's line.
    void begin_run(int run_number, double end_time);
    // The simulated time reached; draws the line when due.
    void update(double t);
    // Clears the line (if shown); call at the end of each run.
    void finish();

    // An observer that calls update(t) (this must outlive it).
    StepObserver observer();

    bool active() const { return active_; }  // the stream is a terminal
    bool shown() const { return shown_; }    // a line is on the screen now

  private:
    std::string text(double t) const;
    std::ostream& out_;
    bool active_;
    ProgressOptions options_;
    Clock clock_;
    int run_ = 1;
    double end_time_ = 0;
    double started_ = 0;
    double last_draw_ = 0;
    bool shown_ = false;
    bool logged_ = false;
    std::size_t width_ = 0;
};

}  // namespace paraload
