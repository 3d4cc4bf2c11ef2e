#include "paraload/io/deck/fortran_field.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace paraload {

namespace {

FortranField refuse(std::string reason) {
    return FortranField{std::nullopt, std::move(reason)};
}

bool is_digit(char c) {
    return c >= '0' && c <= '9';
}
bool is_exponent_letter(char c) {
    return c == 'E' || c == 'D' || c == 'e' || c == 'd';
}

std::string describe_character(char c) {
    if (c == '\t') return "a tab (cards have fixed columns: use blanks)";
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte > 0x7E) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "0x%02X", static_cast<unsigned>(byte));
        return std::string("the byte ") + buf + ", which is not part of a number";
    }
    return std::string("the character '") + c + "', which is not part of a number";
}

}  // namespace

FortranField parse_fortran_field(std::string_view text) {
    const auto first = text.find_first_not_of(' ');
    if (first == std::string_view::npos) return FortranField{0.0, {}};  // blank field = 0
    const auto last = text.find_last_not_of(' ');

    // The number rebuilt in a form std::from_chars reads.
    std::string mantissa;  // sign, digits and decimal point
    std::string exponent;  // sign and digits
    bool mantissa_sign = false;
    bool point = false;
    int mantissa_digits = 0;
    bool in_exponent = false;
    bool exponent_sign = false;
    int exponent_digits = 0;

    for (auto i = first; i <= last; ++i) {
        const char c = text[i];
        if (c == ' ') {
            return refuse(
                "a blank between non-blank characters (FORTRAN IV read blanks as zeros): remove "
                "the blank");
        }
        if (is_digit(c)) {
            if (in_exponent) {
                exponent += c;
                ++exponent_digits;
            } else {
                mantissa += c;
                ++mantissa_digits;
            }
        } else if (c == '.') {
            if (in_exponent) return refuse("a decimal point in the exponent");
            if (point) return refuse("a second decimal point");
            point = true;
            mantissa += c;
        } else if (c == '+' || c == '-') {
            if (in_exponent) {
                if (exponent_sign || exponent_digits > 0) return refuse("a second sign");
                exponent_sign = true;
                exponent += c;
            } else if (i == first) {
                mantissa_sign = true;
                mantissa += c;
            } else if (mantissa_digits > 0) {
                // FORTRAN's exponent without a letter: 2.5-3 = 2.5E-3.
                in_exponent = true;
                exponent_sign = true;
                exponent += c;
            } else if (mantissa_sign && !point) {
                return refuse("a second sign");
            } else {
                return refuse("a decimal point without digits");
            }
        } else if (is_exponent_letter(c)) {
            if (in_exponent) return refuse("a second exponent");
            if (mantissa_digits == 0) return refuse("an exponent without digits before it");
            in_exponent = true;
        } else {
            return refuse(describe_character(c));
        }
    }

    if (mantissa_digits == 0) {
        return refuse(point ? "a decimal point without digits" : "a sign without digits");
    }
    if (in_exponent && exponent_digits == 0) return refuse("an exponent without digits");

    if (last + 1 < text.size()) {
        // FORTRAN IV read the trailing blanks as zeros.
        if (in_exponent) {
            return refuse(
                "an exponent followed by blanks (FORTRAN IV read the trailing blanks as zeros of "
                "the exponent): right-justify the number");
        }
        if (!point) {
            std::string fortran_iv(text.substr(first));
            for (char& c : fortran_iv) {
                if (c == ' ') c = '0';
            }
            return refuse(
                "digits without a decimal point followed by blanks (FORTRAN IV read the trailing "
                "blanks as zeros: " +
                fortran_iv + "): right-justify the number or write \"" + mantissa + ".\"");
        }
    }

    std::string number = mantissa;
    if (number.front() == '+') number.erase(0, 1);  // from_chars takes no '+'
    if (in_exponent) {
        if (exponent.front() == '+') exponent.erase(0, 1);
        number += 'e';
        number += exponent;
    }
    double value = 0;
    const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), value);
    if (ec == std::errc::result_out_of_range) {
        const bool negative_exponent = in_exponent && exponent.front() == '-';
        return refuse(negative_exponent
                          ? "a value too small for a double (underflow): write 0. if 0 is meant"
                          : "a value too large for a double (overflow)");
    }
    if (ec != std::errc() || end != number.data() + number.size() || !std::isfinite(value)) {
        return refuse("a value that is not a finite number");
    }
    return FortranField{value, {}};
}

}  // namespace paraload
