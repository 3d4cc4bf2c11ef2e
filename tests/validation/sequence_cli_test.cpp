// A sequence of decelerators (examples/drogue_main.toml, docs/inflation.md
// §7) through `paraload run`: each phase starts at the instant and in the
// forebody's state the one before released its decelerator, the summary's
// top-level phases give each phase's loads, the CSV's RUN column is the
// phase; a phase that does not release stops the sequence with a message
// and a non-zero exit; the reader refuses a sequence it cannot chain.
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "paraload/io/case/case_file.hpp"
#include "text_file.hpp"

namespace paraload {
namespace {

namespace fs = std::filesystem;
using paraload::test::read_text;
using paraload::test::replaced;

const std::string kExample = std::string(PARALOAD_TEST_DATA) + "/../examples/drogue_main.toml";

struct Output {
    int status;
    std::string err;
};

fs::path scratch(const std::string& name) {
    return fs::temp_directory_path() /
           ("paraload-sequence-" + std::to_string(::getpid()) + "-" + name);
}

Output run(const std::string& input, const fs::path& csv, const fs::path& json) {
    const fs::path err = scratch("err.txt");
    const std::string cmd = std::string(PARALOAD_EXECUTABLE) + " run " + input + " --csv " +
                            csv.string() + " --summary " + json.string() + " 2>" + err.string();
    const int raw = std::system(cmd.c_str());
    const std::string text = read_text(err.string());
    fs::remove(err);
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, text};
}

// The CSV's rows: each a map from the column's name (without its unit).
std::vector<std::map<std::string, double>> csv_rows(const fs::path& file) {
    std::ifstream in(file);
    std::string line;
    std::getline(in, line);
    std::vector<std::string> names;
    std::stringstream header(line);
    for (std::string cell; std::getline(header, cell, ',');)
        names.push_back(cell.substr(0, cell.find(' ')));
    std::vector<std::map<std::string, double>> rows;
    while (std::getline(in, line)) {
        std::stringstream ss(line);
        std::map<std::string, double> row;
        std::size_t i = 0;
        for (std::string cell; std::getline(ss, cell, ',') && i < names.size(); ++i)
            row[names[i]] = std::stod(cell);
        rows.push_back(std::move(row));
    }
    return rows;
}

TEST(SequenceRun, TheMainStartsWhereTheDrogueWasReleased) {
    const fs::path csv = scratch("dm.csv"), json = scratch("dm.json");
    const Output o = run(kExample, csv, json);
    ASSERT_EQ(o.status, 0) << o.err;
    const auto doc = nlohmann::json::parse(read_text(json.string()));
    const auto& phases = doc.at("phases");
    ASSERT_EQ(phases.size(), 2u);
    EXPECT_EQ(phases[0].at("name"), "drogue");
    EXPECT_EQ(phases[1].at("name"), "main");
    EXPECT_EQ(phases[0].at("end_reason"), "released");
    EXPECT_EQ(phases[1].at("end_reason"), "end_altitude");
    // The main's phase starts at the drogue's release, to the bit.
    EXPECT_EQ(phases[1].at("start_time_s").get<double>(), phases[0].at("end_time_s").get<double>());
    // Released on its trigger: the drogue fell through 13,000 ft.
    const auto& drogue = doc.at("runs")[0];
    bool released = false;
    for (const auto& e : drogue.at("events"))
        if (e.at("kind") == "end-release") released = true;
    EXPECT_TRUE(released);
    // The main deploys from its pack: a snatch, after its line stretch.
    ASSERT_TRUE(phases[1].contains("snatch"));
    EXPECT_GT(phases[1].at("snatch").at("line_stretch_time_s").get<double>(),
              phases[1].at("start_time_s").get<double>());
    for (const auto& p : phases) EXPECT_GT(p.at("peak_tension_N").get<double>(), 1e5);

    // The CSV: the drogue's rows (RUN 1), then the main's (RUN 2), whose
    // first row is the forebody's state at the drogue's last.
    const auto rows = csv_rows(csv);
    std::size_t first_main = 0;
    while (first_main < rows.size() && rows[first_main].at("RUN") == 1.) ++first_main;
    ASSERT_GT(first_main, 0u);
    ASSERT_LT(first_main, rows.size());
    const auto& end = rows[first_main - 1];
    const auto& start = rows[first_main];
    EXPECT_EQ(start.at("RUN"), 2.);
    EXPECT_EQ(start.at("T"), end.at("T"));
    for (const char* q : {"X", "Z", "THEDEG"})
        EXPECT_NEAR(start.at(q), end.at(q), 1e-9 * (1. + std::fabs(end.at(q)))) << q;
    // The rates through the [initial] cards' (speed, path) form.
    for (const char* q : {"XD", "ZD", "V", "THEDDE"})
        EXPECT_NEAR(start.at(q), end.at(q), 1e-9 * (1. + std::fabs(end.at(q)))) << q;
    fs::remove(csv);
    fs::remove(json);
}

TEST(SequenceRun, APhaseThatDoesNotReleaseStopsTheSequence) {
    // The drogue released below 500 ft: the run reaches its end time first.
    const fs::path input = scratch("late.toml");
    {
        std::ofstream out(input);
        out << replaced(replaced(read_text(kExample), "altitude_below = \"13000 ft\"",
                                 "altitude_below = \"500 ft\""),
                        "end_time = \"400 s\"", "end_time = \"20 s\"");
    }
    const fs::path csv = scratch("late.csv"), json = scratch("late.json");
    const Output o = run(input.string(), csv, json);
    EXPECT_NE(o.status, 0);
    EXPECT_NE(o.err.find("phase \"main\" not run: phase \"drogue\" did not release its "
                         "decelerator (it ended by end_time at T = 20 s)"),
              std::string::npos)
        << o.err;
    EXPECT_NE(o.err.find("the sequence stopped before its last phase"), std::string::npos);
    // Not committed as if complete.
    EXPECT_FALSE(fs::exists(csv));
    for (const fs::path& p : {input, csv, json}) fs::remove(p);
    for (const auto& f : fs::directory_iterator(fs::temp_directory_path()))
        if (f.path().filename().string().starts_with("paraload-sequence-" +
                                                     std::to_string(::getpid()) + "-late"))
            fs::remove(f.path());
}

TEST(SequenceRun, TheReaderRefusesASequenceItCannotChain) {
    const std::string text = read_text(kExample);
    struct Bad {
        std::string from, to, message;
    };
    const Bad cases[] = {
        {"phases = [\"drogue\", \"main\"]", "phases = [\"drogue\"]",
         "drogue_main.toml:line 19: sequence.phases: expected an array of 2 distinct phase "
         "names, one per [[runs]] entry"},
        {"phases = [\"drogue\", \"main\"]", "phases = [\"main\", \"main\"]",
         "sequence.phases: expected an array of 2 distinct phase names"},
        {"release = { altitude_below = \"13000 ft\" }", "",
         "runs[1].decelerator.opening.release: expected the release of phase \"drogue\"'s "
         "decelerator"},
    };
    for (const Bad& b : cases) {
        try {
            (void)parse_case_toml(replaced(text, b.from, b.to), "drogue_main.toml");
            ADD_FAILURE() << "read: " << b.to;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(b.message), std::string::npos)
                << b.to << "\n  got: " << e.what();
        }
    }
    // The example itself reads as a sequence of its two runs.
    const CaseFile f = parse_case_toml(text, "drogue_main.toml");
    EXPECT_EQ(f.sequence, (std::vector<std::string>{"drogue", "main"}));
    ASSERT_EQ(f.runs.size(), 2u);
    EXPECT_FALSE(f.runs[0].input.decelerator.opening->starts_at_pack_release);
    EXPECT_TRUE(f.runs[1].input.decelerator.opening->starts_at_pack_release);
}

}  // namespace
}  // namespace paraload
