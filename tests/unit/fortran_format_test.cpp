// The 1973 printer's Fw.d and Ew.d fields, checked against values the
// manual's sample pages print.
#include "paraload/io/output/fortran_format.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace paraload {
namespace {

TEST(FortranFormat, FieldsFromTheManualsFirstBlock) {
    EXPECT_EQ(fortran_f(-441099.3, 9, 0), " -441099.");   // QX
    EXPECT_EQ(fortran_f(-0.72111, 8, 5), "-0.72111");     // CA
    EXPECT_EQ(fortran_f(0.5, 8, 5), " 0.50000");          // CAP
    EXPECT_EQ(fortran_f(3485.7, 9, 1), "   3485.7");      // TENSION
    EXPECT_EQ(fortran_f(90482.2, 8, 2), "90482.20");      // MASS
    EXPECT_EQ(fortran_f(11474.61, 8, 2), "11474.61");     // DY-PR
    EXPECT_EQ(fortran_f(2408.055, 9, 3), " 2408.055");    // MASSP
    EXPECT_EQ(fortran_f(24404760.0, 9, 0), "24404760.");  // IY
    EXPECT_EQ(fortran_f(566732.76, 9, 2), "566732.76");   // IYP
    EXPECT_EQ(fortran_f(227216.4, 10, 0), "   227216.");  // QTHE, F10.0
    EXPECT_EQ(fortran_f(-0.1, 8, 4), " -0.1000");         // CMQP
    EXPECT_EQ(fortran_f(46.025, 8, 1), "    46.0");       // DP
}

TEST(FortranFormat, ExactZeroPrintsZeroPointZeroInEveryField) {
    EXPECT_EQ(fortran_f(0.0, 8, 3), "     0.0");     // TIME at T = 0
    EXPECT_EQ(fortran_f(0.0, 9, 1), "      0.0");    // RANGE
    EXPECT_EQ(fortran_f(0.0, 10, 3), "       0.0");  // echo, F10.3
    EXPECT_EQ(fortran_f(0.0, 10, 1), "       0.0");  // KKS echo, F10.1
    EXPECT_EQ(fortran_f(0.0, 8, 4), "     0.0");
    EXPECT_EQ(fortran_f(0.0, 9, 0), "      0.0");
    EXPECT_EQ(fortran_e(0.0, 10, 4), "       0.0");
}

TEST(FortranFormat, NegativeZeroPrintsAsZero) {
    EXPECT_EQ(fortran_f(-0.0, 8, 3), "     0.0");
    EXPECT_EQ(fortran_f(-0.0, 9, 0), "      0.0");
    EXPECT_EQ(fortran_f(-0.0, 8, 4), "     0.0");
    EXPECT_EQ(fortran_e(-0.0, 10, 4), "       0.0");
}

TEST(FortranFormat, TinyNonzeroValuesKeepTheirSign) {
    EXPECT_EQ(fortran_f(-1e-9, 8, 4), " -0.0000");   // CNP at T = 0
    EXPECT_EQ(fortran_f(-0.3, 9, 0), "      -0.");   // QTHEP at T = 0
    EXPECT_EQ(fortran_f(-0.004, 8, 2), "   -0.00");  // ALPHAP at T = 0
    EXPECT_EQ(fortran_f(1e-9, 8, 3), "   0.000");    // NUP in the geometry block
    EXPECT_EQ(fortran_f(1e-9, 8, 2), "    0.00");
    EXPECT_EQ(fortran_f(0.3, 9, 0), "       0.");
}

TEST(FortranFormat, FixedZeroDecimalsHasATrailingPoint) {
    EXPECT_EQ(fortran_f(102249.0, 9, 0), "  102249.");
    EXPECT_EQ(fortran_f(556571.4, 9, 0), "  556571.");
    EXPECT_EQ(fortran_f(45.6, 9, 0), "      46.");
    EXPECT_EQ(fortran_f(-65781.2, 9, 0), "  -65781.");
}

TEST(FortranFormat, RoundsToTheFieldsDecimals) {
    EXPECT_EQ(fortran_f(187.452, 8, 1), "   187.5");
    EXPECT_EQ(fortran_f(187.452, 9, 2), "   187.45");
    EXPECT_EQ(fortran_f(9.99996, 8, 4), " 10.0000");
    EXPECT_EQ(fortran_f(-76.0000001, 8, 2), "  -76.00");
}

TEST(FortranFormat, LeadingZeroIsDroppedOnlyWhenItDoesNotFit) {
    EXPECT_EQ(fortran_f(-0.72111, 8, 5), "-0.72111");
    EXPECT_EQ(fortran_f(-0.5, 7, 5), "-.50000");
    EXPECT_EQ(fortran_f(0.5, 6, 5), ".50000");
    EXPECT_EQ(fortran_f(-0.5, 6, 5), "******");
}

TEST(FortranFormat, OverflowPrintsAsterisks) {
    EXPECT_EQ(fortran_f(123456789.0, 8, 1), "********");
    EXPECT_EQ(fortran_f(-12345678.0, 9, 0), "*********");
    EXPECT_EQ(fortran_f(99999.996, 8, 2), "********");  // rounds to 100000.00
    EXPECT_EQ(fortran_f(1e300, 10, 3), "**********");
    EXPECT_EQ(fortran_f(-1e300, 8, 0), "********");
    EXPECT_EQ(fortran_f(12345678.0, 9, 0), "12345678.");  // exactly fits
    EXPECT_EQ(fortran_e(-0.6531, 9, 4), "*********");
}

TEST(FortranFormat, NanAndInfinityPrintAsAsterisks) {
    const double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(fortran_f(nan, 9, 2), "*********");
    EXPECT_EQ(fortran_f(inf, 8, 1), "********");
    EXPECT_EQ(fortran_f(-inf, 8, 1), "********");
    EXPECT_EQ(fortran_e(nan, 10, 4), "**********");
    EXPECT_EQ(fortran_e(-inf, 10, 4), "**********");
}

TEST(FortranFormat, ExponentFieldAsTheManualPrintsDensity) {
    EXPECT_EQ(fortran_e(0.65310, 10, 4), "0.6531E 00");  // DENSITY at T = 0
    EXPECT_EQ(fortran_e(0.65380, 10, 4), "0.6538E 00");
    EXPECT_EQ(fortran_e(0.065310, 10, 4), "0.6531E-01");
    EXPECT_EQ(fortran_e(1.225, 10, 4), "0.1225E 01");
    EXPECT_EQ(fortran_e(6531.0, 10, 4), "0.6531E 04");
    EXPECT_EQ(fortran_e(0.99996, 10, 4), "0.1000E 01");  // carry into the exponent
    EXPECT_EQ(fortran_e(-0.6531, 10, 4), "-.6531E 00");  // no room for the 0
    EXPECT_EQ(fortran_e(-0.6531, 11, 4), "-0.6531E 00");
    EXPECT_EQ(fortran_e(0.6531, 12, 4), "  0.6531E 00");
    EXPECT_EQ(fortran_e(1e-120, 10, 4), "0.1000-119");  // three-digit exponent
    EXPECT_EQ(fortran_e(2.5e200, 10, 4), "0.2500+201");
}

TEST(FortranFormat, RejectsFieldsThatAreNotFortran) {
    EXPECT_THROW(fortran_f(1.0, 0, 0), std::invalid_argument);
    EXPECT_THROW(fortran_f(1.0, 8, -1), std::invalid_argument);
    EXPECT_THROW(fortran_e(1.0, 10, 0), std::invalid_argument);
}

TEST(FortranFormat, RecordFollowsTheEditList) {
    const std::vector<double> v{0.0, 2.3, 45.1};
    // 8X gives the carriage-control blank and 7 printed blanks.
    EXPECT_EQ(fortran_record("8X,F8.3,1X,2(F9.1,1X)", v), "             0.0       2.3      45.1 ");
    EXPECT_EQ(fortran_record("1X,3F8.3", v), "      0.0   2.300  45.100");
    // Nested groups and lower-case descriptors.
    EXPECT_EQ(fortran_record("2(1x,2(f4.1))", std::vector<double>{1, 2, 3, 4}),
              "  1.0 2.0  3.0 4.0");
}

TEST(FortranFormat, RecordStopsAtTheFirstFieldWithoutAValue) {
    // FORMAT 56's last row: 10 values for 12 fields; the 1X after KH2 is
    // written, the rest is not.
    const std::vector<double> v{1, 2, 3};
    EXPECT_EQ(fortran_record("2(F4.1,2X),4(F5.0,1X)", v), " 1.0   2.0     3. ");
    EXPECT_EQ(fortran_record("3X,F4.1", std::vector<double>{}), "   ");
}

TEST(FortranFormat, RecordRejectsBadListsAndSurplusValues) {
    const std::vector<double> v{1, 2};
    EXPECT_THROW(fortran_record("F8.3", v), std::length_error);
    EXPECT_THROW(fortran_record("8X,F8", v), std::invalid_argument);
    EXPECT_THROW(fortran_record("2(F8.3", v), std::invalid_argument);
    EXPECT_THROW(fortran_record("F8.3)", v), std::invalid_argument);
    EXPECT_THROW(fortran_record("I5", v), std::invalid_argument);
    EXPECT_THROW(fortran_record("F8.3,", v), std::invalid_argument);
}

// The old formatter (printf's %.*f, then the FORTRAN rules), kept here as the
// reference the fast path of fortran_f is checked against.
std::string reference_f(double v, int width, int decimals) {
    if (v == 0.0) return std::string(static_cast<std::size_t>(width) - 3, ' ') + "0.0";
    if (std::fabs(v) >= std::pow(10.0, width)) return std::string(width, '*');
    char buffer[128];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, std::fabs(v));
    std::string digits = buffer;
    if (decimals == 0) digits += '.';
    const std::string sign = std::signbit(v) ? "-" : "";
    std::string text = sign + digits;
    if (static_cast<int>(text.size()) > width && decimals > 0 && digits.starts_with("0.")) {
        text = sign + digits.substr(1);
    }
    if (static_cast<int>(text.size()) > width) return std::string(width, '*');
    return std::string(static_cast<std::size_t>(width) - text.size(), ' ') + text;
}

