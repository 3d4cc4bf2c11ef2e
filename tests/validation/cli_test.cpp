// The paraload command end to end: exit codes, what is written and what is
// not, on the sample deck, a refused deck and a run that diverges.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
const std::string kData = std::string(PARALOAD_TEST_DATA) + "/validation/data/";
const std::string kBadDecks = std::string(PARALOAD_TEST_DATA) + "/bad_decks/";

struct Outcome {
    int status;
    std::string err;
};

class Cli : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("paraload-cli-" + std::to_string(::getpid()) + "-" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    Outcome run(const std::string& args) {
        const std::string err = (dir_ / "stderr.txt").string();
        const std::string cmd = std::string(PARALOAD_EXECUTABLE) + " " + args + " >" +
                                (dir_ / "stdout.txt").string() + " 2>" + err;
        const int raw = std::system(cmd.c_str());
        return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(err)};
    }
    static std::string slurp(const fs::path& p) {
        std::ifstream in(p);
        std::stringstream ss;
        ss << in.rdbuf();
        return ss.str();
    }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    fs::path dir_;
};

TEST_F(Cli, SampleDeckWritesListingAndCsv) {
    const Outcome o =
        run("run " + kData + "sample.deck --csv " + path("s.csv") + " --listing " + path("s.lst"));
    ASSERT_EQ(o.status, 0) << o.err;
    EXPECT_NE(o.err.find("peak riser tension"), std::string::npos) << o.err;
    std::ifstream csv(path("s.csv")), ref(kData + "manual_sample_rows.csv");
    std::string header, ref_header;
    std::getline(csv, header);
    std::getline(ref, ref_header);
    if (!ref_header.empty() && ref_header.back() == '\r') ref_header.pop_back();
    // The manual's names, each with its unit: "RUN,T [s],X [m],...".
    std::string names = header;
    for (std::size_t at; (at = names.find(" [")) != std::string::npos;)
        names.erase(at, names.find(']', at) - at + 1);
    EXPECT_EQ(names, "RUN," + ref_header);
    EXPECT_NE(header.find(",TENS [N],"), std::string::npos) << header;
    int rows = 0;
    for (std::string line; std::getline(csv, line);) {
        EXPECT_EQ(line.rfind("1,", 0), 0u);
        ++rows;
    }
    EXPECT_EQ(rows, 282);  // blocks at 0, 0.05, ..., 14.0 and the final block
    const std::string listing = slurp(path("s.lst"));
    EXPECT_NE(listing.find("RUN ENDED BY CONSTRAINT"), std::string::npos);
    EXPECT_NE(listing.find("INITIAL VALUES, ENGINEERING UNITS ARE METRIC"), std::string::npos);
    EXPECT_FALSE(fs::exists(path("s.csv.tmp")));
}

TEST_F(Cli, RefusedDeckWritesNothing) {
    const Outcome o = run("run " + kBadDecks + "letter_in_field.deck --csv " + path("s.csv") +
                          " --listing " + path("s.lst"));
    EXPECT_EQ(o.status, 1);
    EXPECT_NE(o.err.find("letter_in_field.deck:card 156:field DT1: expected a number"),
              std::string::npos)
        << o.err;
    EXPECT_FALSE(fs::exists(path("s.csv")));
    EXPECT_FALSE(fs::exists(path("s.lst")));
    EXPECT_FALSE(fs::exists(path("s.csv.tmp")));
    EXPECT_TRUE(slurp(dir_ / "stdout.txt").empty());
}

TEST_F(Cli, DivergingRunStopsAndLeavesPartialFiles) {
    // The sample with DT = 0.5 s: the riser's spring-mass period is about
    // 0.4 s (K = 5.6e5 N/m, reduced mass 2300 kg), so RK4 goes unstable
    // within a few steps.
    std::ofstream(path("s.csv")) << "stale output of an earlier run\n";
    const Outcome o = run("run " + kData + "sample_dt_0.5.deck --csv " + path("s.csv") +
                          " --listing " + path("s.lst"));
    EXPECT_EQ(o.status, 3);
    EXPECT_NE(o.err.find("numerical failure at T = "), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("last finite state"), std::string::npos) << o.err;
    EXPECT_FALSE(fs::exists(path("s.csv")));
    EXPECT_TRUE(fs::exists(path("s.csv.partial")));
    EXPECT_NE(slurp(path("s.lst.partial")).find("FATAL: numerical failure"), std::string::npos);
    // The listing is written only when asked for.
    EXPECT_TRUE(slurp(dir_ / "stdout.txt").empty());
}

TEST_F(Cli, TwoRunsAreNumbered) {
    // The sample's case part twice, the second from 5000 m.
    std::ifstream in(kData + "sample.deck");
    std::vector<std::string> cards;
    for (std::string l; std::getline(in, l);) cards.push_back(l);
    ASSERT_EQ(cards.size(), 161u);
    std::ofstream out(path("two.deck"));
    for (std::size_t i = 0; i < 160; ++i) out << cards[i] << '\n';
    std::string first = cards[149];
    first.replace(10, 10, "     5000.");
    out << first << '\n';
    for (std::size_t i = 150; i < 161; ++i) out << cards[i] << '\n';
    out.close();
    const Outcome o =
        run("run " + path("two.deck") + " --csv " + path("s.csv") + " --listing " + path("s.lst"));
    ASSERT_EQ(o.status, 0) << o.err;
    std::ifstream csv(path("s.csv"));
    std::string line;
    std::getline(csv, line);
    int run1 = 0, run2 = 0;
    while (std::getline(csv, line)) (line.rfind("1,", 0) == 0 ? run1 : run2)++;
    EXPECT_GT(run1, 0);
    EXPECT_GT(run2, 0);
    EXPECT_NE(o.err.find("run 2:"), std::string::npos);
}

