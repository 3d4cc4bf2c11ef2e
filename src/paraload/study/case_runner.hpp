// One case of a dispersion study: the nominal case with the case's draws
// applied, planned with plan() as `paraload run` plans it (the same
// precedence), built (build_model validates: a drawn value outside an
// input's plausible range makes the case `failed`, with the message), run
// with the summary recorder only, and the summary's numbers as the
// outputs. Safe to call from several threads at once (every call works on
// its own copy of the case).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "paraload/run/plan.hpp"
#include "paraload/run/run_request.hpp"
#include "paraload/run/run_summary.hpp"
#include "paraload/study/dispersions.hpp"
#include "paraload/study/study_driver.hpp"

namespace paraload::study {

// The output columns, named as in the --summary JSON (io/output/
// summary_json.cpp); the slack intervals as counts, the end reason as its
// EndReason code (0 end_time, 1 end_altitude, 2 numerical_failure).
const std::vector<std::string>& case_output_names();

// The summary's numbers in case_output_names()' order.
std::vector<double> case_outputs(const RunSummary& s);

class StudyCaseRunner {
  public:
    StudyCaseRunner(CaseRun nominal, Dispersions dispersions, RunOverrides overrides = {});
    CaseOutcome operator()(std::span<const double> draws) const;
    // The nominal case with the draws applied (InputError when one is refused).
    Case dispersed_case(std::span<const double> draws) const;

  private:
    CaseRun nominal_;
    Dispersions dispersions_;
    RunOverrides overrides_;
};

}  // namespace paraload::study
