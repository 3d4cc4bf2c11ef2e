// Inputs by name: read, set and scale any input of a case by its path in
// the case file (input_schema()), with its unit. This is what a dispersion
// study and the Python module use:
//
//     Case c = ...;
//     set_input(c, "decelerator.mass", "2500 kg");
//     set_input(c, "initial.pitch", "-60 deg");          // or "-1.047 rad"
//     set_input(c, "initial.altitude", 6096.0);          // a number: SI (radians for angles)
//     set_input(c, "decelerator.inflation.area", std::vector<double>{2.8, 371.6, 371.6});
//     scale_input(c, "forebody.aero.axial", 1.05);        // +5 % on a whole table
//     scale_input(c, "decelerator.inflation.time", 0.9);  // the inflation 10 % faster
//     const double m = std::get<double>(get_input(c, "decelerator.mass"));
//     build_model(c, options);                            // validates the whole case
//
// Each call checks what it sets as a case file's reader does, with the same
// messages (finite, sign, plausible range, a table's abscissae increasing;
// a text with a unit of the input's dimension), and throws an InputError
// naming the path (`decelerator.inflation.area[3]`, elements from 1). A
// refused call leaves the case unchanged. Relations between inputs (a table's
// columns of one length, the bridle triangle, TTT after T, ...) are checked by
// validate_case(), which build_model() calls: set the inputs one by one, then
// build.
#pragma once

#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "paraload/case.hpp"
#include "paraload/input/input_error.hpp"
#include "paraload/input/schema.hpp"

namespace paraload {

// A coefficient table as rows: one row per Mach number, one value per angle.
using InputGrid = std::vector<std::vector<double>>;

// An input's value: a number in SI (an integer input as a double), a text,
// a table's column in SI, or a coefficient table's rows.
using InputValue = std::variant<double, std::string, std::vector<double>, InputGrid>;

// The value of the input at `path`. Throws InputError for an unknown path.
InputValue get_input(const Case& c, std::string_view path);

// A real or integer input from a number in SI (radians, rad/s for angles),
// a column from numbers in SI, a coefficient table from its rows (one per
// Mach number of the body's axis, each one value per angle of attack).
void set_input(Case& c, std::string_view path, double si);
void set_input(Case& c, std::string_view path, const std::vector<double>& si);
void set_input(Case& c, std::string_view path, const InputGrid& rows);

// From text: a quantity with its unit ("2500 kg", "-60 deg", "133 ft²"; a
// bare number only for a dimensionless input), a whole number for an
// integer input, the text itself for a text input.
void set_input(Case& c, std::string_view path, std::string_view text);
inline void set_input(Case& c, std::string_view path, const char* text) {
    set_input(c, path, std::string_view(text));
}

// A flag input (`decelerator.opening.stages[2].skipped`): true, or for a
// flag of two words its second (`fill_constant_to`: "peak"). get_input()
// and set_input() give and take the words; these the bool. A dispersion
// study draws flags through them.
bool get_flag(const Case& c, std::string_view path);
void set_flag(Case& c, std::string_view path, bool on);

// Multiplies every value of the input at `path` by `factor` (a real input,
// a table's column, every value of a coefficient table); checked as a set.
void scale_input(Case& c, std::string_view path, double factor);

}  // namespace paraload
