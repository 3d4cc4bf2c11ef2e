// The CSV of printed blocks: the manual's header preceded by RUN, and values
// that read back to the same doubles.
#include "paraload/io/output/csv_writer.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <limits>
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

TEST(CsvWriter, HeaderIsTheManualsHeaderPrecededByRun) {
    std::ifstream in(kSampleRows);
    ASSERT_TRUE(in.good()) << "cannot read " << kSampleRows;
    std::string reference;
    std::getline(in, reference);
    if (!reference.empty() && reference.back() == '\r') reference.pop_back();

    std::ostringstream out;
    write_csv_header(out);
    EXPECT_EQ(out.str(), "RUN," + reference + "\n");
    EXPECT_EQ(split(reference, ',').size(), static_cast<std::size_t>(kPrintColumns));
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
