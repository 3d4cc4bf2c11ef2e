// The run summaries as JSON, and as a short block of text for people.
//
// JSON: one object,
//   {"program": "paraload", "file": DECK, "equations": "1973" | "manual",
//    "interval_resolution": "...", "runs": [ {...}, ... ]}
// each run with the keys below; units are in the key names (N, g, Pa =
// N/m^2, deg, s, m). A peak of a signed quantity gives its magnitude
// (`peak_axial_load_g`), the value with its sign (`peak_axial_load_signed_g`)
// and its time. Numbers are written so that they read back to the same
// doubles; a non-finite number is written null.
//
//   run, title,
//   peak_tension_N, peak_tension_time_s,
//   peak_axial_load_g, peak_axial_load_signed_g, peak_axial_load_time_s,
//   peak_normal_load_g, ..._signed_g, ..._time_s,             (forebody NA, NN)
//   decelerator_peak_axial_load_g, ..., decelerator_peak_normal_load_g, ... (NAP, NNP)
//   peak_dynamic_pressure_Pa, peak_dynamic_pressure_time_s,   (DYPR)
//   decelerator_peak_dynamic_pressure_Pa, ..._time_s,         (DYPRP)
//   max_abs_alpha_deg, max_abs_alpha_signed_deg, max_abs_alpha_time_s,
//   decelerator_max_abs_alpha_deg, ...,
//   bridle_slack_intervals: [{"start_s", "end_s", "slack_leg": "LH1"|"LH2", "open_at_end"}],
//   riser_slack_intervals: [{"start_s", "end_s", "open_at_end"}],
//   bridle_iterations_not_converged            (at the observed states),
//   bridle_iterations_not_converged_all_calls  (every call, from the diagnostics; null if unknown),
//   end_reason: "end_time" | "end_altitude" | "numerical_failure",
//   end_time_s, end_altitude_m, end_range_m, failure_time_s (numerical_failure only),
//   steps, rhs_evaluations, print_evaluations (of those, made only for printed rows),
//   observed_states, wall_time_s,
//   diagnostics: [{"severity": "warning"|"fatal", "time_s", "code", "message"}],
//   events: [{"time_s", "kind": "riser-slack"|..., "description", "located"}]
//     (integrate/events.hpp; located false: a fixed step bracketed it),
//   phases (inflation by stages): [{"name", "start_time_s", "peak_tension_N", ...}],
//   snatch (a deployment): {"line_stretch_time_s", "peak_tension_N", "peak_tension_time_s"}
// and, for a sequence (SummaryJsonInfo::sequence), a top-level
//   phases: [{"name", "run", "start_time_s", "end_time_s", "end_reason",
//             "peak_tension_N", "peak_tension_time_s", "peak_axial_load_g", ...,
//             "decelerator_peak_axial_load_g", ..., "snatch"}]
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "paraload/run/run_summary.hpp"

namespace paraload {

struct SummaryJsonInfo {
    std::string file;       // the deck (or case file) as given
    std::string equations;  // "1973" or "manual" (equation_set_name), or empty
    // A sequence's phase names, one per run (CaseFile::sequence): the
    // document then has a top-level "phases" list, a phase per run with its
    // name, start and end, how it ended, its peak tension and g's and its
    // snatch load.
    std::vector<std::string> sequence;
};

// Writes the JSON document (indented, ending with a newline).
void write_summary_json(std::ostream& out, const std::vector<RunSummary>& runs,
                        const SummaryJsonInfo& info);

// A short block (about ten lines) for a terminal: peak tension, the peak
// g's, q's and |alpha| of both bodies, slack intervals, how the run ended
// and the work it took.
void print_summary(std::ostream& out, const RunSummary& summary);

}  // namespace paraload