TEST_F(Cli, UsageErrors) {
    EXPECT_EQ(run("").status, 2);
    EXPECT_EQ(run("run --no-such-option").status, 2);
    EXPECT_EQ(run("run " + path("missing.deck")).status, 2);
    EXPECT_EQ(run("run " + kData + "sample.deck --equations 1974").status, 2);
    const Outcome o = run("run " + kData + "sample.deck --switch bogus=on");
    EXPECT_EQ(o.status, 2);
    EXPECT_NE(o.err.find("unknown model switch 'bogus'"), std::string::npos) << o.err;
    EXPECT_EQ(run("--help").status, 0);
    EXPECT_EQ(run("run --help").status, 0);
}

TEST_F(Cli, WithoutInputRunsTheBuiltInSample) {
    const Outcome o = run("run --csv " + path("s.csv") + " --listing " + path("s.lst"));
    ASSERT_EQ(o.status, 0) << o.err;
    EXPECT_NE(o.err.find("running the built-in sample case"), std::string::npos) << o.err;
    // The same bits as the bundled deck itself.
    const Outcome deck =
        run("run " + kData + "sample.deck --csv " + path("d.csv") + " --listing " + path("d.lst"));
    ASSERT_EQ(deck.status, 0);
    EXPECT_EQ(slurp(path("s.csv")), slurp(path("d.csv")));
}

TEST_F(Cli, ConvertedDeckRunsToTheSameCsvBitForBit) {
    ASSERT_EQ(run("convert " + kData + "sample.deck -o " + path("s.toml")).status, 0);
    ASSERT_EQ(run("run " + path("s.toml") + " --csv " + path("t.csv") + " --quiet").status, 0);
    ASSERT_EQ(run("run " + kData + "sample.deck --csv " + path("d.csv") + " --quiet").status, 0);
    const std::string toml = slurp(path("t.csv")), deck = slurp(path("d.csv"));
    ASSERT_FALSE(deck.empty());
    EXPECT_EQ(toml, deck);
}

TEST_F(Cli, SummaryJsonAndPlots) {
    const Outcome o = run("run " + kData + "sample.deck --listing " + path("s.lst") +
                          " --summary " + path("s.json") + " --plots " + path("plots"));
    ASSERT_EQ(o.status, 0) << o.err;
    const std::string json = slurp(path("s.json"));
    for (const char* key : {"\"peak_tension_N\"", "\"peak_tension_time_s\"", "\"end_reason\"",
                            "\"end_time_s\"", "\"steps\"", "\"rhs_evaluations\""})
        EXPECT_NE(json.find(key), std::string::npos) << key;
    EXPECT_NE(o.err.find("peak riser tension"), std::string::npos);
    for (const char* f : {"run1_figure10.png", "run1_figure10.svg", "run1_figure10a.png",
                          "run1_figure10a.svg", "run1_tension.png", "run1_tension.svg"})
        EXPECT_GT(fs::file_size(dir_ / "plots" / f), 1000u) << f;
    // And again from the CSV alone.
    ASSERT_EQ(run("run " + kData + "sample.deck --quiet --listing " + path("s.lst") + " --csv " +
                  path("s.csv"))
                  .status,
              0);
    ASSERT_EQ(run("plot " + path("s.csv") + " -o " + path("again")).status, 0);
    EXPECT_GT(fs::file_size(dir_ / "again" / "run1_tension.png"), 1000u);
}

// The case file's [integration] table picks the integrator; the command line wins.
TEST_F(Cli, CaseFileChoosesTheIntegratorAndTheCommandLineOverridesIt) {
    const std::string manual =
        slurp(fs::path(PARALOAD_TEST_DATA) / ".." / "examples" / "sample_manual.toml");
    ASSERT_NE(manual.find("[integration]"), std::string::npos);
    std::string rk4 = manual;
    rk4.replace(rk4.find("method = \"dopri5\""), 17, "method = \"rk4\"   ");
    std::ofstream(path("rk4.toml")) << rk4;
    Outcome o = run("run --quiet --stats " + path("rk4.toml") + " --listing " + path("a.lst"));
    EXPECT_EQ(o.status, 0) << o.err;
    EXPECT_NE(o.err.find("run 1 stats: rk4, 561 steps"), std::string::npos) << o.err;
    o = run("run --quiet --stats --integrator dopri5 " + path("rk4.toml") + " --listing " +
            path("b.lst"));
    EXPECT_EQ(o.status, 0) << o.err;
    EXPECT_NE(o.err.find("run 1 stats: dopri5"), std::string::npos) << o.err;
    // --equations 1973 cannot run the case's dopri5: refused before anything is written.
    std::ofstream(path("dopri5.toml")) << manual;
    o = run("run --equations 1973 " + path("dopri5.toml") + " --listing " + path("c.lst"));
    EXPECT_EQ(o.status, 2);
    EXPECT_NE(o.err.find("integration.method = \"dopri5\" in the case file"), std::string::npos)
        << o.err;
    EXPECT_FALSE(fs::exists(path("c.lst")));
    EXPECT_FALSE(fs::exists(path("c.lst.partial")));
}

TEST_F(Cli, RefusedCaseFileNamesLineAndKey) {
    std::ofstream(path("bad.toml")) << "[forebody]\nmas = 90482.2\n";
    const Outcome o = run("run " + path("bad.toml"));
    EXPECT_EQ(o.status, 1);
    EXPECT_NE(o.err.find("bad.toml:line 2: forebody.mas:"), std::string::npos) << o.err;
}

}  // namespace
