#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "paraload/study/study_driver.hpp"
#include "study_temp_dir.hpp"

using namespace paraload::study;
namespace fs = std::filesystem;

namespace {

// Each test's own folder (study_temp_dir.hpp).
struct TempDir : StudyTempDir {
    TempDir() : StudyTempDir("paraload_driver") {}
};

Dispersions two_inputs() {
    Dispersions d;
    DispersedInput a;
    a.path = "initial.velocity";
    a.distribution.kind = DistributionKind::normal;
    a.distribution.mean = 187.5;
    a.distribution.sigma = 5;
    a.nominal = 187.5;
    DispersedInput b;
    b.path = "decelerator.mass";
    b.application = Application::relative;
    b.distribution.kind = DistributionKind::uniform;
    b.distribution.lower = -0.03;
    b.distribution.upper = 0.03;
    b.nominal = 50;
    d.inputs = {a, b};
    return d;
}

StudyInfo info_for(const Dispersions& d, std::uint64_t n) {
    StudyInfo info;
    info.case_text = "fake";
    info.version = "test";
    info.seed = 3;
    info.case_count = n;
    info.sampling = "lhs";
    for (const auto& in : d.inputs) info.inputs.push_back(in.path);
    info.outputs = {"peak_tension", "end_time"};
    return info;
}

// A fake model: outputs a function of the draws; some cases fail, one
// throws, and the time spent varies so that threads finish out of order.
CaseOutcome fake_runner(std::uint64_t i, std::span<const double> draws) {
    if (i % 37 == 5) throw std::runtime_error("the tether broke in case " + std::to_string(i));
    volatile double spin = 0;
    for (std::uint64_t k = 0; k < (i % 7) * 2000; ++k) spin = spin + 1;
    CaseOutcome out;
    if (i % 19 == 3) {
        out.status = CaseStatus::numerical_failure;
        out.message = "step size underflow";
        return out;
    }
    out.outputs = {0.5 * draws[1] * draws[0] * draws[0], std::sqrt(draws[0])};
    return out;
}

void expect_same_table(const std::string& a, const std::string& b) {
    const auto ra = read_cases(a), rb = read_cases(b);
    ASSERT_EQ(ra.size(), rb.size());
    for (std::size_t k = 0; k < ra.size(); ++k) EXPECT_TRUE(ra[k].identical(rb[k])) << "row " << k;
}

StudyRunOptions on(unsigned threads, std::uint64_t begin = 0, std::uint64_t end = 0) {
    StudyRunOptions o;
    o.threads = threads;
    o.begin = begin;
    o.end = end;
    return o;
}

}  // namespace

TEST(StudyDriver, SameTableOnOneAndTwoThreadsAndAfterAResume) {
    TempDir dir;
    const std::uint64_t n = 600;
    const Dispersions d = two_inputs();
    const DispersionSampler sampler(d, 3, n, Sampling::latin_hypercube);
    const StudyInfo info = info_for(d, n);
    {
        StudyStore store(dir.file("one.db"), info, 50);
        const auto p = run_study(store, sampler, fake_runner, on(1));
        EXPECT_EQ(p.done, n);
        EXPECT_GT(p.failed, 0u);
    }
    {
        StudyStore store(dir.file("two.db"), info, 50);
        run_study(store, sampler, fake_runner, on(2));
    }
    expect_same_table(dir.file("one.db"), dir.file("two.db"));
    {
        // Interrupted: a third of the cases, then the rest on two threads.
        {
            StudyStore store(dir.file("resumed.db"), info, 50);
            run_study(store, sampler, fake_runner, on(2, 100, 300));
        }
        StudyStore store(dir.file("resumed.db"), info, 50);
        const auto p = run_study(store, sampler, fake_runner, on(2));
        EXPECT_EQ(p.total, n - 200);
    }
    expect_same_table(dir.file("one.db"), dir.file("resumed.db"));

    const auto rows = read_cases(dir.file("one.db"));
    EXPECT_EQ(rows[5].status, CaseStatus::failed);
    EXPECT_EQ(rows[5].message, "the tether broke in case 5");
    EXPECT_TRUE(std::isnan(rows[5].outputs[0]));
    EXPECT_EQ(rows[3].status, CaseStatus::numerical_failure);
    EXPECT_EQ(rows[0].inputs, sampler.values(0));
}

TEST(StudyDriver, ShardsCoverTheStudyOnce) {
    for (std::uint64_t n : {1u, 7u, 100u, 1001u})
        for (std::uint64_t k : {1u, 2u, 3u, 8u}) {
            std::uint64_t next = 0;
            for (std::uint64_t j = 1; j <= k; ++j) {
                const auto [b, e] = shard_range(j, k, n);
                EXPECT_EQ(b, next);
                EXPECT_LE(e - b, n / k + 1);
                next = e;
            }
            EXPECT_EQ(next, n);
        }
    EXPECT_THROW(shard_range(3, 2, 10), std::invalid_argument);
}

TEST(StudyDriver, ShardsMergeIntoTheWholeStudy) {
    TempDir dir;
    const std::uint64_t n = 250;
    const Dispersions d = two_inputs();
    const DispersionSampler sampler(d, 3, n, Sampling::latin_hypercube);
    StudyInfo info = info_for(d, n);
    {
        StudyStore whole(dir.file("whole.db"), info);
        run_study(whole, sampler, fake_runner);
    }
    std::vector<std::string> shards;
    for (std::uint64_t k = 1; k <= 3; ++k) {
        StudyInfo s = info;
        s.shard = std::to_string(k) + "/3";
        shards.push_back(dir.file("shard" + std::to_string(k) + ".db"));
        StudyStore store(shards.back(), s);
        const auto [b, e] = shard_range(k, 3, n);
        run_study(store, sampler, fake_runner, on(1, b, e));
    }
    merge_studies(shards, dir.file("merged.db"));
    expect_same_table(dir.file("whole.db"), dir.file("merged.db"));
}

TEST(StudyDriver, RunnerBreakingItsContractStopsTheStudy) {
    TempDir dir;
    const Dispersions d = two_inputs();
    const DispersionSampler sampler(d, 3, 10, Sampling::monte_carlo);
    StudyStore store(dir.file("a.db"), info_for(d, 10));
    const CaseRunner wrong = [](std::uint64_t, std::span<const double>) {
        CaseOutcome o;
        o.outputs = {1.0};
        return o;
    };
    EXPECT_THROW(run_study(store, sampler, wrong, on(2)), std::logic_error);
}
