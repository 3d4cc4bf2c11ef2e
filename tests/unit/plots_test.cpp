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

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "paraload/dynamics/model.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/io/output/csv_writer.hpp"
#include "paraload/io/output/run_csv_reader.hpp"
#include "paraload/run/print_record.hpp"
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
    // The process id too: test runs of other build trees may run at once.
    const fs::path dir =
        fs::path(::testing::TempDir()) / ("paraload_" + name + "_" + std::to_string(::getpid()));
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

// The CSV's columns by name (the heading without its unit): one vector per column.
std::map<std::string, std::vector<double>> csv_columns(const std::string& text) {
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);
    auto header = split(line, ',');
    for (std::string& heading : header) heading = heading.substr(0, heading.find(" ["));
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

// Runs gnuplot on `script` in `dir` without a shell (as a user re-running a
// saved script would); returns its exit status.
int rerun_gnuplot(const fs::path& dir, const std::string& script) {
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    std::string program = "gnuplot", arg = script;
    char* argv[] = {program.data(), arg.data(), nullptr};
    pid_t pid = 0;
    const int error = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv, environ);
    posix_spawn_file_actions_destroy(&actions);
    if (error != 0) return -1;
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Every file in `dir` whose name starts with "pwned".
std::vector<std::string> markers_in(const fs::path& dir) {
    std::vector<std::string> found;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string().rfind("pwned", 0) == 0) found.push_back(e.path().string());
    return found;
}

// Each way of leaving a gnuplot string or of running a command from inside
// one. Each command would create a file pwned* in gnuplot's working directory.
const std::vector<std::string>& hostile_titles() {
    static const std::vector<std::string> titles = {
        "backquote `touch pwned_backquote` end",
        "double \" . system(\"touch pwned_double\") . \" end",
        "single ' . system('touch pwned_single') . ' end",
        "backslash \\' . system(\"touch pwned_backslash\") . '\\ end",
        "newline\n!touch pwned_newline\nprint system(\"touch pwned_newline2\")",
        "carriage return\r!touch pwned_cr\r\nend",
        "continued \\\n!touch pwned_continued",
        "macro @GPVAL_PWD @x system(\"touch pwned_macro\")",
        "enhanced {/Symbol a}^{2}_{3} &{xx} %s %d <b>&amp; ; # end",
        "control \x01\x1b[31m\x7f bytes \xff\xfe \xc0\xaf \xed\xa0\x80 \xc2\x85 end",
        "tail backslash \\",
        "",
    };
    return titles;
}

// The figures' one definition, which Python's Result.plot() draws from
// too: each panel a CSV column (a key of Result.series), in its unit.
TEST(Plots, FiguresDrawCsvColumnsLabelledInTheirUnits) {
    std::vector<std::string> names;
    for (const PlotFigure& f : plot_figures(false)) names.push_back(f.name);
    EXPECT_EQ(names, (std::vector<std::string>{"figure10", "figure10a", "tension"}));
    const std::vector<PlotFigure> with_opening = plot_figures(true);
    ASSERT_EQ(with_opening.size(), 4u);
    EXPECT_EQ(with_opening.back().name, "opening");
    for (const PlotFigure& f : with_opening) {
        SCOPED_TRACE(f.name);
        EXPECT_FALSE(f.panels.empty());
        EXPECT_EQ(f.mark_peak, f.name == "tension");
        for (const PlotPanel& p : f.panels) {
            const auto column =
                std::find_if(kPrintColumnTable.begin(), kPrintColumnTable.end(),
                             [&](const PrintColumn& c) { return c.name == p.column; });
            ASSERT_NE(column, kPrintColumnTable.end()) << p.column;
            // "Riser tension [N]": the CSV's unit (m² for m^2) in brackets.
            std::string unit = csv_column_unit(*column);
            if (unit == "m^2") unit = "m²";
            if (unit == "N/m^2") unit = "N/m²";
            EXPECT_TRUE(p.label.ends_with(" [" + unit + "]")) << p.label << " for " << p.column;
        }
    }
}

