// A title from a case file's header, a deck's HEADER card or a CSV's file
// name never runs a command: paraload run --plots and paraload plot draw the
// figures with the text as text, and re-running the saved scripts with gnuplot
// runs nothing either. Each injected command would create a file pwned_* (in
// gnuplot's working directory, the plot directory, or in the test's).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
const fs::path kData = fs::path(PARALOAD_TEST_DATA) / "validation" / "data";
const fs::path kExamples = fs::path(PARALOAD_TEST_DATA) / ".." / "examples";

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// Runs `args` in `cwd` without a shell; standard output and error go to
// files in `cwd`. Returns the exit status (-1 if it could not run).
int spawn(const fs::path& cwd, std::vector<std::string> args) {
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
    posix_spawn_file_actions_addopen(&actions, 1, "stdout.txt", O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, 2, "stderr.txt", O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    const int error = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (error != 0) return -1;
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class PlotInjection : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("paraload-inject-" + std::to_string(::getpid()) + "-" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override {
        if (!HasFailure()) fs::remove_all(dir_);
    }

    int paraload(std::vector<std::string> args) {
        args.insert(args.begin(), PARALOAD_EXECUTABLE);
        const int status = spawn(dir_, std::move(args));
        err_ = slurp(dir_ / "stderr.txt");
        return status;
    }

    // Every pwned_* file under the test's directory.
    std::vector<std::string> markers() const {
        std::vector<std::string> found;
        for (const auto& e : fs::recursive_directory_iterator(dir_))
            if (e.path().filename().string().find("pwned_") != std::string::npos &&
                e.path().extension() != ".csv")
                found.push_back(e.path().string());
        return found;
    }

    // The figures exist; the saved scripts re-run cleanly and run nothing.
    void expect_plots_and_no_command(const fs::path& plots) {
        for (const char* f : {"run1_figure10.svg", "run1_figure10a.png", "run1_tension.svg"})
            EXPECT_TRUE(fs::exists(plots / f)) << f;
        EXPECT_EQ(markers(), std::vector<std::string>{}) << "while drawing";
        for (const char* gp : {"run1_figure10.gp", "run1_figure10a.gp", "run1_tension.gp"})
            EXPECT_EQ(spawn(plots, {"gnuplot", gp}), 0)
                << gp << ": " << slurp(plots / "stderr.txt");
        EXPECT_EQ(markers(), std::vector<std::string>{}) << "re-running the saved scripts";
    }

    fs::path dir_;
    std::string err_;
};

// The case file's header: backquotes, both quotes, backslashes, system().
TEST_F(PlotInjection, CaseFileHeader) {
    std::string text = slurp(kExamples / "sample.toml");
    const std::size_t at = text.find("\nheader = ");
    ASSERT_NE(at, std::string::npos);
    const std::size_t end = text.find('\n', at + 1);
    text.replace(at + 1, end - at - 1,
                 "header = \"A `touch pwned_case_bq` B \\\" . system(\\\"touch pwned_case_dq\\\") "
                 ". \\\" C ' . system('touch pwned_case_sq') . ' D \\\\' . "
                 "system(\\\"touch pwned_case_bs\\\") . ' $(touch pwned_case_sh) @x {/Symbol a}\"");
    std::ofstream(dir_ / "case.toml") << text;
    ASSERT_EQ(
        paraload({"run", "case.toml", "--quiet", "--listing", "case.lst", "--plots", "plots"}), 0)
        << err_;
    expect_plots_and_no_command(dir_ / "plots");
    EXPECT_NE(slurp(dir_ / "plots" / "run1_figure10.svg").find("A `touch pwned_case_bq` B"),
              std::string::npos);
}

// Line breaks in the header (TOML "\n"): a newline would end a gnuplot
// command, so that the next line ran as one (`!cmd` runs a shell command).
// Either the case is refused as input or the header is drawn as text.
TEST_F(PlotInjection, CaseFileHeaderWithLineBreaks) {
    std::string text = slurp(kExamples / "sample.toml");
    const std::size_t at = text.find("\nheader = ");
    ASSERT_NE(at, std::string::npos);
    const std::size_t end = text.find('\n', at + 1);
    text.replace(at + 1, end - at - 1,
                 "header = \"first\\n!touch pwned_nl_shell\\nprint system(\\\"touch "
                 "pwned_nl_system\\\")\\r\\n\\\\\\n!touch pwned_nl_continued\"");
    std::ofstream(dir_ / "case.toml") << text;
    const int status =
        paraload({"run", "case.toml", "--quiet", "--listing", "case.lst", "--plots", "plots"});
    if (status != 0) {
        EXPECT_EQ(status, 1) << err_;
        EXPECT_FALSE(fs::exists(dir_ / "plots" / "run1_figure10.gp"));
        EXPECT_EQ(markers(), std::vector<std::string>{});
        return;
    }
    expect_plots_and_no_command(dir_ / "plots");
}

// The deck's HEADER card (columns 1-80).
TEST_F(PlotInjection, DeckHeaderCard) {
    std::istringstream in(slurp(kData / "sample.deck"));
    std::string deck, line;
    bool replaced = false;
    while (std::getline(in, line)) {
        if (line.rfind("MAIN PAR. DEPLOY", 0) == 0) {
            line = "`touch pwned_deck_bq`\" . system(\"touch pwned_deck_dq\") . \"'\\' @x";
            replaced = true;
        }
        deck += line + "\n";
    }
    ASSERT_TRUE(replaced);
    std::ofstream(dir_ / "hostile.deck") << deck;
    ASSERT_EQ(
        paraload({"run", "hostile.deck", "--quiet", "--listing", "deck.lst", "--plots", "plots"}),
        0)
        << err_;
    expect_plots_and_no_command(dir_ / "plots");
}

// A CSV's file name is the title of paraload plot's figures.
TEST_F(PlotInjection, CsvFileName) {
    ASSERT_EQ(paraload({"run", (kData / "sample.deck").string(), "--quiet", "--listing", "s.lst",
                        "--csv", "s.csv"}),
              0)
        << err_;
    const std::string name =
        "r`touch pwned_name_bq`\" . system(\"touch pwned_name_dq\") . \"'$(touch pwned_name_sh)"
        "\\' . system('touch pwned_name_sq') . '.csv";
    fs::rename(dir_ / "s.csv", dir_ / name);
    ASSERT_EQ(paraload({"plot", name, "-o", "plots"}), 0) << err_;
    expect_plots_and_no_command(dir_ / "plots");
    EXPECT_NE(slurp(dir_ / "plots" / "run1_figure10.svg").find("r`touch pwned_name_bq`"),
              std::string::npos);
}

}  // namespace
