#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <random>
#include <thread>

#include "paraload/study/random_stream.hpp"
#include "paraload/study/study_store.hpp"
#include "study_temp_dir.hpp"

using namespace paraload::study;
namespace fs = std::filesystem;

namespace {

// Each test's own folder (study_temp_dir.hpp).
struct TempDir : StudyTempDir {
    TempDir() : StudyTempDir("paraload_study") {}
};

StudyInfo study(std::uint64_t n) {
    StudyInfo info;
    info.case_text = "[initial]\naltitude = \"10000 ft\"\n";
    info.options = R"({"integrator":"dopri5"})";
    info.version = "0.1.0";
    info.seed = 0xfedcba9876543210u;  // above 2^63: stored as a negative integer, bit for bit
    info.case_count = n;
    info.sampling = "lhs";
    info.inputs = {"decelerator.mass", "initial.velocity"};
    info.outputs = {"peak_tension", "peak_tension_time", "end_time"};
    return info;
}

// A fake case: values that test the storage's exactness (-0.0, subnormals,
// the largest double, infinities, NaN for a failed case's outputs).
CaseRow fake_case(std::uint64_t i) {
    CaseRow row;
    row.case_index = i;
    const double u = case_uniform(99, i, 0), v = case_uniform(99, i, 1);
    row.inputs = {100 * u, i % 17 == 0 ? -0.0 : v};
    row.outputs = {1e5 * u * v, i % 11 == 0 ? 5e-324 : u / 3,
                   i % 23 == 0 ? std::numeric_limits<double>::max() : 3.0};
    if (i % 29 == 0) row.outputs[2] = -std::numeric_limits<double>::infinity();
    if (i % 13 == 0) {
        row.status = i % 26 == 0 ? CaseStatus::numerical_failure : CaseStatus::failed;
        row.message = "fake failure of case " + std::to_string(i);
        row.outputs.assign(3, std::nan(""));
    }
    return row;
}

void write_all(const std::string& path, std::uint64_t n, std::size_t batch) {
    StudyStore store(path, study(n), batch);
    for (std::uint64_t i : store.missing(0, n)) store.add(fake_case(i));
}

void expect_same_table(const std::string& a, const std::string& b) {
    const auto ra = read_cases(a), rb = read_cases(b);
    ASSERT_EQ(ra.size(), rb.size());
    for (std::size_t k = 0; k < ra.size(); ++k)
        EXPECT_TRUE(ra[k].identical(rb[k])) << "row " << k << " case " << ra[k].case_index;
}

}  // namespace

TEST(StudyStore, RowsReadBackBitForBit) {
    TempDir dir;
    const std::string path = dir.file("a.db");
    write_all(path, 200, 16);
    const auto rows = read_cases(path);
    ASSERT_EQ(rows.size(), 200u);
    for (std::uint64_t i = 0; i < 200; ++i) EXPECT_TRUE(rows[i].identical(fake_case(i))) << i;
    EXPECT_TRUE(std::signbit(rows[0].inputs[1]));  // -0.0 kept
    EXPECT_EQ(rows[11].outputs[1], 5e-324);
    EXPECT_EQ(read_study_info(path).difference(study(200)), "");
    EXPECT_EQ(read_study_info(path).seed, 0xfedcba9876543210u);
}

TEST(StudyStore, MissingCasesAndBatches) {
    TempDir dir;
    const std::string path = dir.file("a.db");
    {
        StudyStore store(path, study(10), 4);
        for (std::uint64_t i : {0, 1, 3, 7, 9}) store.add(fake_case(i));
        // Four rows made a batch, committed; the fifth is in flight.
        EXPECT_EQ(store.row_count(), 4u);
        EXPECT_EQ(store.missing(0, 10), (std::vector<std::uint64_t>{2, 4, 5, 6, 8, 9}));
        EXPECT_TRUE(fs::exists(path + "-wal"));  // journal_mode = WAL
        store.commit();
        EXPECT_EQ(store.missing(0, 10), (std::vector<std::uint64_t>{2, 4, 5, 6, 8}));
        EXPECT_EQ(store.missing(5, 8), (std::vector<std::uint64_t>{5, 6}));
    }
    StudyStore again(path, study(10));
    EXPECT_EQ(again.row_count(), 5u);
}

TEST(StudyStore, ResumingAnotherStudyRefused) {
    TempDir dir;
    const std::string path = dir.file("a.db");
    write_all(path, 20, 8);
    auto other = study(20);
    other.seed = 7;
    try {
        StudyStore store(path, other);
        FAIL() << "accepted";
    } catch (const StudyStoreError& e) {
        EXPECT_EQ(std::string(e.what()), path + ": the database holds another study (seed " +
                                             std::to_string(0xfedcba9876543210u) + " against 7)");
    }
    other = study(21);
    EXPECT_THROW(StudyStore(path, other), StudyStoreError);
    other = study(20);
    other.outputs.push_back("evaluations");
    EXPECT_THROW(StudyStore(path, other), StudyStoreError);
    EXPECT_THROW(read_cases(dir.file("none.db")), StudyStoreError);
}

