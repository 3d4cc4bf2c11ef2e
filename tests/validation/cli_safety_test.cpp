// The paraload command keeps what it is given and what it makes: no output
// over an input or another output, whole files or none at their names (a
// full disk, two runs at once, a signal), plots checked before the run, a
// batch that survives a failed run, every warning on standard error, and
// the smaller things (no listing on standard output, case files told by
// content, `-`, refused tolerances). README, "Running" and "Exit codes".
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
const std::string kData = std::string(PARALOAD_TEST_DATA) + "/validation/data/";
const std::string kExamples = std::string(PARALOAD_TEST_DATA) + "/../examples/";

struct Outcome {
    int status;
    std::string err, out;
};

class CliSafety : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("paraload-safety-" + std::to_string(::getpid()) + "-" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    // `args` go through the shell (redirections allowed); `prefix` before
    // the command (environment, ulimit).
    Outcome run(const std::string& args, const std::string& prefix = "") {
        const std::string err = path("stderr.txt"), out = path("stdout.txt");
        const std::string cmd =
            prefix + std::string(PARALOAD_EXECUTABLE) + " " + args + " >" + out + " 2>" + err;
        const int raw = std::system(("cd " + dir_.string() + " && " + cmd).c_str());
        return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(err), slurp(out)};
    }
    static std::string slurp(const fs::path& p) {
        std::ifstream in(p, std::ios::binary);
        std::stringstream ss;
        ss << in.rdbuf();
        return ss.str();
    }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    // Every file of the folder whose name contains `part` (temporaries).
    std::vector<std::string> files_with(const std::string& part) const {
        std::vector<std::string> found;
        for (const auto& e : fs::directory_iterator(dir_))
            if (e.path().filename().string().find(part) != std::string::npos)
                found.push_back(e.path().filename().string());
        return found;
    }
    // The sample deck with card 156 (T0, DT1, DT2, DTP1, DTP2, TDTC, TTT) replaced.
    std::string sample_with_times(const std::string& name, const std::string& card156) {
        std::ifstream in(kData + "sample.deck");
        std::ofstream out(path(name));
        int n = 0;
        for (std::string line; std::getline(in, line);)
            out << (++n == 156 ? card156 : line) << '\n';
        return path(name);
    }
    fs::path dir_;
};

// --- Nothing over an input, no two outputs in one file -------------------

TEST_F(CliSafety, AnOutputThatIsTheInputIsRefusedWhateverItsSpelling) {
    fs::copy_file(kExamples + "sample.toml", path("case.toml"));
    const std::string original = slurp(path("case.toml"));
    fs::create_symlink(path("case.toml"), path("link.csv"));
    fs::create_hard_link(path("case.toml"), path("hard.json"));
    for (const std::string& option :
         {std::string("--csv case.toml"), std::string("--listing ./case.toml"),
          std::string("--summary ") + path("case.toml"), std::string("--csv link.csv"),
          std::string("--summary hard.json")}) {
        const Outcome o = run("run case.toml -q " + option);
        EXPECT_EQ(o.status, 2) << option << ": " << o.err;
        EXPECT_NE(o.err.find("is the input file"), std::string::npos) << option << ": " << o.err;
        EXPECT_EQ(slurp(path("case.toml")), original) << option;
    }
    // The case file's own [outputs] naming itself.
    std::ofstream(path("self.toml")) << original << "\n[outputs]\ncsv = \"self.toml\"\n";
    const std::string self = slurp(path("self.toml"));
    const Outcome o = run("run self.toml -q");
    EXPECT_EQ(o.status, 2) << o.err;
    EXPECT_NE(o.err.find("outputs.csv"), std::string::npos) << o.err;
    EXPECT_EQ(slurp(path("self.toml")), self);
}

