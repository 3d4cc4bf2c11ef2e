// One case of a study as a case file of its own (paraload rerun): the
// study's nominal run with the case's stored draws applied by the study's
// own StudyCaseRunner::dispersed_case, written by write_case_toml() with
// each drawn input commented (its distribution and how it was applied).
// Running the file plans and builds the case as the study did, so its
// summary equals the study's row bit for bit.
#pragma once

#include <stdexcept>
#include <string>

#include "paraload/study/study_store.hpp"

namespace paraload::study {

// The case cannot be written as a case file: the study refused its draws
// (a drawn value outside the input's plausible range), or the draws do not
// fit the study's inputs.
class RerunError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct RerunCase {
    std::string toml;
    // The draws this build's sampler gives for the case equal the stored
    // ones (false: the study was run by a paraload that draws otherwise;
    // the file has the stored draws, which made the stored outputs).
    bool draws_match_sampler = true;
};

// `study_name` names the study in the file's comments and in messages.
// Throws RerunError, or InputError when the stored case text is refused.
RerunCase rerun_case(const StudyInfo& info, const CaseRow& row, const std::string& study_name);

}  // namespace paraload::study
