// The 1973 printer's numeric edit descriptors, as the manual's pages show
// them: Fw.d and Ew.d fields, and whole records written with an edit list of
// such fields and blanks (nX), so that a FORMAT statement of the listing can be
// copied here as it stands.
//
// Rules (every one is taken from the manual's sample pages):
// - the value is right-justified in its field;
// - an exact zero, 0.0 or -0.0, prints as "0.0" whatever the field
//   (T = 0 prints "0.0" in F8.3, RANGE "0.0" in F9.1, the echo "0.0" in F10.3);
// - any other value keeps its sign even when it rounds to zero
//   (CNP "-0.0000" in F8.4, QTHEP "-0." in F9.0);
// - Fw.0 prints a trailing point ("-441099.");
// - the digit 0 before the point is printed when the field has room for it
//   ("-0.72111" in F8.5) and dropped when it has not (F7.5 of -0.5: "-.50000");
// - Ew.d prints a mantissa 0.d...d and a two-digit exponent whose sign is a
//   blank when it is positive ("0.6531E 00", "0.6531E-01"); an exponent of
//   three digits takes the place of the E ("0.1000+100");
// - a value that does not fit, NaN and infinities print as `width` asterisks.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace paraload {

// Fw.d. Throws std::invalid_argument when width < 1 or decimals < 0.
std::string fortran_f(double v, int width, int decimals);

// Ew.d. Throws std::invalid_argument when width < 1 or decimals < 1.
std::string fortran_e(double v, int width, int decimals);

// One record written with a FORTRAN edit list made of nX, Fw.d, Ew.d, repeat
// counts (8F10.3) and repeated groups (8(F9.1,1X), which may nest), e.g.
// "8X,F8.3,1X,8(F9.1,1X),F9.0,2X,2(F8.5,2X)". No slashes, no literals.
//
// As in FORTRAN, writing stops at the first F or E descriptor for which no
// value is left (so trailing blanks of the list are written only when every
// descriptor before them had a value). The result includes the carriage-
// control column (the first character) exactly as FORTRAN builds the record.
// Throws std::invalid_argument for an edit list it cannot read and
// std::length_error when there are more values than F/E descriptors.
std::string fortran_record(std::string_view edit_list, std::span<const double> values);

struct FortranEditItem {
    char kind;  // 'X' (one blank), 'F' or 'E'
    int width = 0;
    int decimals = 0;
};

// An edit list read once and used for many records (the listing writes
// thousands with a handful of lists): write(values) == fortran_record(text,
// values), with the same exceptions (std::invalid_argument from the
// constructor).
class FortranEditList {
  public:
    explicit FortranEditList(std::string_view edit_list);
    std::string write(std::span<const double> values) const;
    // Appends the record to `record` (no allocation when it has room).
    void append(std::string& record, std::span<const double> values) const;

  private:
    std::string text_;
    std::vector<FortranEditItem> items_;
};

}  // namespace paraload