TEST_F(CliSafety, ConvertRefusesToWriteOverItsDeck) {
    fs::copy_file(kData + "sample.deck", path("d.deck"));
    fs::create_hard_link(path("d.deck"), path("d.toml"));
    const std::string original = slurp(path("d.deck"));
    for (const char* out : {"d.deck", "./d.deck", "d.toml"}) {
        const Outcome o = run(std::string("convert d.deck -o ") + out);
        EXPECT_EQ(o.status, 2) << out << ": " << o.err;
        EXPECT_NE(o.err.find("refusing to overwrite"), std::string::npos) << o.err;
        EXPECT_EQ(slurp(path("d.deck")), original) << out;
    }
    EXPECT_EQ(run("convert d.deck -o fresh.toml").status, 0);
    EXPECT_NE(slurp(path("fresh.toml")).find("[forebody]"), std::string::npos);
}

TEST_F(CliSafety, TwoOutputsInOneFileAreRefusedBeforeTheRun) {
    fs::create_directories(path("sub"));
    for (const std::string& options :
         {std::string("--csv x --listing x"), std::string("--csv x --summary ./x"),
          std::string("--listing sub/y --summary sub/../sub/y")}) {
        const Outcome o = run("run " + kData + "sample.deck -q " + options);
        EXPECT_EQ(o.status, 2) << options << ": " << o.err;
        EXPECT_NE(o.err.find("are the same file"), std::string::npos) << o.err;
        EXPECT_FALSE(fs::exists(path("x"))) << options;
        EXPECT_TRUE(files_with("x.").empty()) << options;
        EXPECT_FALSE(fs::exists(path("sub/y")));
    }
}

// --- Whole files or none --------------------------------------------------

TEST_F(CliSafety, TwoRunsWritingOneCsvAtOnceLeaveOneWholeOutput) {
    // Two different runs (the sample deck, the hand-written manual case),
    // so that a mixture of the two cannot pass for either.
    const std::string a = "run " + kData + "sample.deck -q --csv ";
    const std::string b = "run " + kExamples + "sample_manual.toml -q --csv ";
    ASSERT_EQ(run(a + "a.csv").status, 0);
    ASSERT_EQ(run(b + "b.csv").status, 0);
    const std::string whole_a = slurp(path("a.csv")), whole_b = slurp(path("b.csv"));
    ASSERT_GT(whole_a.size(), 100000u);
    ASSERT_NE(whole_a, whole_b);
    const std::string exe = std::string(PARALOAD_EXECUTABLE) + " ";
    for (int i = 0; i < 10; ++i) {
        const std::string both = "cd " + dir_.string() + " && (" + exe + a + "same.csv & " + exe +
                                 b + "same.csv & wait)";
        ASSERT_EQ(std::system(both.c_str()), 0);
        const std::string now = slurp(path("same.csv"));
        ASSERT_TRUE(now == whole_a || now == whole_b)
            << "round " << i << ": " << now.size() << " bytes, neither run's whole output";
    }
    EXPECT_TRUE(files_with(".tmp").empty());
}

TEST_F(CliSafety, OutputsKeepTheirLinksAndUsualPermissions) {
    fs::create_directories(path("real"));
    fs::create_symlink(path("real/target.csv"), path("link.csv"));
    const Outcome o =
        run("run " + kData + "sample.deck -q --csv link.csv --summary /dev/null", "umask 022; ");
    ASSERT_EQ(o.status, 0) << o.err;
    EXPECT_TRUE(fs::is_symlink(path("link.csv")));  // written through, not replaced
    EXPECT_GT(fs::file_size(path("real/target.csv")), 100000u);
    // 0666 less the umask, as a plain open makes it (not mkstemp's 0600).
    const auto perms = fs::status(path("real/target.csv")).permissions();
    EXPECT_EQ(perms & fs::perms::all, fs::perms::owner_read | fs::perms::owner_write |
                                          fs::perms::group_read | fs::perms::others_read);
    EXPECT_TRUE(files_with(".tmp").empty());
    // A dangling link and the file it names are one output.
    fs::remove(path("real/target.csv"));
    const Outcome both =
        run("run " + kData + "sample.deck -q --csv link.csv --listing real/target.csv");
    EXPECT_EQ(both.status, 2) << both.err;
    EXPECT_NE(both.err.find("are the same file"), std::string::npos) << both.err;
}

