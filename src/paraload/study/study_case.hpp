// A study's case: the nominal run and its [dispersions] table, read from the
// case file's text. `paraload disperse` reads its case file so and `paraload
// rerun` the text a study stored, so that both build a case's inputs from
// the same nominal run and the same dispersions.
#pragma once

#include <string>
#include <string_view>

#include "paraload/run/run_request.hpp"
#include "paraload/study/dispersions.hpp"

namespace paraload::study {

struct StudyCase {
    CaseRun nominal;
    Dispersions dispersions;
};

// Throws InputError (the case file's problems, one run expected, at least
// one dispersed input) naming `file`.
StudyCase read_study_case(std::string_view text, const std::string& file);

}  // namespace paraload::study
