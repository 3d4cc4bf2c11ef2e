#include "paraload/input/units.hpp"

#include <charconv>
#include <cmath>
#include <numbers>

#include "paraload/input/input_error.hpp"

namespace paraload {

namespace {

constexpr double kFoot = 0.3048;
constexpr double kInch = 0.0254;
constexpr double kPoundMass = 0.45359237;
constexpr double kPoundForce = 4.4482216152605;
constexpr double kSlug = kPoundForce / kFoot;  // lbf s^2/ft
constexpr double kKnot = 1852.0 / 3600.0;
constexpr double kDegree = std::numbers::pi / 180.0;

// Spelling -> unit: the canonical form of find_unit() ('*' for products, a
// digit for powers) of every unit.
struct Spelling {
    std::string_view canonical;
    std::size_t unit;  // index in units()
};

const std::vector<Spelling>& spellings() {
    static const std::vector<Spelling> s = {
        {"m", 0},         {"ft", 1},        {"in", 2},          {"s", 3},       {"m/s", 4},
        {"ft/s", 5},      {"kt", 6},        {"kg", 7},          {"lbm", 8},     {"slug", 9},
        {"N", 10},        {"lbf", 11},      {"N/m", 12},        {"lbf/ft", 13}, {"lbf/in", 14},
        {"N*s/m", 15},    {"lbf*s/ft", 16}, {"rad", 17},        {"deg", 18},    {"rad/s", 19},
        {"deg/s", 20},    {"kg*m2", 21},    {"slug*ft2", 22},   {"m2", 23},     {"ft2", 24},
        {"N*m", 25},      {"lbf*ft", 26},   {"ft*lbf", 26},     {"m*N", 25},    {"s*N/m", 15},
        {"s*lbf/ft", 16}, {"km", 27},       {"mm", 28},         {"min", 29},    {"ms", 30},
        {"km/h", 31},     {"\xC2\xB0", 18}, {"\xC2\xB0/s", 20}, {"kg/m", 32},   {"lbm/ft", 33},
        {"slug/ft", 34},
    };
    return s;
}

std::string quoted(std::string_view s) {
    return "\"" + clip(s) + "\"";
}

std::string_view trim(std::string_view s) {
    const auto first = s.find_first_not_of(" \t");
    if (first == std::string_view::npos) return {};
    const auto last = s.find_last_not_of(" \t");
    return s.substr(first, last - first + 1);
}

// The canonical spelling: products as '*', powers as a digit, no blanks.
std::string canonical(std::string_view unit) {
    std::string out;
    bool separator = false;
    for (std::size_t i = 0; i < unit.size(); ++i) {
        const char c = unit[i];
        const std::string_view rest = unit.substr(i);
        if (c == ' ' || c == '\t' || c == '*') {
            separator = true;
            continue;
        }
        if (rest.starts_with("\xC2\xB7") || rest.starts_with("\xE2\x8B\x85")) {  // · or ⋅
            separator = true;
            i += rest.starts_with("\xC2\xB7") ? 1 : 2;
            continue;
        }
        if (c == '^') continue;              // m^2 -> m2
        if (rest.starts_with("\xC2\xB2")) {  // ²
            out += '2';
            ++i;
            separator = false;
            continue;
        }
        if (c == '/') {
            out += '/';
            separator = false;
            continue;
        }
        if (separator && !out.empty() && out.back() != '/') out += '*';
        separator = false;
        out += c;
    }
    return out;
}

std::string example(Dimension d) {
    switch (d) {
        case Dimension::dimensionless:
            return "0.5";
        case Dimension::length:
            return "50 ft";
        case Dimension::time:
            return "2 s";
        case Dimension::speed:
            return "615 ft/s";
        case Dimension::mass:
            return "6200 slug";
        case Dimension::force:
            return "1000 lbf";
        case Dimension::stiffness:
            return "100000 lbf/ft";
        case Dimension::damping:
            return "60 lbf·s/ft";
        case Dimension::angle:
            return "45 deg";
        case Dimension::angular_rate:
            return "9 deg/s";
        case Dimension::inertia:
            return "418000 slug·ft²";
        case Dimension::area:
            return "133 ft²";
        case Dimension::torque:
            return "1000 lbf·ft";
        case Dimension::mass_per_length:
            return "0.02 slug/ft";
    }
    return {};
}

std::string expected_text(Dimension d) {
    return "expected " + expected_quantity(d);
}

}  // namespace

std::string expected_quantity(Dimension d) {
    if (d == Dimension::dimensionless) return "a number";
    return std::string(dimension_name(d)) + " in " + unit_list(d) + " (such as \"" + example(d) +
           "\")";
}

const std::vector<Unit>& units() {
    static const std::vector<Unit> u = {
        {"m", Dimension::length, 1.0},
        {"ft", Dimension::length, kFoot},
        {"in", Dimension::length, kInch},
        {"s", Dimension::time, 1.0},
        {"m/s", Dimension::speed, 1.0},
        {"ft/s", Dimension::speed, kFoot},
        {"kt", Dimension::speed, kKnot},
        {"kg", Dimension::mass, 1.0},
        {"lbm", Dimension::mass, kPoundMass},
        {"slug", Dimension::mass, kSlug},
        {"N", Dimension::force, 1.0},
        {"lbf", Dimension::force, kPoundForce},
        {"N/m", Dimension::stiffness, 1.0},
        {"lbf/ft", Dimension::stiffness, kPoundForce / kFoot},
        {"lbf/in", Dimension::stiffness, kPoundForce / kInch},
        {"N·s/m", Dimension::damping, 1.0},
        {"lbf·s/ft", Dimension::damping, kPoundForce / kFoot},
        {"rad", Dimension::angle, 1.0},
        {"deg", Dimension::angle, kDegree},
        {"rad/s", Dimension::angular_rate, 1.0},
        {"deg/s", Dimension::angular_rate, kDegree},
        {"kg·m²", Dimension::inertia, 1.0},
        {"slug·ft²", Dimension::inertia, kSlug * kFoot * kFoot},
        {"m²", Dimension::area, 1.0},
        {"ft²", Dimension::area, kFoot * kFoot},
        {"N·m", Dimension::torque, 1.0},
        {"lbf·ft", Dimension::torque, kPoundForce * kFoot},
        {"km", Dimension::length, 1000.0},
        {"mm", Dimension::length, 0.001},
        {"min", Dimension::time, 60.0},
        {"ms", Dimension::time, 0.001},
        {"km/h", Dimension::speed, 1000.0 / 3600.0},
        {"kg/m", Dimension::mass_per_length, 1.0},
        {"lbm/ft", Dimension::mass_per_length, kPoundMass / kFoot},
        {"slug/ft", Dimension::mass_per_length, kSlug / kFoot},
    };
    return u;
}

std::string_view dimension_name(Dimension d) {
    switch (d) {
        case Dimension::dimensionless:
            return "a number";
        case Dimension::length:
            return "a length";
        case Dimension::time:
            return "a time";
        case Dimension::speed:
            return "a speed";
        case Dimension::mass:
            return "a mass";
        case Dimension::force:
            return "a force";
        case Dimension::stiffness:
            return "a stiffness";
        case Dimension::damping:
            return "a damping coefficient";
        case Dimension::angle:
            return "an angle";
        case Dimension::angular_rate:
            return "an angular rate";
        case Dimension::inertia:
            return "a moment of inertia";
        case Dimension::area:
            return "an area";
        case Dimension::torque:
            return "a torque";
        case Dimension::mass_per_length:
            return "a mass per length";
    }
    return {};
}

std::string_view si_unit(Dimension d) {
    for (const auto& u : units())
        if (u.dimension == d && u.factor == 1.0) return u.name;
    return {};
}

std::string unit_list(Dimension d) {
    std::vector<std::string_view> names;
    for (const auto& u : units())
        if (u.dimension == d) names.push_back(u.name);
    if (names.empty()) return "no unit";
    std::string s;
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (i > 0) s += i + 1 == names.size() ? " or " : ", ";
        s += names[i];
    }
    return s;
}

