// The listing writer against the manual's sample pages: the printed rows of
// tests/validation/data/manual_sample_rows.csv (the manual's six blocks, T = 0
// ... 0.25 s) and manual_initial_geometry.csv are put into a RunResult, the
// listing is written, and every printed line is checked against the
// manual's text and the column positions of the FORMAT statements.
#include "paraload/io/output/listing_writer.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace paraload {
namespace {

const char* const kSampleRows = PARALOAD_TEST_DATA "/validation/data/manual_sample_rows.csv";
const char* const kSampleGeometry =
    PARALOAD_TEST_DATA "/validation/data/manual_initial_geometry.csv";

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

std::vector<std::vector<std::string>> read_csv(const char* path) {
    std::ifstream in(path);
    EXPECT_TRUE(in.good()) << "cannot read " << path;
    std::vector<std::vector<std::string>> rows;
    std::string line;
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (!line.empty()) rows.push_back(split(line, ','));
    }
    return rows;
}

std::string trim(std::string_view s) {
    const std::size_t b = s.find_first_not_of(' ');
    if (b == std::string_view::npos) return "";
    return std::string(s.substr(b, s.find_last_not_of(' ') - b + 1));
}

// A value that prints as the manual's text: "-0.00" was a small negative
// number, "0.000" a small positive one, "0.0" an exact zero.
double value_of_printed(const std::string& text) {
    const double v = std::strtod(text.c_str(), nullptr);
    if (v != 0.0 || text == "0.0") return v;
    return text.front() == '-' ? -1e-12 : 1e-12;
}

// The fields of a FORTRAN edit list (nX, Fw.d, Ew.d and one level of n(...))
// as (first printed column from 0, width). The record's first character is
// the carriage control: printed column = record column - 1.
std::vector<std::pair<int, int>> field_spans(std::string list) {
    for (std::size_t open; (open = list.find('(')) != std::string::npos;) {
        std::size_t count_start = open;
        while (count_start > 0 && std::isdigit(static_cast<unsigned char>(list[count_start - 1])))
            --count_start;
        const int count = std::stoi(list.substr(count_start, open - count_start));
        const std::size_t close = list.find(')', open);
        const std::string group = list.substr(open + 1, close - open - 1);
        std::string expanded;
        for (int k = 0; k < count; ++k) expanded += (k ? "," : "") + group;
        list = list.substr(0, count_start) + expanded + list.substr(close + 1);
    }
    std::vector<std::pair<int, int>> spans;
    int column = -1;
    for (const std::string& item : split(list, ',')) {
        std::size_t letter = item.find_first_not_of("0123456789");
        const int count = letter == 0 ? 1 : std::stoi(item.substr(0, letter));
        if (item[letter] == 'X') {
            column += count;
            continue;
        }
        const int width = std::stoi(item.substr(letter + 1));
        for (int k = 0; k < count; ++k) {
            spans.emplace_back(column, width);
            column += width;
        }
    }
    return spans;
}

// FORMAT 51 and FORMAT 56, as the listing writes them.
const std::vector<std::string> kFormat51{
    "8X,F8.3,1X,8(F9.1,1X),F9.0,2X,2(F8.5,2X)",
    "8X,9(F8.1,2X),F9.0,1X,2(F8.4,2X)",
    "8X,F8.2,2X,8(F8.2,2X),F10.0,2(F8.4,2X)",
    "8X,F9.3,2X,8(F8.2,2X),F9.0,1X,2(F8.4,2X)",
    "7X,F9.0,2X,8(F8.1,2X),F9.0,1X,F9.0,1X,F8.1",
    "8X,6(F9.2,1X),E10.4,2(F8.2,2X),F9.0,1X,2(F9.2,2X)",
    "8X,12(F8.2,2X)",
};
const std::vector<std::string> kFormat56{
    "8X,12(F8.3,2X)",
    "8X,12(F8.3,2X)",
    "8X,3(F9.0,1X),9(F8.3,2X)",
    "8X,8(F8.3,2X),4(F9.0,1X)",
};

