// A study set up as `paraload disperse` sets it up: from a case file's text
// and the command's choices (N, seed, sampling, shard) to the StudyInfo the
// database records, the sampler and the case runner. The command and the
// Python module (paraload.disperse) both start here, so that the same
// choices give the same database, bit for bit.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "paraload/study/case_runner.hpp"
#include "paraload/study/sampling.hpp"
#include "paraload/study/study_case.hpp"
#include "paraload/study/study_driver.hpp"
#include "paraload/study/study_store.hpp"

namespace paraload::study {

struct StudyRequest {
    std::uint64_t cases = 0;
    std::optional<std::uint64_t> seed;    // else the table's, else 1
    std::string sampling;                 // "mc", "lhs"; "" the table's, else mc
    std::uint64_t shard = 0, shards = 0;  // slice k of K; 0: the whole study
};

struct StudySetup {
    StudyCase study_case;
    Sampling sampling = Sampling::monte_carlo;
    StudyInfo info;
    std::pair<std::uint64_t, std::uint64_t> range;  // the case indices to run, [first, second)
};

// Throws InputError (the case file refused, naming `file`) and
// std::invalid_argument (an unknown sampling, a shard outside 1..K).
StudySetup set_up_study(const std::string& case_text, const std::string& file,
                        const StudyRequest& request);

DispersionSampler study_sampler(const StudySetup& setup);
StudyCaseRunner study_case_runner(const StudySetup& setup);

// Runs the cases of the setup's range that `store` is missing on
// `options.threads` threads (options' begin and end are the setup's); an
// empty range is an empty study.
StudyProgress run_set_up_study(StudyStore& store, const StudySetup& setup, StudyRunOptions options);

}  // namespace paraload::study
