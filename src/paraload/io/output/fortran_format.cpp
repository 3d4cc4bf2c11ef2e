#include "paraload/io/output/fortran_format.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <vector>

namespace paraload {
namespace {

std::string asterisks(int width) {
    return std::string(static_cast<std::size_t>(width), '*');
}

std::string right_justify(const std::string& text, int width) {
    if (static_cast<int>(text.size()) > width) return asterisks(width);
    return std::string(static_cast<std::size_t>(width) - text.size(), ' ') + text;
}

// "0.0" for an exact zero of either sign, when the field can hold it.
bool is_printed_as_zero(double v, int width) {
    return v == 0.0 && width >= 3;
}

}  // namespace

std::string fortran_f(double v, int width, int decimals) {
    if (width < 1 || decimals < 0) {
        throw std::invalid_argument("fortran_f: field F" + std::to_string(width) + "." +
                                    std::to_string(decimals) + " is not a FORTRAN field");
    }
    if (!std::isfinite(v)) return asterisks(width);
    if (is_printed_as_zero(v, width)) return right_justify("0.0", width);
    const double magnitude = std::fabs(v);
    // An integer part of more than `width` digits cannot fit; checking first
    // keeps the formatted text short.
    if (magnitude >= std::pow(10.0, width)) return asterisks(width);

    std::vector<char> buffer(static_cast<std::size_t>(width + decimals) + 16);
    std::snprintf(buffer.data(), buffer.size(), "%.*f", decimals, magnitude);
    std::string digits = buffer.data();  // "0.72111", "441099"
    if (decimals == 0) digits += '.';
    const std::string sign = std::signbit(v) ? "-" : "";
    std::string text = sign + digits;
    if (static_cast<int>(text.size()) > width && decimals > 0 && digits.starts_with("0.")) {
        text = sign + digits.substr(1);  // the optional leading zero
    }
    return right_justify(text, width);
}

std::string fortran_e(double v, int width, int decimals) {
    if (width < 1 || decimals < 1) {
        throw std::invalid_argument("fortran_e: field E" + std::to_string(width) + "." +
                                    std::to_string(decimals) + " is not a FORTRAN field");
    }
    if (!std::isfinite(v)) return asterisks(width);
    if (is_printed_as_zero(v, width)) return right_justify("0.0", width);

    // d.ddde+XX from the C library: correctly rounded, including the carry
    // of 0.99995 into the next power of ten.
    std::vector<char> buffer(static_cast<std::size_t>(decimals) + 32);
    std::snprintf(buffer.data(), buffer.size(), "%.*e", decimals - 1, std::fabs(v));
    const std::string c_text = buffer.data();
    const std::size_t e_pos = c_text.find('e');
    std::string mantissa_digits = c_text.substr(0, 1);
    if (decimals > 1) mantissa_digits += c_text.substr(2, e_pos - 2);
    const int exponent = std::atoi(c_text.c_str() + e_pos + 1) + 1;  // mantissa 0.d...d

    std::string exponent_text;
    const int abs_exponent = std::abs(exponent);
    char exponent_digits[8];
    if (abs_exponent <= 99) {
        std::snprintf(exponent_digits, sizeof exponent_digits, "%02d", abs_exponent);
        exponent_text = std::string("E") + (exponent < 0 ? '-' : ' ') + exponent_digits;
    } else if (abs_exponent <= 999) {
        std::snprintf(exponent_digits, sizeof exponent_digits, "%03d", abs_exponent);
        exponent_text = std::string(1, exponent < 0 ? '-' : '+') + exponent_digits;
    } else {
        return asterisks(width);
    }

    const std::string sign = std::signbit(v) ? "-" : "";
    std::string text = sign + "0." + mantissa_digits + exponent_text;
    if (static_cast<int>(text.size()) > width) {
        text = sign + "." + mantissa_digits + exponent_text;  // the optional leading zero
    }
    return right_justify(text, width);
}

namespace {

struct EditItem {
    char kind;  // 'X' (one blank), 'F' or 'E'
    int width = 0;
    int decimals = 0;
};

class EditListParser {
  public:
    explicit EditListParser(std::string_view text) : text_(text) {}