TEST(FortranFormat, FixedFieldsRoundExactlyAsPrintfDoes) {
    std::mt19937_64 random(20261213);
    std::uniform_real_distribution<double> exponent(-9.0, 12.0), unit(0.0, 1.0);
    std::uniform_int_distribution<int> decimals(0, 12), width(1, 24);
    long compared = 0;
    for (int i = 0; i < 200000; ++i) {
        const int d = decimals(random);
        double v = std::pow(10.0, exponent(random)) * (unit(random) < 0.5 ? -1 : 1);
        // Every fourth value an exact tie or a near tie at the field's last
        // digit: the cases a shortcut through v * 10^d could get wrong.
        if (i % 4 == 0) {
            const double half_units = std::floor(std::fabs(v) * std::pow(10.0, d)) + 0.5;
            v = std::copysign(half_units / std::pow(10.0, d), v);
            if (i % 8 == 0) v = std::nextafter(v, i % 16 == 0 ? 0.0 : 2 * v);
        }
        const int w = i % 3 == 0 ? 24 : width(random);
        ASSERT_EQ(fortran_f(v, w, d), reference_f(v, w, d))
            << std::hexfloat << v << " F" << w << "." << d;
        ++compared;
    }
    // Exact ties that printf rounds to even and a product that lands on .5.
    for (double v :
         {0.125, 0.375, 2.5, 3.5, 1.0005, 1234.5, 0.45, 1e15 + 0.5, 4503599627370495.5}) {
        for (int d = 0; d <= 4; ++d) EXPECT_EQ(fortran_f(v, 24, d), reference_f(v, 24, d)) << v;
    }
    EXPECT_EQ(compared, 200000);
}

}  // namespace
}  // namespace paraload
