// TOML case files: everything a 1973 card deck describes, with named, grouped
// keys, SI by default and values that may carry their unit ("50 ft").
// docs/case-format.md describes every key; examples/*.toml are cases.
//
// A file is one case, or, with an array of `[[runs]]` tables, several: each
// `[[runs]]` entry is one run whose keys override the top-level ones (the
// top level is then shared by the runs and is not a run itself), as a deck's
// later runs reuse its tables. With a `[sequence]` table, `phases = [names]`
// one per [[runs]] entry, the runs are the phases of one flight (a drogue,
// then the main): every phase but the last releases its decelerator.
//
// The reader refuses a file before anything runs: a TOML syntax error stops
// it at once; otherwise every problem is collected (unknown keys, missing
// required keys, wrong types, unknown units or units of the wrong dimension,
// table shapes, then validate_case() of every run) and all are thrown
// together in one CaseFileError. Each problem names the file, `line N`, the
// key path (`decelerator.inflation.area[3]`, `runs[2].initial.altitude`;
// array elements and runs counted from 1) and what was expected and found.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "paraload/case.hpp"
#include "paraload/input/input_error.hpp"
#include "paraload/integrate/integrator_settings.hpp"
#include "paraload/model_options.hpp"
#include "paraload/run/run_request.hpp"  // CaseOutputs, CaseIntegration, CaseRun

namespace paraload {

struct CaseFile {
    std::string file;
    std::vector<CaseRun> runs;  // at least one
    CaseOutputs outputs;
    // [sequence]: the runs are the phases of one flight, named so, each
    // starting where the one before released its decelerator
    // (run/sequence.hpp). Empty: independent runs.
    std::vector<std::string> sequence;
};

// Reads and parses a case file; `path` as given names the file in messages
// and locates the outputs. Throws CaseFileError (an InputError), also when
// the file cannot be read.
CaseFile read_case_file(const std::string& path);

// Parses the text of a case file named `file_name`. Throws CaseFileError.
CaseFile parse_case_toml(std::string_view text, const std::string& file_name);

// The inflation table a case with [decelerator.opening] and no
// [decelerator.inflation] gets: one point at run.start_time, not read by the
// dynamics, for the listing's echo and the checks that read it (its added
// mass 0, the least there is). The writer leaves such a table out.
InflationSchedule opening_stand_in_table(const Case& c);

// `FILE:line N: key.path: expected ..., found ...` (the location and the key
// path left out when empty).
std::string format_case_problem(const InputProblem& p);

// An InputError whose what() is one format_case_problem() line per problem.
class CaseFileError : public InputError {
  public:
    explicit CaseFileError(std::vector<InputProblem> problems);
    const char* what() const noexcept override { return text_.c_str(); }

  private:
    std::string text_;
};

}  // namespace paraload
