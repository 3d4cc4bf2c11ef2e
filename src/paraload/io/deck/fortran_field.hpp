// One numeric field of a 1973 card deck, read as FORTRAN's F10.0 reads it,
// except that every form a FORTRAN IV compiler and a modern one would read
// differently is refused.
//
// Accepted: a blank field (0); leading blanks; a sign; digits with or without
// a decimal point (without one, F10.0 takes the digits as the integer value);
// an exponent written with E or D (either case) or FORTRAN's signed exponent
// without a letter (`2.5-3` = 2.5e-3).
//
// Refused, with the reason: any other character, a second decimal point, a
// second sign, a second exponent, a decimal point in the exponent, a blank
// between non-blank characters, digits without a decimal point (or an
// exponent) followed by blanks inside the field (FORTRAN IV read blanks as
// zeros, so `5         ` meant 5000000000), a sign, decimal point or exponent
// without digits, and a value outside the range of a double.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace paraload {

struct FortranField {
    std::optional<double> value;  // set when the field is a number
    std::string reason;           // why it is not, when value is empty

    bool ok() const { return value.has_value(); }
};

// Parses the text of one field: all its columns (10 for F10.0; the deck reader
// pads a short card with blanks before cutting it into fields). The reason,
// when the field is refused, is a phrase such as "a second decimal point", to
// follow `found "<the field>": ` in a message.
FortranField parse_fortran_field(std::string_view text);

}  // namespace paraload