const Unit* find_unit(std::string_view spelling) {
    const std::string c = canonical(trim(spelling));
    for (const auto& s : spellings())
        if (s.canonical == c) return &units()[s.unit];
    return nullptr;
}

QuantityResult convert_to_si(double value, std::string_view unit, Dimension expected) {
    const Unit* u = find_unit(unit);
    if (u == nullptr) {
        return {std::nullopt,
                expected_text(expected) + ", found the unknown unit " + quoted(trim(unit))};
    }
    if (u->dimension != expected) {
        return {std::nullopt, expected_text(expected) + ", found the unit " + quoted(trim(unit)) +
                                  ", which is " + std::string(dimension_name(u->dimension))};
    }
    return {value * u->factor, {}};
}

QuantityResult parse_quantity(std::string_view text, Dimension expected) {
    const std::string_view t = trim(text);
    std::string_view number = t;
    if (number.starts_with('+')) number.remove_prefix(1);
    double value = 0;
    const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), value);
    const bool no_number = ec == std::errc::invalid_argument || end == number.data();
    if (expected == Dimension::dimensionless) {
        return {std::nullopt,
                "expected a number (without quotes: this quantity has no unit), "
                "found the string " +
                    quoted(text)};
    }
    if (no_number) {
        return {std::nullopt, expected_text(expected) + ", found " + quoted(text) +
                                  ", which does not start with a number"};
    }
    if (ec == std::errc::result_out_of_range || !std::isfinite(value)) {
        return {std::nullopt, expected_text(expected) + ", found " + quoted(text) +
                                  ", whose number is not finite"};
    }
    const std::string_view unit =
        trim(number.substr(static_cast<std::size_t>(end - number.data())));
    if (unit.empty()) {
        if (expected == Dimension::angle || expected == Dimension::angular_rate) {
            // Angles always carry their unit (a case file refuses bare numbers).
            const std::string n(trim(text));
            const bool rate = expected == Dimension::angular_rate;
            return {std::nullopt, expected_text(expected) + ", found " + quoted(text) +
                                      " without a unit (write \"" + clip(n) +
                                      (rate ? " deg/s\" or \"" : " deg\" or \"") + clip(n) +
                                      (rate ? " rad/s\")" : " rad\")")};
        }
        return {std::nullopt, expected_text(expected) + ", found " + quoted(text) +
                                  " without a unit (write a bare number, without quotes, for " +
                                  std::string(si_unit(expected)) + ")"};
    }
    auto r = convert_to_si(value, unit, expected);
    if (!r.si) {
        // Name the whole value, then what is wrong with its unit.
        const Unit* u = find_unit(unit);
        r.error = expected_text(expected) + ", found " + quoted(text) +
                  (u == nullptr ? ", whose unit " + quoted(unit) + " is unknown"
                                : ", which is " + std::string(dimension_name(u->dimension)));
    }
    return r;
}

}  // namespace paraload
