#include "paraload/study/study_driver.hpp"

#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace paraload::study {

std::pair<std::uint64_t, std::uint64_t> shard_range(std::uint64_t k, std::uint64_t shards,
                                                    std::uint64_t n) {
    if (shards == 0 || k == 0 || k > shards)
        throw std::invalid_argument("expected a shard k/K with 1 <= k <= K, found " +
                                    std::to_string(k) + "/" + std::to_string(shards));
    // (n * k) / K without overflow for any n below 2^64.
    const auto edge = [&](std::uint64_t j) {
        return static_cast<std::uint64_t>((static_cast<unsigned __int128>(n) * j) / shards);
    };
    return {edge(k - 1), edge(k)};
}

CaseRow run_case(std::uint64_t case_index, const DispersionSampler& sampler,
                 const CaseRunner& runner, std::size_t output_count) {
    CaseRow row;
    row.case_index = case_index;
    row.inputs = sampler.values(case_index);
    try {
        CaseOutcome outcome = runner(case_index, row.inputs);
        row.status = outcome.status;
        row.message = std::move(outcome.message);
        row.outputs = std::move(outcome.outputs);
    } catch (const std::exception& e) {
        row.status = CaseStatus::failed;
        row.message = e.what();
        row.outputs.clear();
    } catch (...) {
        row.status = CaseStatus::failed;
        row.message = "the case runner threw an unknown exception";
        row.outputs.clear();
    }
    if (row.outputs.empty()) row.outputs.assign(output_count, std::nan(""));
    // The runner's contract broken: the study stops.
    if (row.outputs.size() != output_count)
        throw std::logic_error("the case runner gave " + std::to_string(row.outputs.size()) +
                               " outputs for a study of " + std::to_string(output_count));
    return row;
}

std::vector<std::uint64_t> cases_to_run(const StudyStore& store, const DispersionSampler& sampler,
                                        const StudyRunOptions& options) {
    const StudyInfo& info = store.info();
    const std::uint64_t end = options.end ? options.end : info.case_count;
    if (options.begin > end || end > info.case_count)
        throw std::invalid_argument("a case range outside the study");
    if (info.inputs.size() != sampler.dispersions().inputs.size())
        throw std::invalid_argument("the sampler's inputs are not the store's");
    return store.missing(options.begin, end);
}

StudyProgress run_study(StudyStore& store, const DispersionSampler& sampler,
                        const CaseRunner& runner, const StudyRunOptions& options) {
    const StudyInfo& info = store.info();
    const std::vector<std::uint64_t> todo = cases_to_run(store, sampler, options);

    StudyProgress progress;
    progress.total = todo.size();
    std::mutex writer;
    std::atomic<std::size_t> next{0};
    std::exception_ptr failure;

    const auto work = [&] {
        try {
            while (true) {
                const std::size_t k = next.fetch_add(1);
                if (k >= todo.size()) return;
                CaseRow row = run_case(todo[k], sampler, runner, info.outputs.size());
                const std::lock_guard lock(writer);
                if (failure) return;
                ++progress.done;
                if (row.status != CaseStatus::ok) ++progress.failed;
                store.add(std::move(row));
                if (options.progress) options.progress(progress);
            }
        } catch (...) {
            const std::lock_guard lock(writer);
            if (!failure) failure = std::current_exception();
            next = todo.size();
        }
    };

    const unsigned threads = std::max(1u, options.threads);
    if (threads == 1) {
        work();
    } else {
        std::vector<std::thread> pool;
        for (unsigned t = 0; t < threads; ++t) pool.emplace_back(work);
        for (auto& t : pool) t.join();
    }
    store.commit();
    if (failure) std::rethrow_exception(failure);
    return progress;
}

}  // namespace paraload::study