// Checks that `line` holds exactly `expected` in the fields of `edit_list`,
// right-justified, with blanks between them.
void expect_fields(const std::string& line, const std::string& edit_list,
                   const std::vector<std::string>& expected, const std::string& where) {
    const auto spans = field_spans(edit_list);
    ASSERT_LE(expected.size(), spans.size()) << where;
    std::string blanked = line;
    for (std::size_t k = 0; k < expected.size(); ++k) {
        const auto [first, width] = spans[k];
        ASSERT_LE(static_cast<std::size_t>(first + width), line.size()) << where << " field " << k;
        const std::string field = line.substr(first, width);
        EXPECT_EQ(trim(field), expected[k]) << where << " field " << k << ": [" << field << "]";
        EXPECT_NE(field.back(), ' ') << where << " field " << k << " not right-justified";
        blanked.replace(first, width, std::string(width, ' '));
    }
    const auto [last_first, last_width] = spans[expected.size() - 1];
    EXPECT_EQ(line.size(), static_cast<std::size_t>(last_first + last_width)) << where;
    EXPECT_EQ(blanked.find_first_not_of(' '), std::string::npos) << where << ": [" << line << "]";
}

double deg(double d) {
    return d * std::numbers::pi / 180.0;
}

// The sample deck's tables, as far as the echo prints them.
Case sample_case() {
    Case c;
    c.titles.atmosphere = "STANDARD EARTH ATMOSPHERE";
    c.titles.time_title = "MAIN PARACHUTE INFLATION TIME, TTI(16)";
    c.titles.area_title = "MAIN PARACHUTE DRAG AREA, SSPI(16)";
    c.titles.condition =
        "SPACE SHUTTLE BOOSTER, MAIN PARACHUTE DEPLOYMENT THROUGH 1ST STAGE OF REEFING";
    c.decelerator.inflation.time = {0, 2, 10, 14, 30, 38, 1000};
    c.decelerator.inflation.area = {2.7871,   371.612,  371.612, 1114.836,
                                    1114.836, 3307.347, 3307.347};
    c.riser.spring_constant = {{0, 44482216.2}, {437817.1, 437817.1}};
    Table2D& ca = c.forebody.aero.axial;
    ca.mach = {0, 10};
    for (double a : {0, 45, 80, 90, 110, 135, 180}) ca.alpha.push_back(deg(a));
    ca.values = {4.85, 2.3, -0.68, -1.0, -1.2, -1.1, -0.55,
                 4.85, 2.3, -0.68, -1.0, -1.2, -1.1, -0.55};
    c.forebody.aero.normal = {ca.mach,
                              ca.alpha,
                              {0, 8.5, 16.5, 17.0, 15.8, 10.0, 0,  //
                               0, 8.5, 16.5, 17.0, 15.8, 10.0, 0}};
    return c;
}

struct Sample {
    std::vector<std::string> names;
    std::vector<std::vector<std::string>> printed;  // the manual's text of each block
    RunResult result;
};

PrintRecord record_of(const std::vector<std::string>& names, const std::vector<std::string>& text) {
    PrintRecord r{};
    for (std::size_t k = 0; k < kPrintColumnTable.size(); ++k) {
        const std::string& name = names[k];
        double v = value_of_printed(text[k]);
        if (name == "T" || name == "CMQ") v = std::strtod(text[k].c_str(), nullptr);  // exact
        r.*kPrintColumnTable[k].field = v;
    }
    r.decel_reference_area = 2.0 * r.decel_drag_area;  // SPI is lost in the manual
    return r;
}

// Six manual blocks, two more (T = 0.30, 0.35) to fill a second page, and
// the final block after "RUN ENDED BY CONSTRAINT".
Sample load_sample() {
    Sample s;
    const auto rows = read_csv(kSampleRows);
    if (rows.size() != 7) {
        ADD_FAILURE() << kSampleRows << ": expected a header and 6 rows";
        return s;
    }
    s.names = rows[0];
    for (std::size_t i = 1; i < rows.size(); ++i) {
        s.printed.push_back(rows[i]);
        s.result.blocks.push_back(record_of(s.names, rows[i]));
    }
    for (double t : {0.30, 0.35, 0.35}) {
        s.result.blocks.push_back(s.result.blocks.back());
        s.result.blocks.back().time = t;
    }
    s.result.final_block = 8;
    const auto geometry = read_csv(kSampleGeometry);
    for (std::size_t k = 0; k < kGeometryColumnTable.size() && k + 1 < geometry.size(); ++k) {
        EXPECT_EQ(geometry[k + 1][0], kGeometryColumnTable[k].name);
        s.result.geometry.*kGeometryColumnTable[k].field = value_of_printed(geometry[k + 1][1]);
    }
    using Severity = Diagnostic::Severity;
    s.result.diagnostics = {
        {Severity::warning, 0.4, 8, "rcs-on", "reaction control on: THED = 9.1 deg/s"},
        {Severity::warning, 0.1125, 2, "bridle-not-converged", "bridle iteration: 10 passes"},
        {Severity::fatal, 0.36, 9, "nan", "state is not finite: XDD = nan"},
    };
    return s;
}