TEST(Plots, PrintableTextIsUtf8WithoutControlCharacters) {
    EXPECT_EQ(printable_text("a\tb\rc\nd\x01\x7f"), "a b c\nd  ");
    EXPECT_EQ(printable_text("\xff"), "\xEF\xBF\xBD");
    EXPECT_EQ(printable_text("\xc0\xaf"), "\xEF\xBF\xBD\xEF\xBF\xBD");  // overlong '/'
    EXPECT_EQ(printable_text("\xed\xa0\x80"), "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD");  // surrogate
    EXPECT_EQ(printable_text("\xc2\x85"), " ");                                         // C1 NEL
    EXPECT_EQ(printable_text("N/m\xc2\xb2 \xe2\x80\x94 \xf0\x9f\x9a\x80"),
              "N/m\xc2\xb2 \xe2\x80\x94 \xf0\x9f\x9a\x80");  // ², —, a 4-byte character
    EXPECT_EQ(printable_text("cut \xe2\x80"), "cut \xEF\xBF\xBD\xEF\xBF\xBD");
}

// gnuplot reads each string back as the text itself and runs nothing: one
// gnuplot prints every title to a file.
TEST(Plots, GnuplotStringReadsBackAsTheTextAndRunsNothing) {
    const fs::path dir = fresh_dir("gnuplot_string");
    fs::create_directories(dir);
    std::string script = "set print 'printed.txt'\n", expected;
    for (const std::string& title : hostile_titles()) {
        script += "print " + gnuplot_string(title) + "\n";
        expected += printable_text(title) + "\n";
    }
    std::ofstream(dir / "strings.gp") << script;
    ASSERT_EQ(rerun_gnuplot(dir, "strings.gp"), 0) << script;
    EXPECT_EQ(slurp(dir / "printed.txt"), expected) << script;
    EXPECT_EQ(markers_in(dir), std::vector<std::string>{}) << script;
    if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

// A title (HEADER card, case file header, CSV file name) is text, never
// gnuplot commands, as the plots are drawn and when a saved script is re-run.
TEST(Plots, TitlesNeverReachGnuplotsCommandLanguage) {
    PlotData data = plot_data(sample().result, sample().input);
    // Every 10th block: the figures are the same kind, drawn faster.
    for (const PlotColumn& c : plot_columns()) {
        std::vector<double>& v = data.*c.values;
        std::vector<double> fewer;
        for (std::size_t i = 0; i < v.size(); i += 10) fewer.push_back(v[i]);
        v = fewer;
    }
    PlotOptions small;
    small.png_width = 400;
    small.png_height = 500;
    for (std::size_t i : {0, 1, 2, 3, 4, 6, 9}) {
        const std::string& title = hostile_titles()[i];
        const fs::path dir = fresh_dir("inject" + std::to_string(i));
        data.title = title;
        ASSERT_NO_THROW(write_plots(dir.string(), data, small)) << title;
        EXPECT_EQ(markers_in(dir), std::vector<std::string>{}) << title;
        const std::string svg = slurp(dir / "run1_figure10.svg");
        // The title is drawn as text: its first word survives.
        EXPECT_NE(svg.find(title.substr(0, title.find_first_of(" \n"))), std::string::npos)
            << title;
        // No control character other than a newline or a tab reaches the SVG.
        EXPECT_EQ(
            std::count_if(
                svg.begin(), svg.end(),
                [](char c) { return (c >= 0 && c < 0x20 && c != '\n' && c != '\t') || c == 0x7f; }),
            0)
            << title;
        EXPECT_EQ(rerun_gnuplot(dir, "run1_figure10.gp"), 0) << title;
        EXPECT_EQ(markers_in(dir), std::vector<std::string>{}) << "re-run: " << title;
        if (!::testing::Test::HasFailure()) fs::remove_all(dir);
    }
}

TEST(Plots, TitleTextIsDrawnAsGiven) {
    PlotData data = plot_data(sample().result, sample().input);
    data.title = "A `b` \"c\" 'd' \\e @f {g} system(\"h\")\nsecond line";
    const fs::path dir = fresh_dir("title_text");
    write_plots(dir.string(), data);
    const std::string svg = slurp(dir / "run1_figure10.svg");
    EXPECT_NE(svg.find("A `b` \"c\" 'd' \\e @f {g} system(\"h\")"), std::string::npos) << svg;
    EXPECT_NE(svg.find("second line"), std::string::npos);
    // The data file's comment keeps the title on its comment line.
    const std::string dat = slurp(dir / "run1.dat");
    EXPECT_NE(dat.find("# paraload plot data, run 1: A `b`"), std::string::npos) << dat;
    EXPECT_EQ(dat.find("\nsecond line"), std::string::npos) << dat;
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

// paraload plot draws the opening figure (drag area and tension) from the
// CSV's CAAP column: the values are the run's drag area, and the figure's
// data, script and images are written.
TEST(RunCsv, TheDragAreaColumnDrawsTheOpeningFigure) {
    const fs::path dir = fresh_dir("csv_opening");
    fs::create_directories(dir);
    const fs::path path = dir / "run.csv";
    {
        std::ofstream out(path);
        write_csv_header(out);
        write_csv_rows(out, sample().result);
    }
    const std::vector<PlotData> runs = read_run_csv(path.string());
    ASSERT_EQ(runs.size(), 1u);
    const auto& blocks = sample().result.blocks;
    ASSERT_EQ(runs[0].CAAP.size(), blocks.size());
    for (std::size_t i = 0; i < blocks.size(); ++i)
        EXPECT_EQ(runs[0].CAAP[i], blocks[i].decel_drag_area) << i;
    EXPECT_GT(*std::max_element(runs[0].CAAP.begin(), runs[0].CAAP.end()), 0.);
    const std::vector<std::string> written = write_plots((dir / "plots").string(), runs[0]);
    for (const char* name : {"run1_opening.dat", "run1_opening.gp", "run1_opening.svg"}) {
        const fs::path p = dir / "plots" / name;
        EXPECT_TRUE(fs::exists(p)) << p;
        EXPECT_NE(std::find(written.begin(), written.end(), p.string()), written.end()) << p;
    }
    const std::string svg = slurp(dir / "plots" / "run1_opening.svg");
    EXPECT_NE(svg.find("Drag area [m²]"), std::string::npos);
    EXPECT_NE(svg.find("Riser tension [N]"), std::string::npos);
    // A CSV without the column plots as before, without that figure.
    std::string text = slurp(path);
    const std::string heading = ",CAAP [";
    const auto at = text.find(heading);
    ASSERT_NE(at, std::string::npos) << text.substr(0, 400);
    const std::size_t column = static_cast<std::size_t>(
        std::count(text.begin(), text.begin() + static_cast<long>(at), ','));
    std::istringstream in(text);
    std::string line, without;
    while (std::getline(in, line)) {
        auto fields = split(line, ',');
        fields.erase(fields.begin() + static_cast<long>(column) + 1);
        for (std::size_t i = 0; i < fields.size(); ++i) without += (i ? "," : "") + fields[i];
        without += "\n";
    }
    EXPECT_TRUE(parse_run_csv(without, "without.csv").at(0).CAAP.empty());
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

// The header before units were added (RUN,T,X,...) reads the same values.
TEST(RunCsv, ReadsTheHeaderWithoutUnits) {
    const std::string csv = sample_csv();
    std::string old_header = line_of(csv, 1);
    ASSERT_NE(old_header.find("TENS [N]"), std::string::npos) << old_header;
    for (std::size_t at; (at = old_header.find(" [")) != std::string::npos;)
        old_header.erase(at, old_header.find(']', at) - at + 1);
    ASSERT_EQ(old_header.rfind("RUN,T,X,XD,XDD,", 0), 0u) << old_header;
    const std::vector<PlotData> now = parse_run_csv(csv, "new.csv");
    const std::vector<PlotData> before = parse_run_csv(with_line(csv, 1, old_header), "old.csv");
    ASSERT_EQ(now.size(), 1u);
    ASSERT_EQ(before.size(), 1u);
    for (const PlotColumn& c : plot_columns())
        EXPECT_EQ(before[0].*c.values, now[0].*c.values) << c.name;
}

// A plotted column in a unit paraload does not write would be drawn wrong.
TEST(RunCsv, RefusesAPlottedColumnInAnotherUnit) {
    const std::string csv = sample_csv();
    std::string header = line_of(csv, 1);
    header.replace(header.find("TENS [N]"), 8, "TENS [kN]");
    EXPECT_NE(refusal(with_line(csv, 1, header))
                  .find("bad.csv:line 1:field TENS: expected the column in the unit paraload "
                        "writes, \"TENS [N]\", found \"TENS [kN]\""),
              std::string::npos)
        << refusal(with_line(csv, 1, header));
    std::string broken = line_of(csv, 1);
    broken.replace(broken.find("V [m/s]"), 7, "V [m/s");
    EXPECT_NE(refusal(with_line(csv, 1, broken))
                  .find("bad.csv:line 1:field V: expected a column heading NAME or NAME [UNIT]"),
              std::string::npos)
        << refusal(with_line(csv, 1, broken));
}

TEST(RunCsv, UnreadableFileIsRefused) {
    EXPECT_THROW(read_run_csv("/nonexistent/run.csv"), InputError);
}

}  // namespace
}  // namespace paraload
