// The printed listing of one run, laid out as the 1973 program printed it
// (manual section IV-2 and its sample pages), so that it can be laid beside
// an archived ZK886 listing:
//
//   - the initial-geometry page of BRIDLE (FORMATs 53-56): the CONT title,
//     "INITIAL VALUES, ENGINEERING UNITS ARE METRIC ...", 4 heading rows and
//     the 46 values;
//   - the input echo of the main program (FORMATs 55, 56, 53, 58-60): ATMOS,
//     TIMEI + TTI(16), AREAI + SSPI(16), KKS(8), TTENS(8);
//   - the aerodynamic pages (FORMATs 17, 18, 3-16): angle arrays in degrees,
//     Mach arrays and the 8 coefficient arrays, each padded with zeros to the
//     1973 size (8 Mach x 16 angles) as the 1973 arrays were;
//   - the output blocks (FORMAT 51), under the 7 heading rows of FORMAT 50,
//     repeated on a new page every 6 blocks; the final block after FORMAT 52
//     "RUN ENDED BY CONSTRAINT"; each diagnostic after the block it follows;
//   - each event of the run (RunResult::events: riser slack and taut, bridle
//     configuration, reaction control, table corners, the step switch, the
//     end) as one line "  EVENT at T = ... s: KIND: what" after the last
//     block printed at or before its time, " (to one step)" added when a
//     fixed step only bracketed it.
//
// Carriage control is interpreted, not printed: a record whose control
// character is '1' starts with a form feed '\f', a blank control character is
// dropped. Trailing blanks are not written. Lines end with '\n'.
#pragma once

#include <ostream>
#include <string_view>
#include <variant>
#include <vector>

#include "paraload/case.hpp"
#include "paraload/dynamics/model.hpp"
#include "paraload/model_options.hpp"
#include "paraload/run/recorder.hpp"
#include "paraload/run/run_result.hpp"

namespace paraload {

// The label before the atmosphere's description on the input-echo page
// (FORMAT 55): the 1973 program's literal "SHUTTLE ROCKET MOTOR", printed for
// any vehicle, under the 1973 equations (an archived listing compares line by
// line); "ATMOSPHERE" under the manual's.
std::string_view listing_vehicle_label(EquationSet equations);

// The listing of a finished run, from RunResult::blocks (kept by the run).
void write_listing(std::ostream& out, const Case& c, const RunResult& result,
                   EquationSet equations = EquationSet::listing_1973);

// The same listing streamed as the run makes it (a Recorder: run_case with
// RunOutputs::keep_blocks off holds no block): the pages before the blocks
// at begin(), each block as its row is made, each diagnostic and event line
// as soon as the next block shows its place, the rest at end(). What it
// writes is byte for byte what write_listing writes for the same run.
class ListingRecorder : public Recorder {
  public:
    // `model` and `out` must outlive the recorder.
    ListingRecorder(const Model& model, std::ostream& out);

    void begin(const RunResult& live) override;
    void row(double t, const State& s, const Evaluation& e, bool final) override;
    void end(const RunResult& result) override;

  private:
    // A diagnostic or event line waiting for its place in the listing.
    struct Note {
        long blocks_before;  // -1: an event whose next block is not made yet
        double time;
        std::size_t index;  // in RunResult::diagnostics or ::events
        // Diagnostics before events at equal time, as write_listing orders them.
        std::variant<Diagnostic, Event> what;
    };
    void collect(const RunResult& r);
    void place_events(double before_time);
    void write_notes_up_to(long printed);

    const Model& model_;
    std::ostream& out_;
    const RunResult* live_ = nullptr;
    std::size_t diagnostics_seen_ = 0;
    std::size_t events_seen_ = 0;
    std::vector<Note> pending_;
    long written_ = 0;  // blocks written
    int on_page_ = 0;   // regular blocks under the current heading
};

}  // namespace paraload