// The manual's text of a block field as the writer must print it.
std::string expected_text(const std::string& name, const std::string& printed,
                          const PrintRecord& r) {
    if (name == "T" && printed == "0.000") return "0.0";  // the manual's page prints 0.0
    if (name == "RHO") return printed + "E 00";           // OCR lost the E: "0.65310 00"
    if (name == "CMQ") return "0.0";  // manual "-0.0": exact zeros print 0.0 (see report)
    if (name == "SPI") {
        char text[32];
        std::snprintf(text, sizeof text, "%.2f", r.decel_reference_area);
        return text;
    }
    return printed;
}

std::vector<std::string> listing_lines(const Case& c, const RunResult& result) {
    std::ostringstream out;
    write_listing(out, c, result);
    const std::string text = out.str();
    EXPECT_FALSE(text.empty());
    EXPECT_EQ(text.back(), '\n');
    std::vector<std::string> lines = split(text, '\n');
    lines.pop_back();  // after the last '\n'
    return lines;
}

std::size_t find_line(const std::vector<std::string>& lines, const std::string& text,
                      std::size_t from = 0) {
    for (std::size_t i = from; i < lines.size(); ++i) {
        if (lines[i] == text) return i;
    }
    ADD_FAILURE() << "line not found: [" << text << "]";
    return lines.size();
}

const std::vector<std::string> kHeadings{
    "\f         TIME      RANGE     HORVEL    HORACC    TOTACC    GAMMA     MACH NO   TENSION   "
    "PHI       QX        CA        CAP",
    "         TORQUE    ALTITUDE  VERTVEL   VERTACC   TOTACCP   GAMMAP    MACH NOP  DAMPING   "
    "PHID      QZ        CN        CNP",
    "         MASS      THETA     THEVEL    THEACC    AX-G      ALPHA     DY-PR     LTO       "
    "MU        QTHE      CM        CMP",
    "         MASSP     RANGEP    HORVELP   HORACCP   NOR-G     ALPHAP    DY-PRP    LT        "
    "MUD       QXP       CMQ       CMQP",
    "         IY        ALTITUDEP VERTVELP  VERTACCP  AX-GP     VELOCITY  DP        LTD       "
    "CHI       QZP       K         CAAP",
    "         IYP       THETAP    THEVELP   THEACCP   NOR-GP    VELOCITYP DENSITY   DCG       "
    "CHID      QTHEP     C         SP",
    "         LAMDA     A         B         PHI1      PHI2      ABAR      BBAR      NUP       "
    "APBAR     BPBAR     LOP       GUST VEL",
};

// What the writer prints from the manual's T = 0 row, checked by eye against
// the manual's page and FORMAT 51.
const std::vector<std::string> kFirstBlock{
    "            0.0       0.0      45.3      -4.9       9.9     -76."
    "0       0.6    3485.7      -4.6  -441099.  -0.72111   0.50000",
    "            0.0    6096.0    -181.9      -8.6       4.4     -76."
    "0       0.6       0.0       0.0    102249.   3.1111   -0.0000",
    "       90482.20     90.00       0.0      0.52     -0.88    166.0"
    "0  11474.61     15.24      0.02     227216.  0.4044   -0.0000",
    "        2408.055    -28.22     45.35     -1.26      0.50     -0."
    "00  11474.61     15.25       0.0     -3868.      0.0   -0.1000",
    "      24404760.    6200.8    -181.9      -4.2       0.4     187."
    "5      46.0       0.0     -14.0     15515.   557480.      1.4",
    "       566732.76    -76.00       0.0      0.00     -0.23    187."
    "45 0.6531E 00  108.50       0.0        -0.    875.63       2.80",
    "          18.64     -3.69     14.79      9.08     76.10     23.8"
    "8      8.06      0.00     68.12      0.00     68.12       0.0",
};

