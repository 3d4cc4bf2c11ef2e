// Physical units for the case files: a value is a number in SI (m, kg, s, N,
// radians) or a string carrying its unit, "50 ft", "187.5 m/s", "-76 deg".
//
// Every input has a dimension; a unit of another dimension, or one not in the
// table, is refused. The factors are exact by definition: ft = 0.3048 m,
// in = 0.0254 m, lbm = 0.45359237 kg, lbf = 4.4482216152605 N,
// slug = lbf s^2/ft, kt = 1852/3600 m/s, deg = pi/180 rad, km = 1000 m,
// mm = 0.001 m, min = 60 s, ms = 0.001 s, km/h = 1000/3600 m/s. A value is
// converted as `number * factor` (one rounding), so "45 deg" gives the same
// double as the deck reader's 45 * (pi/180).
//
// Spellings: a product is written with "·", "*" or a blank ("N·s/m", "N*s/m",
// "N s/m"), a square with "²", "^2" or "2" ("kg·m²", "kg*m^2", "kg m2").
// Units are case-sensitive ("N", not "n"); "°" is deg and "°/s" deg/s.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace paraload {

enum class Dimension {
    dimensionless,
    length,           // m
    time,             // s
    speed,            // m/s
    mass,             // kg
    force,            // N
    stiffness,        // N/m
    damping,          // N·s/m
    angle,            // rad
    angular_rate,     // rad/s
    inertia,          // kg·m²
    area,             // m²
    torque,           // N·m
    mass_per_length,  // kg/m
};

struct Unit {
    std::string_view name;  // the usual spelling, "N·s/m"
    Dimension dimension;
    double factor;  // SI value of one unit
};

// Every unit known, in the order of the documentation's table.
const std::vector<Unit>& units();

// "length", "angular rate", "moment of inertia", ...
std::string_view dimension_name(Dimension d);

// The unit a bare number is read in ("m", "kg·m²"; "" for dimensionless).
std::string_view si_unit(Dimension d);

// The units accepted for a dimension, for messages: "m, ft, in, km or mm".
std::string unit_list(Dimension d);

// What a key of dimension `d` expects, for messages: `a length in m, ft, in, km or mm
// (such as "50 ft")`; `a number` when dimensionless.
std::string expected_quantity(Dimension d);

// The unit spelled `spelling` (after the spelling rules above), or nullptr.
const Unit* find_unit(std::string_view spelling);

// The outcome of reading a quantity: the SI value, or a message of the form
// `expected ..., found ...` (without the key's name).
struct QuantityResult {
    std::optional<double> si;
    std::string error;
};

// Reads "NUMBER UNIT" (blanks between them optional; the number as in C, a
// leading '+' allowed, finite) as a quantity of dimension `expected`.
QuantityResult parse_quantity(std::string_view text, Dimension expected);

// `value` given in the unit spelled `unit`, converted to SI.
QuantityResult convert_to_si(double value, std::string_view unit, Dimension expected);

}  // namespace paraload
