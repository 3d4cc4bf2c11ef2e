// What a run emits, and who records it: the caller chooses the recorders
// (the summary only, a time series, the CSV or the listing streaming to a
// file, ...) and whether the run keeps every printed block in
// RunResult::blocks (for the plots, which lay the whole run out at the end).
//
//   SummaryRecorder summary(model);                // io-free, constant memory
//   CsvRecorder csv(model, out);                   // io/output/csv_writer.hpp
//   ListingRecorder listing(model, lst);           // io/output/listing_writer.hpp
//   RunOutputs outputs;
//   outputs.recorders = {&summary, &csv, &listing};
//   outputs.keep_blocks = false;                   // no PrintRecord kept
//   const RunResult r = run_case(model, 1, settings, outputs);
//
// A recorder sees SI quantities (the State and the Evaluation the run made
// there) and converts what it writes itself; nothing is built for a
// recorder that ignores a call.
#pragma once

#include <span>
#include <vector>

#include "paraload/dynamics/equations_of_motion.hpp"
#include "paraload/integrate/events.hpp"

namespace paraload {

struct RunResult;
struct StepObserver;

class Recorder {
  public:
    virtual ~Recorder() = default;
    // The run starts: `live` is the result the run fills as it goes, its
    // initial geometry set, its diagnostics and events appended as they
    // happen (a recorder may read them at each later call). `live` is valid
    // until the last row(); end() gets the finished result instead.
    virtual void begin(const RunResult& /*live*/) {}
    // Each accepted state: the start of every step, the states on both
    // sides of a located event, the end of the run.
    virtual void step(double /*t*/, const State&, const Evaluation&) {}
    // Each printed row (the print schedule's times; `final`: the block after
    // RUN ENDED BY CONSTRAINT).
    virtual void row(double /*t*/, const State&, const Evaluation&, bool /*final*/) {}
    // Whether row() is used. When no recorder uses rows and no block is
    // kept, an adaptive run makes no evaluation at the print schedule's
    // times inside its steps (half a summary-only descent's evaluations).
    virtual bool wants_rows() const { return true; }
    // Times [s], sorted, at which the recorder wants the state: sample() is
    // called once for each the run reaches, in order. An adaptive run gives
    // the state at the time itself, from its dense output; a fixed-step run
    // the first step at or after it (with that step's time). A time before
    // the start is answered at the start.
    virtual std::span<const double> sample_times() const { return {}; }
    virtual void sample(double /*t*/, const State&, const Evaluation&) {}
    // The run is over: its events, diagnostics, end and statistics.
    virtual void end(const RunResult&) {}
};

struct RunOutputs {
    const StepObserver* observer = nullptr;  // sees every accepted state, like step()
    std::vector<Recorder*> recorders;
    // Keep every printed row as a PrintRecord in RunResult::blocks (in
    // degrees, 84 columns). Off: no PrintRecord is made for the result, and
    // a run's memory does not grow with its length.
    bool keep_blocks = true;
};

}  // namespace paraload