TEST(ListingWriter, GeometryPageAsBridlePrintsIt) {
    const Sample s = load_sample();
    const auto lines = listing_lines(sample_case(), s.result);
    ASSERT_GT(lines.size(), 12u);
    EXPECT_EQ(lines[0],
              "\f               SPACE SHUTTLE BOOSTER, MAIN PARACHUTE DEPLOYMENT "
              "THROUGH 1ST STAGE OF REEFING");
    EXPECT_EQ(lines[1], "");
    EXPECT_EQ(lines[2], "");
    EXPECT_EQ(lines[3],
              "          INITIAL VALUES, ENGINEERING UNITS ARE METRIC (METERS, NEWTON, SEC)");
    EXPECT_EQ(lines[4], "");
    EXPECT_EQ(lines[5],
              "         LH1       LH2       A1BAR     A2BAR     B1BAR     B2BAR     L1        L2  "
              "      DL        LO        BET1      BET2");
    EXPECT_EQ(lines[6],
              "         EPS1      EPS2      ETA1      ETA2      SIG1      SIG2      LAM1      LAM2"
              "      LAM0      NU        A0BAR     B0BAR");
    EXPECT_EQ(lines[7],
              "         KSPKB     KSPKH1    KSPKH2    T-INF     DT-INF    THEDU     THEDL     "
              "TORQUE    DT-VALVE  LS1       LS2       DLP");
    EXPECT_EQ(lines[8],
              "         LOP       LAMOP     NUP       APBAR     BPBAR     EPS1P     EPS2P     DT"
              "        KH1       KH2");
    EXPECT_EQ(lines[9], "");
    EXPECT_EQ(lines[10], "");
    const auto geometry = read_csv(kSampleGeometry);
    std::size_t k = 1;
    const std::size_t sizes[] = {12, 12, 12, 10};
    for (std::size_t row = 0; row < 4; ++row) {
        std::vector<std::string> expected;
        for (std::size_t n = 0; n < sizes[row]; ++n) expected.push_back(geometry[k++][1]);
        expect_fields(lines[11 + row], kFormat56[row], expected,
                      "geometry row " + std::to_string(row + 1));
    }
    EXPECT_EQ(lines[11],
              "         36.576     6.096   -12.192    24.384     1.981     1.981    "
              "12.352    24.464    36.576    25.198     9.230     4.645");
    EXPECT_EQ(lines[13],
              "         556571.   547271.   761421.      0.0     2.000     9.000     "
              "8.000       0.0     0.010    69.799    69.799    30.480");
}

TEST(ListingWriter, InputEchoAsTheManualPrintsIt) {
    const Sample s = load_sample();
    const auto lines = listing_lines(sample_case(), s.result);
    const std::size_t motor =
        find_line(lines, "         SHUTTLE ROCKET MOTOR     STANDARD EARTH ATMOSPHERE");
    ASSERT_LT(motor + 22, lines.size());
    EXPECT_EQ(lines[motor - 1], "");
    const std::vector<std::string> expected{
        "",
        "         MAIN PARACHUTE INFLATION TIME, TTI(16)",
        "",
        "                0.0     2.000    10.000    14.000    30.000    38.000  1000.000       0.0",
        "                0.0       0.0       0.0       0.0       0.0       0.0       0.0       0.0",
        "",
        "",
        "         MAIN PARACHUTE DRAG AREA, SSPI(16)",
        "",
        "              2.787   371.612   371.612  1114.836  1114.836  3307.347  3307.347       0.0",
        "                0.0       0.0       0.0       0.0       0.0       0.0       0.0       0.0",
        "",
        "          SPRING CONSTANT ARRAY, KKS(8)",
        "",
        "",
        "            437817.1  437817.1       0.0       0.0       0.0       0.0       0.0       "
        "0.0",
        "",
        "",
        "          SPRING CONSTANT TENSION ARRAY, TTENS(8)",
        "",
        "",
        "                 0.044482216.2       0.0       0.0       0.0       0.0       0.0       "
        "0.0",
        "",
        "",
    };
    for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_EQ(lines[motor + 1 + i], expected[i]) << "echo line " << i;
    }
}

