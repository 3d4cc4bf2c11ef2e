// The CSV of printed blocks: the manual's names preceded by RUN, each with
// the unit docs/names.md gives it, and values that read back to the same
// doubles.
#include "paraload/io/output/csv_writer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace paraload {
namespace {

const char* const kSampleRows = PARALOAD_TEST_DATA "/validation/data/manual_sample_rows.csv";

std::vector<std::string> split(const std::string& text, char sep) {
    std::vector<std::string> out;
    std::size_t start = 0;
    for (;;) {
        const std::size_t end = text.find(sep, start);
        out.push_back(text.substr(start, end - start));
        if (end == std::string::npos) return out;
        start = end + 1;
    }
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines = split(text, '\n');
    EXPECT_EQ(lines.back(), "") << "output does not end with a newline";
    lines.pop_back();
    return lines;
}

// Every field of a record set to a distinct, awkward double.
PrintRecord awkward_record(double seed) {
    PrintRecord r{};
    double v = seed;
    for (const PrintColumn& column : kPrintColumnTable) {
        r.*column.field = v;
        v = v * -3.0000000000000004 + 1.0 / 3.0;
    }
    return r;
}

// A heading without its " [unit]".
std::string name_of(const std::string& heading) {
    return heading.substr(0, heading.find(" ["));
}

TEST(CsvWriter, HeaderIsTheManualsNamesPrecededByRunEachWithItsUnit) {
    std::ifstream in(kSampleRows);
    ASSERT_TRUE(in.good()) << "cannot read " << kSampleRows;
    std::string reference;
    std::getline(in, reference);
    if (!reference.empty() && reference.back() == '\r') reference.pop_back();

    std::ostringstream out;
    write_csv_header(out);
    const auto lines = lines_of(out.str());
    ASSERT_EQ(lines.size(), 1u);
    const auto headings = split(lines[0], ',');
    const auto names = split(reference, ',');
    ASSERT_EQ(names.size(), static_cast<std::size_t>(kPrintColumns));
    ASSERT_EQ(headings.size(), names.size() + 1);
    EXPECT_EQ(headings[0], "RUN");
    for (std::size_t i = 0; i < names.size(); ++i)
        EXPECT_EQ(name_of(headings[i + 1]), names[i]) << headings[i + 1];
    for (const char* heading :
         {"T [s]", "TENS [N]", "THPDDE [deg/s]", "XDD [m/s^2]", "AM", "CA", "DYPR [N/m^2]",
          "IY [kg m^2]", "RHO [kg/m^3]", "NA [g]", "CMQ [1/rad]", "C [N s/m]", "TORQ [N m]"})
        EXPECT_NE(std::find(headings.begin(), headings.end(), heading), headings.end()) << heading;
}

// The header's units are the ones docs/names.md gives each printed quantity.
TEST(CsvWriter, HeaderUnitsAreTheUnitsOfNamesMd) {
    std::ifstream in(PARALOAD_TEST_DATA "/../docs/names.md");
    ASSERT_TRUE(in.good());
    std::map<std::string, std::string> unit_of;  // names.md's table (b): name -> unit
    bool in_outputs = false;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("## ", 0) == 0) in_outputs = line.find("(b)") != std::string::npos;
        if (!in_outputs || line.rfind("| ", 0) != 0) continue;
        const auto cells =
            split(line, '|');  // "", " 8 ", " TENS ", " `riser_tension` ", " N ", ...
        if (cells.size() < 6 || cells[1].find_first_not_of(" 0123456789") != std::string::npos)
            continue;
        auto trim = [](std::string t) {
            t.erase(0, t.find_first_not_of(' '));
            t.erase(t.find_last_not_of(' ') + 1);
            return t;
        };
        std::string unit = trim(cells[4]);
        for (const auto& [from, to] : {std::pair<std::string, std::string>{"²", "^2"}, {"³", "^3"}})
            for (std::size_t at; (at = unit.find(from)) != std::string::npos;)
                unit.replace(at, from.size(), to);
        unit_of[trim(cells[2])] = unit == "–" ? "" : unit;
    }
    ASSERT_EQ(unit_of.size(), static_cast<std::size_t>(kPrintColumns));
    std::ostringstream out;
    write_csv_header(out);
    const auto headings = split(lines_of(out.str()).at(0), ',');
    for (std::size_t i = 1; i < headings.size(); ++i) {
        const std::string name = name_of(headings[i]);
        ASSERT_TRUE(unit_of.count(name)) << name;
        EXPECT_EQ(headings[i], unit_of[name].empty() ? name : name + " [" + unit_of[name] + "]");
    }
}

