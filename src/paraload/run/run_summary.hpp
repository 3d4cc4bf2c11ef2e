// The summary of one run: the peaks of the quantities a designer sizes
// against (riser tension, g-loads, dynamic pressures, angles of attack), the
// intervals with a slack bridle leg or a slack riser, how the run ended and
// the work it took.
//
// SummaryRecorder is a StepObserver: run_case() calls it at every accepted
// state (the start of each step and the end of the run) with the evaluation
// the step itself made there, so the peaks are over every step, not only the
// printed blocks, and cost no extra evaluation. Each observed state is turned
// into a PrintRecord with build_print_record(), so the load factors, angles
// and dynamic pressures are exactly the quantities the listing and the CSV
// print (NA, NN, NAP, NNP, ALPDEG, ALPPDE, DYPR, DYPRP).
//
// Intervals have a resolution of one step: an interval opens at the first
// observed state in the new condition and closes at the first observed state
// out of it (a later integrator with event location may refine this). An
// interval still open when the run ends closes at the last observed state
// and is marked open_at_end.
//
//   const Model model = build_model(c, options);
//   SummaryRecorder recorder(model);
//   const StepObserver observer = recorder.observer();
//   const auto start = std::chrono::steady_clock::now();
//   const RunResult result = run_case(model, run_number, &observer);
//   const RunSummary summary = recorder.finish(result, seconds_since(start));
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "paraload/dynamics/model.hpp"
#include "paraload/inflation/deployment.hpp"
#include "paraload/run/recorder.hpp"
#include "paraload/run/run_control.hpp"
#include "paraload/run/run_result.hpp"

namespace paraload {

// The largest |value| of a quantity, with its sign kept and its time.
struct Peak {
    double magnitude = 0;   // max |value| (for a positive quantity, the value)
    double value = 0;       // the value at the peak, sign kept
    double time = 0;        // [s]
    bool observed = false;  // at least one finite value was seen
};

enum class SlackLeg {
    leg1,  // LH1 slack: the riser pulls from attach point 2 (at_attach_point2)
    leg2,  // LH2 slack: the riser pulls from attach point 1 (at_attach_point1)
};

struct BridleSlackInterval {
    double start = 0;  // [s] first observed state with the leg slack
    double end = 0;    // [s] first observed state with it taut again (or the last state)
    SlackLeg leg = SlackLeg::leg1;
    bool open_at_end = false;  // still slack when the run ended
};

// The riser slack: LT < LT0 (no tension; the bodies move freely).
struct RiserSlackInterval {
    double start = 0;  // [s]
    double end = 0;    // [s]
    bool open_at_end = false;
};

// One phase of the opening under inflation by stages (decelerator.opening):
// "reefed stage 1", ..., "full open" (the last stage filling), "steady".
struct PhaseSummary {
    std::string name;
    double start = 0;       // [s]
    Peak tension;           // TENS [N]
    Peak axial_load;        // NA [g], forebody
    Peak decel_axial_load;  // NAP [g]
};

// The snatch (decelerator.opening.start = "pack_release"): the riser
// tension's first peak after line stretch, over the accepted states.
struct SnatchSummary {
    bool present = false;          // the pack deployed and reached line stretch
    double line_stretch_time = 0;  // [s]
    double peak_tension = 0;       // [N]
    double peak_time = 0;          // [s]
};

struct RunSummary {
    int run_number = 1;
    std::string title;  // the HEADER card, trailing blanks removed

    Peak tension;                 // TENS [N]
    Peak axial_load;              // NA [g], forebody
    Peak normal_load;             // NN [g]
    Peak decel_axial_load;        // NAP [g]
    Peak decel_normal_load;       // NNP [g]
    Peak dynamic_pressure;        // DYPR [N/m^2]
    Peak decel_dynamic_pressure;  // DYPRP [N/m^2]
    Peak alpha;                   // ALPDEG [deg], largest |alpha|
    Peak decel_alpha;             // ALPPDE [deg]

    std::vector<BridleSlackInterval> bridle_slack;
    std::vector<RiserSlackInterval> riser_slack;

    // Bridle iterations that did not converge. `observed`: evaluations at the
    // observed states (each step's first call and the final block's) with
    // !tether.converged. `all_calls`: every call the run made (all four
    // stages and the printed steps' calls), from the run's diagnostics
    // ("bridle-not-converged" entries, or the "bridle-not-converged-count"
    // total when there were more than the run lists); -1 if the diagnostics
    // do not give it.
    long not_converged_observed = 0;
    long not_converged_all_calls = -1;

    EndReason end_reason = EndReason::end_time;
    // The final block's T, Z, X (printed after "RUN ENDED BY CONSTRAINT");
    // after a numerical failure, the last finite observed state's, and
    // failure_time is when the failure was detected.
    double start_time = 0;    // [s], the run's (run.start_time)
    double end_time = 0;      // [s]
    double end_altitude = 0;  // [m]
    double end_range = 0;     // [m]
    double failure_time = 0;  // [s], numerical_failure only

    long steps = 0;
    long rhs_evaluations = 0;
    // Of those, the evaluations made only for printed rows (an adaptive run
    // makes none when nothing records rows).
    long print_evaluations = 0;
    long observed_states = 0;
    double wall_time = 0;  // [s]
    std::vector<Diagnostic> diagnostics;
    std::vector<Event> events;         // RunResult::events, in time order
    std::vector<PhaseSummary> phases;  // empty under the table model
    SnatchSummary snatch;
};

class SummaryRecorder : public Recorder {
  public:
    // `model` must outlive the recorder.
    explicit SummaryRecorder(const Model& model);

    // Feeds one accepted state; what the observer calls. SI only, nothing
    // allocated: the recorder's memory is constant whatever the run's length
    // (the slack intervals aside, one entry per interval).
    void on_step(double t, const State& s, const Evaluation& e);
    void step(double t, const State& s, const Evaluation& e) override { on_step(t, s, e); }
    bool wants_rows() const override { return false; }

    // An observer bound to this recorder (which must outlive it).
    StepObserver observer();

    // The summary, from what was observed, the run's result and the wall
    // time the caller measured [s]. May be called more than once.
    RunSummary finish(const RunResult& result, double wall_time_s) const;

  private:
    const Model& model_;
    RunSummary partial_;
    long observed_ = 0;
    bool bridle_open_ = false, riser_open_ = false;
    // The opening's stage of the current phase (-2 steady, -3 deploying,
    // -4 line stretch to the first stage).
    int phase_key_ = -1;
    SnatchLoad snatch_;
    bool deploying_ = false;  // the last state was the pack's deployment
    double last_time_ = 0;
    bool have_last_finite_ = false;
    double last_finite_time_ = 0, last_finite_altitude_ = 0, last_finite_range_ = 0;
};

// One observer that calls each of `observers` in turn (empty ones skipped).
StepObserver combine_observers(std::vector<StepObserver> observers);

std::string_view end_reason_name(EndReason reason);  // "end_time", "end_altitude", ...
std::string_view slack_leg_name(SlackLeg leg);       // "LH1", "LH2"

}  // namespace paraload