// FORMAT 55's "SHUTTLE ROCKET MOTOR" is the 1973 program's literal, printed
// for any vehicle: the 1973 listing keeps it, the manual's prints a neutral
// label in its 20 columns, and the two listings differ in that line only.
TEST(ListingWriter, VehicleLineIsThe1973LiteralOnlyUnderThe1973Equations) {
    const Sample s = load_sample();
    std::ostringstream listing_1973, manual;
    write_listing(listing_1973, sample_case(), s.result, EquationSet::listing_1973);
    write_listing(manual, sample_case(), s.result, EquationSet::manual);
    const auto old_lines = split(listing_1973.str(), '\n');
    const auto new_lines = split(manual.str(), '\n');
    ASSERT_EQ(old_lines.size(), new_lines.size());
    std::vector<std::size_t> differing;
    for (std::size_t i = 0; i < old_lines.size(); ++i)
        if (old_lines[i] != new_lines[i]) differing.push_back(i);
    ASSERT_EQ(differing.size(), 1u);
    EXPECT_EQ(old_lines[differing[0]],
              "         SHUTTLE ROCKET MOTOR     STANDARD EARTH ATMOSPHERE");
    EXPECT_EQ(new_lines[differing[0]],
              "         ATMOSPHERE               STANDARD EARTH ATMOSPHERE");
    EXPECT_EQ(manual.str().find("ROCKET MOTOR"), std::string::npos);
    // The default is the 1973 listing (listing_lines() drops the empty
    // string after the last newline).
    const std::vector<std::string> expected(old_lines.begin(), old_lines.end() - 1);
    EXPECT_EQ(listing_lines(sample_case(), s.result), expected);
}

TEST(ListingWriter, AerodynamicPagesPadTheTablesToThe1973Size) {
    const Sample s = load_sample();
    const auto lines = listing_lines(sample_case(), s.result);
    const std::size_t aero = find_line(lines, "\f          AERODYNAMIC PARAMETERS");
    ASSERT_LT(aero + 30, lines.size());
    EXPECT_EQ(lines[aero + 3], "         FORBODY ANGLE OF ATTACK ARRAY, AALP(16) DEGREES");
    EXPECT_EQ(lines[aero + 6], "     0.0  45.000  80.000  90.000 110.000 135.000 180.000     0.0");
    EXPECT_EQ(lines[aero + 8], "     0.0     0.0     0.0     0.0     0.0     0.0     0.0     0.0");
    EXPECT_EQ(lines[aero + 11], "          MACH NUMBER ARRAY, AAM(8)");
    EXPECT_EQ(lines[aero + 14], "     0.0  10.000     0.0     0.0     0.0     0.0     0.0     0.0");
    const std::size_t cca = find_line(lines, "          FORBODY AXIAL COEF. ARRAY, CCA(8,16)");
    // 16 lines of 8 (2 per Mach row), a blank after each and one more at the end.
    const std::string cca_row = "  4.8500  2.3000 -0.6800 -1.0000 -1.2000 -1.1000 -0.5500     0.0";
    const std::string zeros = "     0.0     0.0     0.0     0.0     0.0     0.0     0.0     0.0";
    for (int i = 0; i < 16; ++i) {
        const std::size_t l = cca + 3 + 2 * i;
        EXPECT_EQ(lines[l], i == 0 || i == 2 ? cca_row : zeros) << "CCA line " << i;
        EXPECT_EQ(lines[l + 1], "") << "CCA line " << i;
    }
    EXPECT_EQ(lines[cca + 35], "");
    EXPECT_EQ(lines[cca + 36], "          FORBODY NORMAL COEF. ARRAY, CCN(8,16)");
    EXPECT_EQ(lines[cca + 39], "     0.0  8.5000 16.5000 17.0000 15.8000 10.0000     0.0     0.0");
    // New pages where the 1973 FORMATs have 1H1.
    int pages = 0;
    for (const std::string& l : lines) pages += !l.empty() && l[0] == '\f';
    EXPECT_EQ(pages, 1 + 4 + 2);  // geometry, 4 aero pages, 2 block pages
    find_line(lines, "\f          FORBODY PITCH MOM COEF. ARRAY, CCM(8,16)");
    find_line(lines, "\f          AFTBODY ANGLE OF ATTACK ARRAY, AALPP(16) DEGREE");
    find_line(lines, "\f          AFTBODY PITCH MOM COEF. ARRAY,CCMP(8,16)");
    find_line(lines, "          AFTBODY PITCH DAMPING COEF. ARRAY, CCMQP(8,16)");
}

