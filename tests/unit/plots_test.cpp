// The plots of a run (gnuplot): the images exist, the SVG carries the axis
// labels, the data file holds the CSV's values; and the CSV reader reads
// what the CSV writer writes and refuses a malformed file naming the line.
#include "paraload/io/output/plots.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "paraload/dynamics/model.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/io/output/csv_writer.hpp"
#include "paraload/io/output/run_csv_reader.hpp"
#include "paraload/run/run_control.hpp"

namespace paraload {
namespace {

namespace fs = std::filesystem;

const char* const kDeck = PARALOAD_TEST_DATA "/validation/data/sample.deck";

struct Sample {
    Case input;
    RunResult result;
};

const Sample& sample() {
    static const Sample s = [] {
        Sample out;
        out.input = read_deck_file(kDeck).runs.at(0);
        out.result = run_case(build_model(out.input, ModelOptions::listing_1973()), 1);
        return out;
    }();
    return s;
}

fs::path fresh_dir(const std::string& name) {
    const fs::path dir = fs::path(::testing::TempDir()) / ("paraload_" + name);
    fs::remove_all(dir);
    return dir;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::string> split(const std::string& line, char sep) {
    std::vector<std::string> out;
    std::stringstream ss(line);
    std::string f;
    while (std::getline(ss, f, sep)) out.push_back(f);
    return out;
}

// The CSV's columns by name: one vector per column.
std::map<std::string, std::vector<double>> csv_columns(const std::string& text) {
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);
    const auto header = split(line, ',');
    std::map<std::string, std::vector<double>> columns;
    while (std::getline(in, line)) {
        const auto fields = split(line, ',');
        for (std::size_t i = 0; i < header.size(); ++i)
            columns[header[i]].push_back(std::strtod(fields.at(i).c_str(), nullptr));
    }
    return columns;
}

TEST(Plots, WritesTheFiguresAsSvgAndPngWithTheirScriptsAndData) {
    const fs::path dir = fresh_dir("plots");
    const PlotData data = plot_data(sample().result, sample().input);
    const std::vector<std::string> written = write_plots(dir.string(), data);
    for (const char* name :
         {"run1.dat", "run1_figure10.gp", "run1_figure10.svg", "run1_figure10.png",
          "run1_figure10a.gp", "run1_figure10a.svg", "run1_figure10a.png", "run1_tension.gp",
          "run1_tension.svg", "run1_tension.png"}) {
        const fs::path p = dir / name;
        EXPECT_TRUE(fs::exists(p)) << p;
        if (fs::exists(p)) {
            EXPECT_GT(fs::file_size(p), 100u) << p;
        }
        EXPECT_NE(std::find(written.begin(), written.end(), p.string()), written.end()) << p;
    }
    // PNG signature.
    EXPECT_EQ(slurp(dir / "run1_figure10.png").substr(1, 3), "PNG");

    const std::string fig10 = slurp(dir / "run1_figure10.svg");
    for (const char* label :
         {"Altitude [m]", "Dynamic pressure [N/m²]", "Velocity [m/s]", "Riser tension [N]",
          "Time [s]", "MAIN PAR. DEPLOY THRU 1ST STAGE", "run 1", "Figure 10"})
        EXPECT_NE(fig10.find(label), std::string::npos) << label;
    const std::string fig10a = slurp(dir / "run1_figure10a.svg");
    for (const char* label :
         {"Pitch attitude [deg]", "Pitch velocity [deg/s]", "Flight-path angle [deg]",
          "Angle of attack [deg]", "Time [s]", "Figure 10a"})
        EXPECT_NE(fig10a.find(label), std::string::npos) << label;
    const std::string tension = slurp(dir / "run1_tension.svg");
    char peak[96];
    std::snprintf(peak, sizeof peak, "peak %.0f N at T = %.3f s", sample().result.peak_tension,
                  sample().result.peak_tension_time);
    EXPECT_NE(tension.find(peak), std::string::npos) << peak;
    EXPECT_NE(tension.find("Riser tension [N]"), std::string::npos);
}

TEST(Plots, DataFileHoldsTheCsvColumnsValueForValue) {
    const fs::path dir = fresh_dir("dat");
    write_plots(dir.string(), plot_data(sample().result, sample().input));
    std::ostringstream csv;
    write_csv_header(csv);
    write_csv_rows(csv, sample().result);
    auto columns = csv_columns(csv.str());

    std::ifstream in(dir / "run1.dat");
    std::string line;
    std::size_t row = 0;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream fields(line);
        std::size_t c = 0;
        std::string f;
        for (const PlotColumn& col : plot_columns()) {
            ASSERT_TRUE(fields >> f) << "row " << row;
            EXPECT_EQ(std::strtod(f.c_str(), nullptr), columns.at(col.name).at(row))
                << col.name << " row " << row;
            ++c;
        }
        ++row;
    }
    EXPECT_EQ(row, sample().result.blocks.size());
    EXPECT_EQ(row, columns.at("T").size());
}

TEST(Plots, MissingGnuplotIsAClearError) {
    const fs::path dir = fresh_dir("nognuplot");
    PlotOptions o;
    o.gnuplot = "/nonexistent/gnuplot";
    try {
        write_plots(dir.string(), plot_data(sample().result, sample().input), o);
        FAIL() << "no exception";
    } catch (const PlotError& e) {
        EXPECT_NE(std::string(e.what()).find("gnuplot not found"), std::string::npos) << e.what();
    }
}

TEST(Plots, FailingGnuplotIsAnError) {
    const fs::path dir = fresh_dir("badgnuplot");
    PlotOptions o;
    o.gnuplot = "false";  // runs, exits 1
    try {
        write_plots(dir.string(), plot_data(sample().result, sample().input), o);
        FAIL() << "no exception";
    } catch (const PlotError& e) {
        EXPECT_NE(std::string(e.what()).find("gnuplot failed (exit status 1)"), std::string::npos)
            << e.what();
    }
}

TEST(RunCsv, RoundTripsTheCsvWriterWithSeveralRuns) {
    RunResult second = sample().result;
    second.run_number = 2;
    second.blocks.resize(7);
    const fs::path dir = fresh_dir("csv");
    fs::create_directories(dir);
    const fs::path path = dir / "runs.csv";
    {
        std::ofstream out(path);
        write_csv_header(out);
        write_csv_rows(out, sample().result);
        write_csv_rows(out, second);
    }
    const std::vector<PlotData> runs = read_run_csv(path.string());
    ASSERT_EQ(runs.size(), 2u);
    const RunResult* results[] = {&sample().result, &second};
    for (std::size_t r = 0; r < 2; ++r) {
        const PlotData expected = plot_data(*results[r], sample().input);
        EXPECT_EQ(runs[r].run_number, static_cast<int>(r) + 1);
        EXPECT_EQ(runs[r].title, "runs.csv");
        for (const PlotColumn& c : plot_columns())
            EXPECT_EQ(runs[r].*c.values, expected.*c.values) << c.name << " run " << r + 1;
    }
}

std::string sample_csv() {
    std::ostringstream csv;
    write_csv_header(csv);
    write_csv_rows(csv, sample().result);
    return csv.str();
}

// Replaces line `n` (1-based) of `text`.
std::string with_line(const std::string& text, int n, const std::string& line) {
    std::istringstream in(text);
    std::string out, l;
    for (int i = 1; std::getline(in, l); ++i) out += (i == n ? line : l) + "\n";
    return out;
}

std::string line_of(const std::string& text, int n) {
    std::istringstream in(text);
    std::string l;
    for (int i = 1; std::getline(in, l); ++i)
        if (i == n) return l;
    return "";
}

std::string refusal(const std::string& text) {
    try {
        parse_run_csv(text, "bad.csv");
    } catch (const InputError& e) {
        return e.what();
    }
    return "(accepted)";
}

TEST(RunCsv, RefusesAMalformedFileNamingTheLine) {
    const std::string csv = sample_csv();
    std::string bad = line_of(csv, 4);
    bad.replace(bad.find(',') + 1, 1, "x");  // the T field of line 4
    EXPECT_EQ(refusal(with_line(csv, 4, bad)).rfind("bad.csv:line 4:field T: expected a number", 0),
              0u)
        << refusal(with_line(csv, 4, bad));
    std::string bad_x = line_of(csv, 9);
    bad_x.replace(bad_x.find(',', bad_x.find(',') + 1) + 1, 0, "1.2.3");  // X, not plotted
    EXPECT_NE(refusal(with_line(csv, 9, bad_x)).find("bad.csv:line 9:field X: expected a number"),
              std::string::npos)
        << refusal(with_line(csv, 9, bad_x));

    const std::string short_line = line_of(csv, 6).substr(0, line_of(csv, 6).rfind(','));
    EXPECT_NE(refusal(with_line(csv, 6, short_line)).find("bad.csv:line 6: expected 85 fields"),
              std::string::npos)
        << refusal(with_line(csv, 6, short_line));

    EXPECT_NE(refusal(with_line(csv, 3, "1.5" + line_of(csv, 3).substr(1)))
                  .find("bad.csv:line 3:field RUN"),
              std::string::npos);
    EXPECT_NE(refusal("T,X\n1,2\n").find("bad.csv:line 1:"), std::string::npos);
    EXPECT_NE(refusal("RUN,T,X\n1,2,3\n").find("bad.csv:line 1:field Z: the header has no column"),
              std::string::npos)
        << refusal("RUN,T,X\n1,2,3\n");
    EXPECT_NE(refusal(line_of(csv, 1) + "\n").find("no rows"), std::string::npos);
    EXPECT_NE(refusal(with_line(csv, 5, "")).find("bad.csv:line 5: blank line"), std::string::npos);
    // A trailing blank line and CRLF line ends are fine.
    std::string crlf;
    for (char ch : csv) crlf += ch == '\n' ? std::string("\r\n") : std::string(1, ch);
    EXPECT_EQ(refusal(crlf + "\r\n"), "(accepted)");
}

TEST(RunCsv, UnreadableFileIsRefused) {
    EXPECT_THROW(read_run_csv("/nonexistent/run.csv"), InputError);
}

}  // namespace
}  // namespace paraload