TEST_F(CliSafety, AFullDeviceStopsTheRunWithTheOsReason) {
    if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
    const Outcome o = run("run " + kData + "sample.deck -q --csv /dev/full");
    EXPECT_EQ(o.status, 5) << o.err;
    EXPECT_NE(o.err.find("cannot write /dev/full: No space left on device"), std::string::npos)
        << o.err;
    EXPECT_EQ(o.err.find("internal error"), std::string::npos) << o.err;
}

TEST_F(CliSafety, AFullDiskStopsTheRunAndLeavesNothingAtTheNames) {
    // A 64 kB tmpfs, far less than the listing and CSV: root only.
    if (::geteuid() != 0) GTEST_SKIP() << "mounting a tmpfs needs root";
    fs::create_directories(path("disk"));
    if (std::system(
            ("mount -t tmpfs -o size=64k tmpfs " + path("disk") + " 2>/dev/null").c_str()) != 0)
        GTEST_SKIP() << "cannot mount a tmpfs here";
    struct Unmount {
        std::string dir;
        ~Unmount() { std::system(("umount " + dir).c_str()); }
    } unmount{path("disk")};
    std::ofstream(path("disk/s.csv")) << "an earlier run's output\n";
    const Outcome o =
        run("run " + kData +
            "sample.deck -q --csv disk/s.csv --listing disk/s.lst --summary disk/s.json");
    EXPECT_EQ(o.status, 5) << o.err;
    EXPECT_NE(o.err.find(": No space left on device"), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("cannot write disk/s."), std::string::npos) << o.err;
    EXPECT_TRUE(fs::is_empty(path("disk")));  // no file, no temporary, no partial
}

TEST_F(CliSafety, ConvertToAFullStandardOutputFails) {
    if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
    const std::string cmd = std::string(PARALOAD_EXECUTABLE) + " convert " + kData +
                            "sample.deck >/dev/full 2>" + path("err.txt");
    const int raw = std::system(cmd.c_str());
    EXPECT_EQ(WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, 5);
    EXPECT_NE(slurp(path("err.txt")).find("standard output: No space left on device"),
              std::string::npos)
        << slurp(path("err.txt"));
}

TEST_F(CliSafety, AWriteCutShortLeavesNothingAtTheName) {
    // The file size limit (SIGXFSZ ignored, as a full disk fails a write):
    // 20 blocks of 512 bytes, far less than the sample's CSV.
    std::ofstream(path("s.csv")) << "an earlier run's output\n";
    const Outcome o = run("run " + kData + "sample.deck -q --csv s.csv --listing s.lst",
                          "trap '' XFSZ; ulimit -f 20; ");
    EXPECT_EQ(o.status, 5) << o.err;
    EXPECT_NE(o.err.find("cannot write s."), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("File too large"), std::string::npos) << o.err;
    EXPECT_FALSE(fs::exists(path("s.csv")));
    EXPECT_FALSE(fs::exists(path("s.lst")));
    EXPECT_TRUE(files_with(".tmp").empty());
    EXPECT_TRUE(files_with(".partial").empty());
}

TEST_F(CliSafety, AnOutputErrorNamesThePathAndTheReason) {
    const Outcome o = run("run " + kData + "sample.deck -q --csv no/such/folder/s.csv");
    EXPECT_EQ(o.status, 5) << o.err;
    EXPECT_NE(o.err.find("cannot write no/such/folder/s.csv: No such file or directory"),
              std::string::npos)
        << o.err;
    EXPECT_EQ(o.err.find("internal error"), std::string::npos) << o.err;
    EXPECT_EQ(o.err.find("peak riser tension"), std::string::npos) << "it ran: " << o.err;
}