TEST(ListingWriter, BlockHeadingsAsFormat50) {
    const Sample s = load_sample();
    const auto lines = listing_lines(sample_case(), s.result);
    const std::size_t first = find_line(lines, kHeadings[0]);
    ASSERT_LT(first + 10, lines.size());
    for (std::size_t row = 0; row < 7; ++row) EXPECT_EQ(lines[first + row], kHeadings[row]);
    EXPECT_EQ(lines[first + 7], "");
    EXPECT_EQ(lines[first + 8], "");
    EXPECT_EQ(lines[first + 9], "");
    EXPECT_EQ(lines[first + 10], kFirstBlock[0]);
    // Each heading starts 5 columns left of the end of the values under it.
    for (std::size_t row = 0; row < 7; ++row) {
        for (std::size_t col = 0; col < 12; ++col) {
            const std::size_t start = 9 + 10 * col + (row == 0);  // after the '\f'
            EXPECT_NE(lines[first + row][start], ' ') << "row " << row << " heading " << col;
            EXPECT_EQ(lines[first + row][start - 1], ' ');
        }
    }
}

TEST(ListingWriter, ManualBlocksInTheColumnsOfFormat51) {
    const Sample s = load_sample();
    const auto lines = listing_lines(sample_case(), s.result);
    std::size_t start = find_line(lines, kHeadings[0]) + 10;
    for (std::size_t b = 0; b < s.printed.size(); ++b) {
        ASSERT_LT(start + 7, lines.size());
        for (std::size_t row = 0; row < 7; ++row) {
            std::vector<std::string> expected;
            for (std::size_t k = 12 * row; k < 12 * row + 12; ++k) {
                expected.push_back(expected_text(s.names[k], s.printed[b][k], s.result.blocks[b]));
            }
            expect_fields(lines[start + row], kFormat51[row], expected,
                          "block " + std::to_string(b + 1) + " row " + std::to_string(row + 1));
        }
        EXPECT_EQ(lines[start + 7], "") << "block " << b + 1;
        start += 8;
        if (b == 1) start += 2;  // the non-convergence message after block 2
    }
}

TEST(ListingWriter, FirstBlockAsPrinted) {
    const Sample s = load_sample();
    const auto lines = listing_lines(sample_case(), s.result);
    const std::size_t first = find_line(lines, kHeadings[6]) + 4;
    ASSERT_LT(first + 7, lines.size());
    for (std::size_t row = 0; row < 7; ++row) EXPECT_EQ(lines[first + row], kFirstBlock[row]);
    EXPECT_EQ(lines[first + 7], "");
}

TEST(ListingWriter, NewPageAfterSixBlocksAndRunEndBeforeTheFinalBlock) {
    const Sample s = load_sample();
    const auto lines = listing_lines(sample_case(), s.result);
    std::vector<std::size_t> headings;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        if (lines[i] == kHeadings[0]) headings.push_back(i);
    }
    ASSERT_EQ(headings.size(), 2u);
    // The second heading follows the 6th block (T = 0.250) and its blank line.
    const std::string t025 = "          0.250";
    const std::string t030 = "          0.300";
    const std::string t035 = "          0.350";
    EXPECT_EQ(lines[headings[1] - 8].substr(0, 15), t025);
    EXPECT_EQ(lines[headings[1] - 1], "");
    EXPECT_EQ(lines[headings[1] + 10].substr(0, 15), t030);
    // Block 8, the diagnostic after it, then FORMAT 52 and the final block
    // on the same page.
    std::size_t l = headings[1] + 18;
    EXPECT_EQ(lines[l].substr(0, 15), t035);
    l += 8;
    EXPECT_EQ(lines[l], "  WARNING: reaction control on: THED = 9.1 deg/s");
    for (int i = 1; i <= 3; ++i) EXPECT_EQ(lines[l + i], "");
    EXPECT_EQ(lines[l + 4], "                   RUN ENDED BY CONSTRAINT");
    for (int i = 5; i <= 7; ++i) EXPECT_EQ(lines[l + i], "");
    EXPECT_EQ(lines[l + 8].substr(0, 15), t035);
    EXPECT_EQ(lines[l + 15], "");
    EXPECT_EQ(lines[l + 16], "  FATAL: state is not finite: XDD = nan");
    EXPECT_EQ(l + 17, lines.size());
}

