// paraload disperse as a command: the study does not depend on the thread
// count, a re-run completes it without changing it, another study on the
// same database is refused, and paraload report reads it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "paraload/study/case_runner.hpp"
#include "paraload/study/study_store.hpp"

using namespace paraload::study;
namespace fs = std::filesystem;

namespace {

const std::string example = std::string(PARALOAD_TEST_DATA) + "/../examples/sample_dispersion.toml";

int run_paraload(const std::string& arguments) {
    const std::string command = std::string(PARALOAD_EXECUTABLE) + " " + arguments;
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct Folder {
    fs::path path = fs::temp_directory_path() /
                    ("paraload_disperse_" + std::to_string(::getpid()) + "_" +
                     ::testing::UnitTest::GetInstance()->current_test_info()->name());
    Folder() {
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~Folder() { fs::remove_all(path); }
    std::string operator/(const std::string& f) const { return (path / f).string(); }
};

}  // namespace

TEST(DisperseCommand, TwoThreadsGiveTheOneThreadStudyRowForRow) {
    Folder dir;
    const std::string one = dir / "one.db", two = dir / "two.db";
    ASSERT_EQ(run_paraload("disperse " + example + " -n 40 --threads 1 -q -o " + one), 0);
    ASSERT_EQ(run_paraload("disperse " + example + " -n 40 --threads 2 -q -o " + two), 0);
    const auto a = read_cases(one), b = read_cases(two);
    ASSERT_EQ(a.size(), 40u);
    ASSERT_EQ(b.size(), 40u);
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].case_index, i);
        EXPECT_EQ(a[i].status, CaseStatus::ok) << a[i].message;
        EXPECT_TRUE(a[i].identical(b[i])) << "case " << i;
    }
    // The draws differ between cases, and so do the peak tensions.
    EXPECT_NE(a[0].inputs[0], a[1].inputs[0]);
    EXPECT_NE(a[0].outputs[0], a[1].outputs[0]);
    const StudyInfo info = read_study_info(one);
    EXPECT_EQ(info.outputs, case_output_names());
    EXPECT_EQ(info.seed, 1973u);  // the table's
    EXPECT_EQ(info.sampling, "lhs");

    // The same command again: nothing to do, the rows unchanged.
    ASSERT_EQ(run_paraload("disperse " + example + " -n 40 --threads 2 -q -o " + one), 0);
    const auto again = read_cases(one);
    ASSERT_EQ(again.size(), a.size());
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(again[i].identical(a[i]));
    // Another study on the same database: refused.
    EXPECT_EQ(run_paraload("disperse " + example + " -n 40 --seed 7 -q -o " + one + " 2>/dev/null"),
              2);
    EXPECT_EQ(run_paraload("disperse " + example + " -n 41 -q -o " + one + " 2>/dev/null"), 2);

    ASSERT_EQ(run_paraload("report " + one + " -q -o " + (dir / "report")), 0);
    EXPECT_TRUE(fs::exists(dir / "report/report.json"));
    EXPECT_TRUE(fs::exists(dir / "report/report.html"));
}

TEST(DisperseCommand, ACaseFileWithoutDispersionsIsRefused) {
    Folder dir;
    const std::string plain = std::string(PARALOAD_TEST_DATA) + "/../examples/sample_manual.toml";
    EXPECT_EQ(run_paraload("disperse " + plain + " -n 4 -q -o " + (dir / "s.db") + " 2>/dev/null"),
              1);
}

TEST(DisperseCommand, AKilledStudyIsCompletedByTheSameCommand) {
    Folder dir;
    const std::string whole = dir / "whole.db", killed = dir / "killed.db";
    const std::string args = " -n 600 --threads 2 -q -o ";
    ASSERT_EQ(run_paraload("disperse " + example + args + whole), 0);
    // Killed with SIGKILL once its first batch (256 rows) is committed, so
    // part way through whatever the build's speed (a sanitizer build runs a
    // case a hundred times slower): the second run must complete the study
    // to the same table.
    const std::string command =
        "exec " + std::string(PARALOAD_EXECUTABLE) + " disperse " + example + args + killed;
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    for (int i = 0; i < 60000 && committed_case_count(killed) == 0; ++i) usleep(5000);
    kill(child, SIGKILL);
    int status = 0;
    waitpid(child, &status, 0);
    const std::uint64_t before = committed_case_count(killed);
    EXPECT_GT(before, 0u);
    EXPECT_LT(before, 600u);
    ASSERT_EQ(run_paraload("disperse " + example + args + killed), 0);
    const auto a = read_cases(whole), b = read_cases(killed);
    ASSERT_EQ(a.size(), 600u);
    ASSERT_EQ(b.size(), 600u);
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(a[i].identical(b[i])) << "case " << i;
    RecordProperty("committed_before_rerun", static_cast<int>(before));
}