// A long run (dopri5 held to 1 us steps: hours) stopped by a signal.
class Interrupt : public CliSafety {
  protected:
    // Starts the run, waits until its standard error holds `ready` (or for
    // `delay`), sends `signal`; returns the exit status.
    int interrupt(int signal, const std::string& ready, std::chrono::milliseconds delay) {
        const pid_t pid = ::fork();
        if (pid == 0) {
            if (::chdir(dir_.c_str()) != 0) ::_exit(126);
            const int err = ::open("stderr.txt", O_WRONLY | O_CREAT | O_TRUNC, 0644);
            ::dup2(err, 2);
            const std::string input = kExamples + "sample_manual.toml";
            ::execl(PARALOAD_EXECUTABLE, PARALOAD_EXECUTABLE, "run", input.c_str(), "-q",
                    "--max-step", "1e-6", "--csv", "s.csv", "--listing", "s.lst", "--summary",
                    "s.json", static_cast<char*>(nullptr));
            ::_exit(127);
        }
        const auto start = std::chrono::steady_clock::now();
        while (std::chrono::steady_clock::now() - start < std::chrono::seconds(60)) {
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
            if (ready.empty() ? std::chrono::steady_clock::now() - start >= delay
                              : slurp(path("stderr.txt")).find(ready) != std::string::npos)
                break;
        }
        ::kill(pid, signal);
        int raw = 0;
        for (int i = 0; i < 300; ++i) {  // 30 s for it to stop
            if (::waitpid(pid, &raw, WNOHANG) == pid)
                return WIFEXITED(raw) ? WEXITSTATUS(raw) : -WTERMSIG(raw);
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
        }
        ::kill(pid, SIGKILL);
        ::waitpid(pid, &raw, 0);
        ADD_FAILURE() << "the run did not stop within 30 s of the signal";
        return -1;
    }
};

TEST_F(Interrupt, SigintStopsTheRunSaysWhereAndKeepsThePartialFiles) {
    const int status = interrupt(SIGINT, "", std::chrono::milliseconds(1500));
    const std::string err = slurp(path("stderr.txt"));
    EXPECT_EQ(status, 130) << err;
    EXPECT_NE(err.find("interrupted by SIGINT at T = "), std::string::npos) << err;
    for (const char* f : {"s.csv", "s.lst", "s.json"}) {
        EXPECT_FALSE(fs::exists(path(f))) << f;
        EXPECT_TRUE(fs::exists(path(std::string(f) + ".partial"))) << f;
    }
    const std::string csv = slurp(path("s.csv.partial"));
    EXPECT_EQ(csv.rfind("RUN,", 0), 0u);
    EXPECT_TRUE(files_with(".tmp").empty());
    // The listing, streamed, holds a block for each CSV row computed (one
    // E10.4 field, the DENSITY, in each block), then the stop's warning.
    const std::string listing = slurp(path("s.lst.partial"));
    const std::regex density("[0-9]\\.[0-9]{4}E[ +-][0-9]{2}");
    const auto blocks = std::distance(std::sregex_iterator(listing.begin(), listing.end(), density),
                                      std::sregex_iterator());
    const auto rows = std::count(csv.begin(), csv.end(), '\n') - 1;
    EXPECT_GE(blocks, 1);
    EXPECT_EQ(blocks, rows);
    EXPECT_NE(listing.find("  WARNING: the run was stopped by request at T = "), std::string::npos);
}

TEST_F(Interrupt, ProgressWithoutATerminalThenSigterm) {
    // Standard error is a file: a progress line every few seconds.
    const int status = interrupt(SIGTERM, "run 1: T = ", {});
    const std::string err = slurp(path("stderr.txt"));
    EXPECT_EQ(status, 143) << err;
    EXPECT_NE(err.find("run 1: T = "), std::string::npos) << err;
    EXPECT_NE(err.find(" / 14.0 s\n"), std::string::npos) << err;
    EXPECT_EQ(err.find('\r'), std::string::npos);
    EXPECT_NE(err.find("interrupted by SIGTERM"), std::string::npos) << err;
    EXPECT_TRUE(fs::exists(path("s.lst.partial")));
}

// --- Plots checked before the run, and costing nothing after it -----------

TEST_F(CliSafety, PlotsIntoARegularFileAreRefusedBeforeTheRun) {
    std::ofstream(path("plots")) << "not a folder\n";
    const Outcome o = run("run " + kData + "sample.deck -q --csv s.csv --plots plots");
    EXPECT_EQ(o.status, 5) << o.err;
    EXPECT_NE(
        o.err.find("cannot write the plots into plots (--plots): it exists and is not a folder"),
        std::string::npos)
        << o.err;
    EXPECT_TRUE(files_with("s.csv").empty());
}