TEST(StudyStore, NotADatabaseNamed) {
    TempDir dir;
    const std::string path = dir.file("case.toml");
    {
        std::FILE* f = std::fopen(path.c_str(), "w");
        std::fputs("[initial]\naltitude = 3048\n and more text to fill a page header\n", f);
        std::fclose(f);
    }
    try {
        StudyStore store(path, study(5));
        FAIL() << "accepted";
    } catch (const StudyStoreError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(path + ": not a study database (SQLite: ", 0), 0u)
            << e.what();
    }
    EXPECT_THROW(read_study_info(path), StudyStoreError);
}

TEST(StudyStore, ColumnNamesChecked) {
    TempDir dir;
    auto info = study(5);
    info.outputs.push_back("decelerator.mass");
    EXPECT_THROW(StudyStore(dir.file("a.db"), info), StudyStoreError);
    info = study(5);
    info.outputs.push_back("status");
    EXPECT_THROW(StudyStore(dir.file("b.db"), info), StudyStoreError);
    // A quote in a name is escaped, not SQL.
    info = study(5);
    info.outputs.push_back("odd\"name");
    StudyStore store(dir.file("c.db"), info);
    CaseRow row = fake_case(1);
    row.outputs.push_back(1.5);
    store.add(row);
    store.commit();
    EXPECT_EQ(read_cases(dir.file("c.db"))[0].outputs.back(), 1.5);
}

TEST(StudyStore, KilledWriterThenResumeEqualsUninterruptedRun) {
    TempDir dir;
    const std::uint64_t n = 3000;
    const std::string reference = dir.file("reference.db"), killed = dir.file("killed.db");
    write_all(reference, n, 32);

    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        // The child writes slowly so that the kill lands mid-study.
        try {
            StudyStore store(killed, study(n), 32);
            for (std::uint64_t i = 0; i < n; ++i) {
                store.add(fake_case(i));
                std::this_thread::sleep_for(std::chrono::microseconds(50));
            }
        } catch (...) {
            _exit(2);
        }
        _exit(0);
    }
    // The kill at a random moment after the first batch is committed (read
    // from this process, as another reader of the study would), so that it
    // lands mid-study, possibly mid-commit.
    const auto start = std::chrono::steady_clock::now();
    while (committed_case_count(killed) == 0 &&
           std::chrono::steady_clock::now() - start < std::chrono::seconds(20))
        std::this_thread::sleep_for(std::chrono::microseconds(200));
    std::random_device entropy;
    const int delay_us = static_cast<int>(entropy() % 20000);
    std::this_thread::sleep_for(std::chrono::microseconds(delay_us));
    kill(child, SIGKILL);
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the writer finished before the kill";

    std::uint64_t kept = 0;
    {
        StudyStore store(killed, study(n), 32);
        kept = store.row_count();
        const auto missing = store.missing(0, n);
        EXPECT_EQ(kept + missing.size(), n);
        for (std::uint64_t i : missing) store.add(fake_case(i));
    }
    RecordProperty("kill_delay_us", delay_us);
    RecordProperty("rows_committed_before_kill", static_cast<int>(kept));
    SCOPED_TRACE("killed " + std::to_string(delay_us) + " us after the first commit with " +
                 std::to_string(kept) + " rows committed");
    EXPECT_GT(kept, 0u);
    EXPECT_LT(kept, n);
    EXPECT_EQ(kept % 32, 0u);  // whole batches only
    expect_same_table(killed, reference);
}

TEST(StudyStore, MergeShards) {
    TempDir dir;
    const std::uint64_t n = 100;
    const std::string reference = dir.file("reference.db");
    write_all(reference, n, 10);
    const std::string a = dir.file("a.db"), b = dir.file("b.db"), merged = dir.file("m.db");
    auto info_a = study(n), info_b = study(n);
    info_a.shard = "1/2";
    info_b.shard = "2/2";
    {
        StudyStore sa(a, info_a, 7), sb(b, info_b, 7);
        for (std::uint64_t i = 0; i < n; ++i) (i % 2 ? sb : sa).add(fake_case(i));
    }
    merge_studies({a, b}, merged);
    expect_same_table(merged, reference);
    EXPECT_EQ(read_study_info(merged).shard, "");
    EXPECT_THROW(merge_studies({a, b}, merged), StudyStoreError);  // exists

    // Another study refused, naming it.
    const std::string c = dir.file("c.db");
    auto info_c = study(n);
    info_c.seed = 1;
    { StudyStore sc(c, info_c); }
    try {
        merge_studies({a, c}, dir.file("m2.db"));
        FAIL() << "accepted";
    } catch (const StudyStoreError& e) {
        EXPECT_NE(std::string(e.what()).find("another study"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("seed"), std::string::npos);
    }
    EXPECT_FALSE(fs::exists(dir.file("m2.db")));
    // A case in two shards refused.
    try {
        merge_studies({a, a}, dir.file("m3.db"));
        FAIL() << "accepted";
    } catch (const StudyStoreError& e) {
        EXPECT_NE(std::string(e.what()).find("case 0 is in another shard"), std::string::npos);
    }
    EXPECT_FALSE(fs::exists(dir.file("m3.db")));
}