TEST(CsvWriter, OneRowPerBlockIncludingTheFinalOne) {
    RunResult result;
    result.run_number = 3;
    for (int i = 0; i < 4; ++i) result.blocks.push_back(awkward_record(0.05 * i));
    result.final_block = 3;
    std::ostringstream out;
    write_csv_rows(out, result);
    const auto lines = lines_of(out.str());
    ASSERT_EQ(lines.size(), 4u);
    for (const std::string& line : lines) {
        const auto fields = split(line, ',');
        ASSERT_EQ(fields.size(), static_cast<std::size_t>(kPrintColumns + 1));
        EXPECT_EQ(fields[0], "3");
    }
    EXPECT_EQ(split(lines[1], ',')[1], "0.05");
}

TEST(CsvWriter, ValuesRoundTripExactly) {
    RunResult result;
    result.blocks.push_back(awkward_record(0.1));
    result.blocks.push_back(awkward_record(-1.0 / 7.0));
    PrintRecord special = awkward_record(2.0);
    special.time = 0.30000000000000004;
    special.range = -0.0;
    special.horizontal_velocity = std::numeric_limits<double>::denorm_min();
    special.horizontal_accel = std::numeric_limits<double>::max();
    special.total_accel = -std::numeric_limits<double>::min();
    special.mass = 90482.2;
    special.pitch_inertia = 24404760.0;
    special.density = 0.65310123456789012;
    result.blocks.push_back(special);

    std::ostringstream out;
    write_csv_rows(out, result);
    const auto lines = lines_of(out.str());
    ASSERT_EQ(lines.size(), result.blocks.size());
    for (std::size_t b = 0; b < lines.size(); ++b) {
        const auto fields = split(lines[b], ',');
        ASSERT_EQ(fields.size(), static_cast<std::size_t>(kPrintColumns + 1));
        for (std::size_t k = 0; k < kPrintColumnTable.size(); ++k) {
            const double expected = result.blocks[b].*kPrintColumnTable[k].field;
            const double read = std::strtod(fields[k + 1].c_str(), nullptr);
            EXPECT_EQ(std::bit_cast<std::uint64_t>(read), std::bit_cast<std::uint64_t>(expected))
                << kPrintColumnTable[k].name << " in row " << b << ": " << fields[k + 1];
        }
    }
    // Shortest representation, not 17 digits.
    const auto fields = split(lines[2], ',');
    EXPECT_EQ(fields[1], "0.30000000000000004");
    EXPECT_EQ(fields[2], "-0");
    EXPECT_EQ(fields[25], "90482.2");
    EXPECT_EQ(fields[49], "24404760");
}

TEST(CsvWriter, NonFiniteValuesAreWrittenAsNan) {
    RunResult result;
    PrintRecord r = awkward_record(1.0);
    r.riser_tension = std::numeric_limits<double>::quiet_NaN();
    r.force_x = std::numeric_limits<double>::infinity();
    r.force_z = -std::numeric_limits<double>::infinity();
    result.blocks.push_back(r);
    std::ostringstream out;
    write_csv_rows(out, result);
    const auto fields = split(lines_of(out.str())[0], ',');
    EXPECT_EQ(fields[8], "nan");   // TENS
    EXPECT_EQ(fields[10], "nan");  // QX
    EXPECT_EQ(fields[22], "nan");  // QZ
    for (const std::string& f : fields) EXPECT_FALSE(f.empty());
}

TEST(CsvWriter, NoBlocksNoRows) {
    std::ostringstream out;
    write_csv_rows(out, RunResult{});
    EXPECT_EQ(out.str(), "");
}

}  // namespace
}  // namespace paraload
