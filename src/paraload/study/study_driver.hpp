// The study driver: runs the cases a study database is still missing on a
// pool of threads, each case's draws from the counter-based sampler, and
// writes one row per case. The case runner is a function (index, draws) ->
// outcome, so that the driver knows nothing of the model; it must be safe
// to call from several threads at once. A runner that throws records the
// case as failed with the exception's message, and the study goes on.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "paraload/study/dispersions.hpp"
#include "paraload/study/study_store.hpp"

namespace paraload::study {

struct CaseOutcome {
    CaseStatus status = CaseStatus::ok;
    std::string message;
    std::vector<double> outputs;  // in StudyInfo::outputs' order; empty: all NaN
};

using CaseRunner =
    std::function<CaseOutcome(std::uint64_t case_index, std::span<const double> draws)>;

struct StudyProgress {
    std::uint64_t done = 0, failed = 0, total = 0;  // of this run (the missing cases)
};

struct StudyRunOptions {
    unsigned threads = 1;
    // The slice of case indices to run, [begin, end); end 0 means N.
    std::uint64_t begin = 0, end = 0;
    // Called (under the writer's lock) after each case.
    std::function<void(const StudyProgress&)> progress;
};

// Slice k of K (1 <= k <= K) of [0, N): contiguous, sizes differing by at most one.
std::pair<std::uint64_t, std::uint64_t> shard_range(std::uint64_t k, std::uint64_t shards,
                                                    std::uint64_t case_count);

// Case `case_index`'s row: its draws, and the runner's outcome (a runner
// that throws: the case failed, with the message; no outputs: all NaN).
// Throws std::logic_error when the runner gives other than `output_count`
// outputs. What every thread (and every MPI rank) does with a case.
CaseRow run_case(std::uint64_t case_index, const DispersionSampler& sampler,
                 const CaseRunner& runner, std::size_t output_count);

// The cases of `options`' range [begin, end) that `store` has no row for,
// in index order: what a run of the study must still do, on threads or on
// MPI ranks. Throws std::invalid_argument for a range outside the study or
// a sampler of other inputs than the store's.
std::vector<std::uint64_t> cases_to_run(const StudyStore& store, const DispersionSampler& sampler,
                                        const StudyRunOptions& options);

// Runs every case of [begin, end) that `store` has no row for; returns the
// progress at the end. Rows are committed before it returns.
StudyProgress run_study(StudyStore& store, const DispersionSampler& sampler,
                        const CaseRunner& runner, const StudyRunOptions& options = {});

}  // namespace paraload::study