    std::vector<EditItem> parse() {
        std::vector<EditItem> items = parse_list();
        skip_blanks();
        if (pos_ != text_.size()) fail("unexpected ')'");
        return items;
    }

  private:
    [[noreturn]] void fail(const std::string& what) const {
        throw std::invalid_argument("fortran_record: edit list \"" + std::string(text_) +
                                    "\": " + what + " at column " + std::to_string(pos_ + 1));
    }

    void skip_blanks() {
        while (pos_ < text_.size() && text_[pos_] == ' ') ++pos_;
    }

    bool at_end_of_list() const { return pos_ == text_.size() || text_[pos_] == ')'; }

    int parse_optional_int(int default_value) {
        skip_blanks();
        if (pos_ >= text_.size() || text_[pos_] < '0' || text_[pos_] > '9') return default_value;
        int n = 0;
        while (pos_ < text_.size() && text_[pos_] >= '0' && text_[pos_] <= '9') {
            n = n * 10 + (text_[pos_] - '0');
            if (n > 10000) fail("a count or width too large");
            ++pos_;
        }
        return n;
    }

    int parse_int() {
        const int n = parse_optional_int(-1);
        if (n < 0) fail("a number expected");
        return n;
    }

    std::vector<EditItem> parse_list() {
        std::vector<EditItem> items;
        skip_blanks();
        while (!at_end_of_list()) {
            const int count = parse_optional_int(-1);
            skip_blanks();
            if (pos_ >= text_.size()) fail("a descriptor expected");
            const char c = static_cast<char>(text_[pos_] & ~0x20);  // upper case
            if (text_[pos_] == '(') {
                ++pos_;
                const std::vector<EditItem> group = parse_list();
                if (pos_ >= text_.size() || text_[pos_] != ')') fail("')' expected");
                ++pos_;
                for (int i = 0; i < (count < 0 ? 1 : count); ++i) {
                    items.insert(items.end(), group.begin(), group.end());
                }
            } else if (c == 'X') {
                ++pos_;
                items.insert(items.end(), static_cast<std::size_t>(count < 0 ? 1 : count),
                             EditItem{'X'});
            } else if (c == 'F' || c == 'E') {
                ++pos_;
                EditItem item{c};
                item.width = parse_int();
                if (pos_ >= text_.size() || text_[pos_] != '.') fail("'.' expected");
                ++pos_;
                item.decimals = parse_int();
                items.insert(items.end(), static_cast<std::size_t>(count < 0 ? 1 : count), item);
            } else {
                fail(std::string("descriptor '") + text_[pos_] + "' not supported");
            }
            skip_blanks();
            if (pos_ < text_.size() && text_[pos_] == ',') {
                ++pos_;
                skip_blanks();
                if (at_end_of_list()) fail("a descriptor expected after ','");
            } else if (!at_end_of_list()) {
                fail("',' expected");
            }
        }
        return items;
    }

    std::string_view text_;
    std::size_t pos_ = 0;
};

}  // namespace

std::string fortran_record(std::string_view edit_list, std::span<const double> values) {
    const std::vector<EditItem> items = EditListParser(edit_list).parse();
    std::string record;
    std::size_t next = 0;
    for (const EditItem& item : items) {
        if (item.kind == 'X') {
            record += ' ';
            continue;
        }
        if (next == values.size()) return record;
        const double v = values[next++];
        record += item.kind == 'F' ? fortran_f(v, item.width, item.decimals)
                                   : fortran_e(v, item.width, item.decimals);
    }
    if (next != values.size()) {
        throw std::length_error("fortran_record: " + std::to_string(values.size()) +
                                " values for the " + std::to_string(next) +
                                " fields of edit list \"" + std::string(edit_list) + "\"");
    }
    return record;
}

}  // namespace paraload
