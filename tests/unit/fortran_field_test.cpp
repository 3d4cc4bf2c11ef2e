#include "paraload/io/deck/fortran_field.hpp"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

namespace paraload {
namespace {

double accepted(const std::string& text) {
    const auto f = parse_fortran_field(text);
    EXPECT_TRUE(f.ok()) << '"' << text << "\": " << f.reason;
    EXPECT_TRUE(f.reason.empty()) << text;
    return f.value.value_or(std::nan(""));
}

std::string refused(const std::string& text) {
    const auto f = parse_fortran_field(text);
    EXPECT_FALSE(f.ok()) << '"' << text << "\" read as " << f.value.value_or(0);
    return f.reason;
}

TEST(FortranField, BlankFieldIsZero) {
    EXPECT_EQ(accepted("          "), 0.0);
    EXPECT_EQ(accepted(""), 0.0);
}

TEST(FortranField, RightJustifiedIntegerIsItsDigits) {
    EXPECT_EQ(accepted("      1234"), 1234.0);
    EXPECT_EQ(accepted("1234567890"), 1234567890.0);
    EXPECT_EQ(accepted("        -7"), -7.0);
}

TEST(FortranField, DecimalForms) {
    EXPECT_EQ(accepted("    0.025 "), 0.025);  // trailing blanks after a decimal point are harmless
    EXPECT_EQ(accepted("     1000."), 1000.0);
    EXPECT_EQ(accepted("       .5"), 0.5);
    EXPECT_EQ(accepted("   .5     "), 0.5);
    EXPECT_EQ(accepted("  +12.25"), 12.25);
    EXPECT_EQ(accepted("44482216.2"), 44482216.2);
    EXPECT_EQ(accepted("1.        "), 1.0);  // the end card's field
}

TEST(FortranField, NegativeZeroKeepsItsSign) {
    const double v = accepted("       -0.");
    EXPECT_EQ(v, 0.0);
    EXPECT_TRUE(std::signbit(v));
}

TEST(FortranField, Exponents) {
    EXPECT_EQ(accepted("  -1.5E+03"), -1500.0);
    EXPECT_EQ(accepted("    1.0E12"), 1.0e12);
    EXPECT_EQ(accepted("   1.0D+03"), 1000.0);
    EXPECT_EQ(accepted("      1.D2"), 100.0);
    EXPECT_EQ(accepted("      1.E1"), 10.0);
    EXPECT_EQ(accepted("    1.5e-2"), 0.015);
    EXPECT_EQ(accepted("      25E2"), 2500.0);
}

TEST(FortranField, SignedExponentWithoutLetter) {
    EXPECT_EQ(accepted("     2.5-3"), 2.5e-3);
    EXPECT_EQ(accepted("     2.5+3"), 2500.0);
    EXPECT_EQ(accepted("      25-3"), 0.025);
    EXPECT_EQ(accepted("    -2.5-3"), -2.5e-3);
}

TEST(FortranField, RefusesLetters) {
    EXPECT_EQ(refused("     0.O25"), "the character 'O', which is not part of a number");
    EXPECT_EQ(refused("      12,5"), "the character ',', which is not part of a number");
    EXPECT_EQ(refused("     1.0X3"), "the character 'X', which is not part of a number");
}

TEST(FortranField, RefusesTabsAndControlCharacters) {
    EXPECT_EQ(refused("\t9."), "a tab (cards have fixed columns: use blanks)");
    EXPECT_EQ(refused("    \x01"
                      "1.0"),
              "the byte 0x01, which is not part of a number");
}

TEST(FortranField, RefusesSecondDecimalPoint) {
    EXPECT_EQ(refused("  12.356.1"), "a second decimal point");
    EXPECT_EQ(refused("    1.0E.5"), "a decimal point in the exponent");
}

TEST(FortranField, RefusesSecondSign) {
    EXPECT_EQ(refused("      +-5."), "a second sign");
    EXPECT_EQ(refused("   1.0E+-3"), "a second sign");
    EXPECT_EQ(refused("     1-2-3"), "a second sign");
}

TEST(FortranField, RefusesSecondExponent) {
    EXPECT_EQ(refused("    1.E2E3"), "a second exponent");
    EXPECT_EQ(refused("    1.-2E3"), "a second exponent");
}

TEST(FortranField, RefusesEmbeddedBlank) {
    const std::string why =
        "a blank between non-blank characters (FORTRAN IV read blanks as zeros): remove the "
        "blank";
    EXPECT_EQ(refused(" 1459 390."), why);
    EXPECT_EQ(refused("    - 1.5"), why);
    EXPECT_EQ(refused("   1.0 E3"), why);
}

TEST(FortranField, RefusesLeftJustifiedInteger) {
    EXPECT_EQ(refused("5         "),
              "digits without a decimal point followed by blanks (FORTRAN IV read the trailing "
              "blanks as zeros: 5000000000): right-justify the number or write \"5.\"");
    EXPECT_EQ(refused("  -12     "),
              "digits without a decimal point followed by blanks (FORTRAN IV read the trailing "
              "blanks as zeros: -1200000): right-justify the number or write \"-12.\"");
}

TEST(FortranField, RefusesLeftJustifiedExponent) {
    EXPECT_EQ(refused("1.E1      "),
              "an exponent followed by blanks (FORTRAN IV read the trailing blanks as zeros of "
              "the exponent): right-justify the number");
}

TEST(FortranField, RefusesSignOrExponentWithoutDigits) {
    EXPECT_EQ(refused("         -"), "a sign without digits");
    EXPECT_EQ(refused("         +"), "a sign without digits");
    EXPECT_EQ(refused("         ."), "a decimal point without digits");
    EXPECT_EQ(refused("        -."), "a decimal point without digits");
    EXPECT_EQ(refused("  46.025E+"), "an exponent without digits");
    EXPECT_EQ(refused("     46.0E"), "an exponent without digits");
    EXPECT_EQ(refused("      1.0-"), "an exponent without digits");
    EXPECT_EQ(refused("        E5"), "an exponent without digits before it");
}

TEST(FortranField, RefusesValuesOutOfRange) {
    EXPECT_EQ(refused("   1.0E999"), "a value too large for a double (overflow)");
    EXPECT_EQ(refused("  1.0E-999"),
              "a value too small for a double (underflow): write 0. if 0 is meant");
}

}  // namespace
}  // namespace paraload