TEST(ListingWriter, NonConvergenceIsPrintedAfterTheBlockItFollows) {
    const Sample s = load_sample();
    const auto lines = listing_lines(sample_case(), s.result);
    const std::size_t first = find_line(lines, kHeadings[0]) + 10;
    EXPECT_EQ(lines[first + 8].substr(0, 15), "          0.050");
    EXPECT_EQ(lines[first + 15], "");
    EXPECT_EQ(lines[first + 16], "                   ITERATION DOES NOT CONVERGE");
    EXPECT_EQ(lines[first + 17], "  (T = 0.1125 s)");
    EXPECT_EQ(lines[first + 18].substr(0, 15), "          0.100");
}

TEST(ListingWriter, EventsArePrintedAfterTheLastBlockAtOrBeforeTheirTime) {
    Sample s = load_sample();  // blocks every 0.05 s from T = 0
    s.result.events = {
        {0.0731234567, EventKind::riser_slack, "riser slack (LT < LT0): no tension", true},
        {0.1, EventKind::inflation_breakpoint, "inflation table corner TTI(2) = 0.1 s", false},
    };
    const auto lines = listing_lines(sample_case(), s.result);
    const std::size_t first = find_line(lines, kHeadings[0]) + 10;
    // Block T = 0.050 and its blank line, then the event at 0.0731...,
    // located: nine digits.
    EXPECT_EQ(lines[first + 8].substr(0, 15), "          0.050");
    const std::size_t slack =
        find_line(lines,
                  "  EVENT at T = 0.0731234567 s: riser-slack: riser slack (LT < LT0): "
                  "no tension");
    EXPECT_EQ(slack, first + 16);
    // Notes after one block in time order: the bridle diagnostic (0.1125 s,
    // printed after block 2 by its own count) comes after the event.
    EXPECT_EQ(lines[slack + 1], "                   ITERATION DOES NOT CONVERGE");
    EXPECT_EQ(lines[slack + 3].substr(0, 15), "          0.100");
    // At a block's own time: after that block, marked as found to one step.
    const std::size_t corner =
        find_line(lines,
                  "  EVENT at T = 0.1 s: inflation-breakpoint: inflation table corner TTI(2) = 0.1 "
                  "s (to one step)");
    EXPECT_EQ(lines[corner - 8].substr(0, 15), "          0.100");
}

TEST(ListingWriter, RunWithoutBlocksStillPrintsItsPages) {
    RunResult result;
    result.diagnostics.push_back(
        {Diagnostic::Severity::fatal, 0.0, 0, "bad-start", "initial state is not finite"});
    const auto lines = listing_lines(Case{}, result);
    ASSERT_GE(lines.size(), 11u);
    EXPECT_EQ(lines[0], "\f");
    EXPECT_EQ(lines[lines.size() - 5], kHeadings[6]);
    EXPECT_EQ(lines.back(), "  FATAL: initial state is not finite");
}

TEST(ListingWriter, UnprintableValuesFillTheirFieldWithAsterisks) {
    Sample s = load_sample();
    s.result.blocks.resize(1);
    s.result.final_block = -1;
    s.result.diagnostics.clear();
    s.result.blocks[0].riser_tension = std::numeric_limits<double>::quiet_NaN();
    s.result.blocks[0].pitch_inertia = 1.0e12;  // F9.0
    const auto lines = listing_lines(sample_case(), s.result);
    const std::size_t first = find_line(lines, kHeadings[6]) + 4;
    EXPECT_EQ(lines[first].substr(76, 9), "*********");
    EXPECT_EQ(lines[first + 4].substr(6, 9), "*********");
}

}  // namespace
}  // namespace paraload
