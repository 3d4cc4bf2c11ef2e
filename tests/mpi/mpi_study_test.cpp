// paraload disperse under mpirun (built with PARALOAD_MPI): two ranks give
// the one-thread study row for row and bit for bit, a re-run completes a
// study killed on two ranks, or with scattered missing cases, to the same
// table, and what is refused is refused once, with a non-zero status, on
// every rank.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "paraload/study/study_store.hpp"
#include "study_temp_dir.hpp"
#include "text_file.hpp"

using namespace paraload::study;
namespace fs = std::filesystem;

namespace {

using paraload::test::read_text;

const std::string example = std::string(PARALOAD_TEST_DATA) + "/../examples/sample_dispersion.toml";

// As root (CI) OpenMPI wants to be told; --oversubscribe: more ranks than
// cores is allowed.
const std::string mpirun =
    std::string(PARALOAD_MPIEXEC) + " --oversubscribe --allow-run-as-root -n ";

int run(const std::string& command) {
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

const std::string paraload_command = PARALOAD_EXECUTABLE;

struct TempDir : StudyTempDir {
    TempDir() : StudyTempDir("paraload_mpi") {}
};

void expect_identical(const std::string& a_path, const std::string& b_path, std::size_t n) {
    const auto a = read_cases(a_path), b = read_cases(b_path);
    ASSERT_EQ(a.size(), n);
    ASSERT_EQ(b.size(), n);
    for (std::size_t i = 0; i < n; ++i) {
        EXPECT_EQ(a[i].case_index, i);
        EXPECT_TRUE(a[i].identical(b[i])) << "case " << i;
    }
}

void execute(const std::string& path, const std::string& sql) {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    char* error = nullptr;
    const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error);
    const std::string message = error ? error : "";
    sqlite3_free(error);
    sqlite3_close(db);
    ASSERT_EQ(rc, SQLITE_OK) << message;
}

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

}  // namespace

TEST(MpiStudy, TwoRanksGiveTheOneThreadStudyBitForBit) {
    TempDir dir;
    const std::string threads = dir.file("threads.db"), ranks = dir.file("ranks.db");
    const std::string args = " disperse " + example + " -n 40 -q -o ";
    ASSERT_EQ(run(paraload_command + args + threads + " --threads 1"), 0);
    ASSERT_EQ(run(mpirun + "2 " + paraload_command + args + ranks), 0);
    expect_identical(threads, ranks, 40);
    EXPECT_EQ(read_study_info(ranks).difference(read_study_info(threads)), "");
    // Some cases differ from others: a table of one repeated row would pass.
    const auto rows = read_cases(ranks);
    EXPECT_NE(rows[0].outputs[0], rows[1].outputs[0]);
}

TEST(MpiStudy, ARerunCompletesAStudyMissingScatteredCases) {
    TempDir dir;
    const std::string whole = dir.file("whole.db"), partial = dir.file("partial.db");
    const std::string args = " disperse " + example + " -n 30 -q -o ";
    ASSERT_EQ(run(paraload_command + args + whole), 0);
    ASSERT_EQ(run(paraload_command + args + partial), 0);
    // As a study killed on several ranks would be left, only worse: holes
    // all through the table.
    execute(partial, "DELETE FROM cases WHERE case_index % 3 = 1 OR case_index > 24");
    ASSERT_EQ(read_cases(partial).size(), 17u);  // of 0-24, not 1, 4, ..., 22
    ASSERT_EQ(run(mpirun + "3 " + paraload_command + args + partial), 0);
    expect_identical(whole, partial, 30);
}

TEST(MpiStudy, AStudyKilledOnTwoRanksIsCompletedToTheSameTable) {
    TempDir dir;
    const std::string whole = dir.file("whole.db"), killed = dir.file("killed.db");
    const std::string args = " disperse " + example + " -n 2000 -q -o ";
    ASSERT_EQ(run(paraload_command + args + whole + " --threads 1"), 0);
    // One rank killed with SIGKILL once the first batch is committed
    // (mpirun then ends the other): the re-run must complete the study.
    const std::string command =
        "exec " + mpirun + "2 " + paraload_command + args + killed + " >/dev/null 2>&1";
    const pid_t launcher = fork();
    ASSERT_GE(launcher, 0);
    if (launcher == 0) {
        execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    for (int i = 0; i < 6000 && committed_case_count(killed) == 0; ++i) usleep(5000);
    const std::string id = std::to_string(launcher);
    std::ifstream children("/proc/" + id + "/task/" + id + "/children");
    pid_t rank = 0;
    if (children >> rank) kill(rank, SIGKILL);
    int status = 0;
    waitpid(launcher, &status, 0);
    const std::uint64_t before = committed_case_count(killed);
    EXPECT_GT(before, 0u);
    ASSERT_EQ(run(mpirun + "2 " + paraload_command + args + killed), 0);
    expect_identical(whole, killed, 2000);
    RecordProperty("committed_before_rerun", static_cast<int>(before));
}

TEST(MpiStudy, OneRankIsTheThreadedRun) {
    TempDir dir;
    const std::string threads = dir.file("threads.db"), one = dir.file("one.db");
    const std::string args = " disperse " + example + " -n 8 -q -o ";
    ASSERT_EQ(run(paraload_command + args + threads + " --threads 2"), 0);
    ASSERT_EQ(run(mpirun + "1 " + paraload_command + args + one + " --threads 2"), 0);
    expect_identical(threads, one, 8);
}

TEST(MpiStudy, AnotherStudyOnTheDatabaseIsRefusedOnce) {
    TempDir dir;
    const std::string db = dir.file("s.db"), err = dir.file("err.txt");
    const std::string args = " disperse " + example + " -n 6 -q -o " + db;
    ASSERT_EQ(run(mpirun + "2 " + paraload_command + args), 0);
    EXPECT_EQ(run(mpirun + "2 " + paraload_command + args + " --seed 7 2>" + err), 2);
    const std::string text = read_text(err);
    EXPECT_EQ(count(text, "holds another study (seed"), 1u) << text;
    EXPECT_EQ(read_cases(db).size(), 6u);
}

TEST(MpiStudy, ThreadsOnSeveralRanksAreRefusedWithTheAlternative) {
    TempDir dir;
    const std::string err = dir.file("err.txt");
    EXPECT_EQ(run(mpirun + "2 " + paraload_command + " disperse " + example +
                  " -n 6 -q --threads 2 -o " + dir.file("s.db") + " 2>" + err),
              2);
    const std::string text = read_text(err);
    EXPECT_EQ(count(text, "start more ranks instead (mpirun -n 4)"), 1u) << text;
    EXPECT_FALSE(fs::exists(dir.file("s.db")));
}