TEST_F(CliSafety, PlotsWithoutGnuplotAreRefusedBeforeTheRun) {
    fs::create_directories(path("empty_bin"));
    const Outcome o = run("run " + kData + "sample.deck -q --csv s.csv --plots plots",
                          "PATH=" + path("empty_bin") + " ");
    EXPECT_EQ(o.status, 5) << o.err;
    EXPECT_NE(o.err.find("gnuplot"), std::string::npos) << o.err;
    EXPECT_TRUE(files_with("s.csv").empty());
}

TEST_F(CliSafety, PlotsIntoAnUnwritableFolderAreRefusedBeforeTheRun) {
    fs::create_directories(path("locked"));
    std::string unmount;
    if (::geteuid() == 0) {
        // Root writes through permissions: a read-only file system instead.
        if (std::system(("mount -t tmpfs -o ro,size=64k tmpfs " + path("locked") + " 2>/dev/null")
                            .c_str()) != 0)
            GTEST_SKIP() << "cannot mount a read-only tmpfs here";
        unmount = "umount " + path("locked");
    } else {
        fs::permissions(path("locked"), fs::perms::owner_read | fs::perms::owner_exec);
    }
    for (const char* plots : {"locked", "locked/plots"}) {
        const Outcome o =
            run("run " + kData + "sample.deck -q --csv s.csv --plots " + std::string(plots));
        EXPECT_EQ(o.status, 5) << plots << ": " << o.err;
        EXPECT_NE(o.err.find("cannot write the plots into " + std::string(plots)),
                  std::string::npos)
            << o.err;
        EXPECT_TRUE(files_with("s.csv").empty()) << plots;
    }
    if (!unmount.empty()) {
        EXPECT_EQ(std::system(unmount.c_str()), 0);
    }
    fs::permissions(path("locked"), fs::perms::owner_all);
}

TEST_F(CliSafety, AFailingGnuplotCostsNoOtherOutput) {
    fs::create_directories(path("bin"));
    std::ofstream(path("bin/gnuplot"))
        << "#!/bin/sh\necho 'gnuplot: broken on purpose' >&2\nexit 1\n";
    fs::permissions(path("bin/gnuplot"), fs::perms::owner_all);
    ASSERT_EQ(run("run " + kData + "sample.deck -q --csv ref.csv").status, 0);
    const Outcome o = run("run " + kData + "sample.deck -q --csv s.csv --listing s.lst --plots p",
                          "PATH=" + path("bin") + ":/usr/bin:/bin ");
    EXPECT_EQ(o.status, 5) << o.err;
    EXPECT_NE(o.err.find("broken on purpose"), std::string::npos) << o.err;
    EXPECT_EQ(slurp(path("s.csv")), slurp(path("ref.csv")));
    EXPECT_NE(slurp(path("s.lst")).find("RUN ENDED BY CONSTRAINT"), std::string::npos);
}

// --- A batch survives a failed run ----------------------------------------

TEST_F(CliSafety, AFailedRunOfABatchDoesNotStopTheOthers) {
    // The sample deck's case part three times, the second at DT = 0.5 s
    // (unstable: a numerical failure within a few steps).
    std::ifstream in(kData + "sample.deck");
    std::vector<std::string> cards;
    for (std::string l; std::getline(in, l);) cards.push_back(l);
    ASSERT_EQ(cards.size(), 161u);
    std::ofstream out(path("three.deck"));
    for (std::size_t i = 0; i < 160; ++i) out << cards[i] << '\n';
    for (int run = 2; run <= 3; ++run)
        for (std::size_t i = 149; i < 160; ++i)
            out << (i == 155 && run == 2
                        ? "        0.       0.5       0.5        2.        2.       14.       14."
                        : cards[i])
                << '\n';
    out << cards[160] << '\n';
    out.close();
    const Outcome o = run("run three.deck -q --csv s.csv --summary s.json");
    EXPECT_EQ(o.status, 3) << o.err;
    EXPECT_NE(o.err.find("run 2: numerical failure at T = "), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("1 of 3 runs failed"), std::string::npos) << o.err;
    ASSERT_TRUE(fs::exists(path("s.csv"))) << o.err;
    EXPECT_FALSE(fs::exists(path("s.csv.partial")));
    std::ifstream csv(path("s.csv"));
    std::string line;
    std::getline(csv, line);
    int rows[4] = {0, 0, 0, 0};
    while (std::getline(csv, line)) ++rows[std::stoi(line.substr(0, line.find(',')))];
    EXPECT_EQ(rows[1], 282);
    EXPECT_EQ(rows[3], 282);  // the run after the failed one, whole
    EXPECT_GT(rows[2], 0);
    const std::string json = slurp(path("s.json"));
    EXPECT_NE(json.find("\"numerical_failure\""), std::string::npos);
}

// --- Warnings on standard error; unreliable results ------------------------

TEST_F(CliSafety, EveryKindOfWarningIsOnStandardErrorOnceWithItsCount) {
    const Outcome o = run("run " + kExamples + "gusty_reefed.toml -q --csv s.csv");
    EXPECT_EQ(o.status, 0) << o.err;
    const std::string first = "run 1: warning at T = ";
    ASSERT_NE(o.err.find(first), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("[bridle-not-converged, "), std::string::npos) << o.err;
    EXPECT_NE(o.err.find(" times]"), std::string::npos) << o.err;
    // Each kind once.
    const std::string kind = "[bridle-not-converged,";
    EXPECT_EQ(o.err.find(kind, o.err.find(kind) + 1), std::string::npos) << o.err;
}

TEST_F(CliSafety, ARunEndingUnderAnUnreliableWarningHasItsOwnStatus) {
    // RK4 at DT = 0.3 s, unstable for the riser from the first step, under
    // --rk4-stability warn, ended by TTT = 0.3 s (two steps) before the state
    // overflows. (A step longer than the run is refused as input.)
    const std::string deck = sample_with_times(
        "unstable.deck", "        0.       0.3       0.3        1.        1.       0.3       0.3");
    const Outcome o = run("run " + deck + " -q --rk4-stability warn --csv s.csv");
    EXPECT_EQ(o.status, 6) << o.err;
    EXPECT_NE(o.err.find("[rk4-unstable]; the results after it are not reliable"),
              std::string::npos)
        << o.err;
    EXPECT_TRUE(fs::exists(path("s.csv")));  // written, but the status says what it is worth
    EXPECT_EQ(run("run " + kData + "sample.deck -q --csv t.csv").status, 0);
}

// --- Smaller things -------------------------------------------------------

TEST_F(CliSafety, TheListingIsWrittenOnlyWhenAsked) {
    Outcome o = run("run " + kData + "sample.deck -q --csv s.csv");
    EXPECT_EQ(o.status, 0) << o.err;
    EXPECT_TRUE(o.out.empty()) << o.out.size() << " bytes on standard output";
    o = run("run " + kData + "sample.deck -q --listing s.lst");
    EXPECT_EQ(o.status, 0) << o.err;
    EXPECT_TRUE(o.out.empty());
    EXPECT_NE(slurp(path("s.lst")).find("RUN ENDED BY CONSTRAINT"), std::string::npos);
}

TEST_F(CliSafety, ACaseFileIsToldByItsContentAndDashIsStandardInput) {
    ASSERT_EQ(run("run " + kExamples + "sample.toml -q --csv ref.csv").status, 0);
    const std::string ref = slurp(path("ref.csv"));
    ASSERT_FALSE(ref.empty());
    for (const char* name : {"case.TOML", "case.txt", "case"}) {
        fs::copy_file(kExamples + "sample.toml", path(name));
        const Outcome o = run(std::string("run ") + name + " -q --csv s.csv");
        EXPECT_EQ(o.status, 0) << name << ": " << o.err;
        EXPECT_EQ(slurp(path("s.csv")), ref) << name;
    }
    Outcome o = run("run /dev/stdin -q --csv s.csv < case.txt");
    EXPECT_EQ(o.status, 0) << o.err;
    EXPECT_EQ(slurp(path("s.csv")), ref);
    o = run("run - -q --csv s.csv < case.txt");
    EXPECT_EQ(o.status, 0) << o.err;
    EXPECT_EQ(slurp(path("s.csv")), ref);
    // A deck from standard input, and from a name without .deck.
    ASSERT_EQ(run("run " + kData + "sample.deck -q --csv deck.csv").status, 0);
    o = run("run - -q --csv s.csv", "cat " + kData + "sample.deck | ");
    EXPECT_EQ(o.status, 0) << o.err;
    EXPECT_EQ(slurp(path("s.csv")), slurp(path("deck.csv")));
    fs::copy_file(kData + "sample.deck", path("deck.txt"));
    o = run("run deck.txt -q --csv s.csv");
    EXPECT_EQ(o.status, 0) << o.err;
    EXPECT_EQ(slurp(path("s.csv")), slurp(path("deck.csv")));
    // A case file's error from standard input names it.
    std::ofstream(path("bad.txt")) << "[forebody]\nmas = 1\n";
    o = run("run - < bad.txt");
    EXPECT_EQ(o.status, 1);
    EXPECT_NE(o.err.find("standard input:line 2: forebody.mas"), std::string::npos) << o.err;
}

TEST_F(CliSafety, ToleranceOptionsMustBePositiveAndFinite) {
    for (const char* option : {"--rtol nan", "--rtol 0", "--atol inf", "--atol -1e-6",
                               "--max-step nan", "--rtol 1e-6x"}) {
        const Outcome o = run("run " + kExamples + "sample_manual.toml -q " + option);
        EXPECT_EQ(o.status, 2) << option << ": " << o.err;
        EXPECT_NE(o.err.find("expected a positive, finite number"), std::string::npos)
            << option << ": " << o.err;
        EXPECT_LT(o.err.size(), 300u) << option << ": " << o.err;  // no 300-digit range
    }
    EXPECT_EQ(run("run " + kExamples + "sample_manual.toml -q --rtol 1e-5 --atol 1e-5").status, 0);
}

// --- The evaluation budget, overridable ------------------------------------

TEST_F(CliSafety, TheEvaluationBudgetIsSetOnTheCommandLineAndInTheCaseFile) {
    // The sample takes ~2 500 evaluations: a budget of 1 000 stops it as a
    // numerical failure naming the cause; the default lets it finish.
    Outcome o = run("run " + kData + "sample.deck -q --max-evaluations 1000 --csv s.csv");
    EXPECT_EQ(o.status, 3) << o.err;
    EXPECT_NE(o.err.find("evaluation"), std::string::npos) << o.err;
    EXPECT_TRUE(fs::exists(path("s.csv.partial")));
    EXPECT_EQ(run("run " + kData + "sample.deck -q --csv t.csv").status, 0);
    // The case file's [integration] max_evaluations, and the command line over it.
    const auto with_budget = [&](const std::string& name, const std::string& value) {
        std::string text = slurp(kExamples + "sample_manual.toml");
        const std::string table = "\n[integration]";
        text.insert(text.find('\n', text.find(table) + 1) + 1, "max_evaluations = " + value + "\n");
        std::ofstream(path(name)) << text;
    };
    with_budget("budget.toml", "500");
    o = run("run budget.toml -q");
    EXPECT_EQ(o.status, 3) << o.err;
    EXPECT_NE(o.err.find("evaluation"), std::string::npos) << o.err;
    EXPECT_EQ(run("run budget.toml -q --max-evaluations 100000000").status, 0);
    // Not a whole number > 0: refused with the key named.
    with_budget("bad_budget.toml", "-5");
    o = run("run bad_budget.toml -q");
    EXPECT_EQ(o.status, 1) << o.err;
    EXPECT_NE(o.err.find("integration.max_evaluations"), std::string::npos) << o.err;
    EXPECT_NE(run("run " + kData + "sample.deck -q --max-evaluations 0").status, 0);
}

}  // namespace
