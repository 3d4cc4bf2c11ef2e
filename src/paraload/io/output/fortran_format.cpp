#include "paraload/io/output/fortran_format.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <vector>

namespace paraload {
namespace {

// Digits are formatted into a buffer on the stack when they fit (every
// field of the listing does) and on the heap otherwise; std::to_chars with
// a precision rounds exactly as printf("%.*f") does, without the locale and
// the allocations that made printing the listing cost more than the run.
class DigitBuffer {
  public:
    explicit DigitBuffer(std::size_t size) {
        if (size > small_.size()) large_.resize(size);
    }
    char* begin() { return large_.empty() ? small_.data() : large_.data(); }
    char* end() { return begin() + (large_.empty() ? small_.size() : large_.size()); }

  private:
    std::array<char, 96> small_;  // not cleared: every byte read is written first
    std::vector<char> large_;
};

void append_asterisks(std::string& out, int width) {
    out.append(static_cast<std::size_t>(width), '*');
}

// `text` right-justified in `width` columns, or asterisks when it is longer.
void append_right_justified(std::string& out, std::string_view text, int width) {
    if (static_cast<int>(text.size()) > width) {
        append_asterisks(out, width);
        return;
    }
    out.append(static_cast<std::size_t>(width) - text.size(), ' ');
    out.append(text);
}

// "0.0" for an exact zero of either sign, when the field can hold it.
bool is_printed_as_zero(double v, int width) {
    return v == 0.0 && width >= 3;
}

// 10^n for the field widths of real listings without calling pow.
double power_of_ten(int n) {
    static constexpr std::array<double, 23> kPowers = {
        1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
        1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    return n < static_cast<int>(kPowers.size()) ? kPowers[static_cast<std::size_t>(n)]
                                                : std::pow(10.0, n);
}

// The digits of printf("%.*f", decimals, magnitude) written at `out`, and
// the end of them; nullptr where this shortcut cannot be sure of the last
// digit (then std::to_chars decides). Hand-written because it is much
// faster than to_chars and the listing prints tens of thousands of values:
// magnitude * 10^decimals is computed with one rounding (10^d is exact), so
// it is within scaled * 2^-53 of the exact product, and rounding it to an
// integer gives the exact product's rounding unless its fraction lies
// within that distance of one half (ties included).
char* fixed_digits_fast(char* out, double magnitude, int decimals) {
    if (decimals > 15) return nullptr;
    const double scale = power_of_ten(decimals);
    const double scaled = magnitude * scale;
    if (!(scaled < 0x1p52)) return nullptr;  // below: the fraction is exact
    const double whole = std::floor(scaled);
    const double fraction = scaled - whole;
    if (std::fabs(fraction - 0.5) <= scaled * 0x1p-51 + 0x1p-60) return nullptr;
    const auto rounded = static_cast<std::uint64_t>(whole) + (fraction > 0.5 ? 1 : 0);
    const auto unit = static_cast<std::uint64_t>(scale);
    out = std::to_chars(out, out + 24, rounded / unit).ptr;
    if (decimals == 0) return out;
    *out++ = '.';
    std::uint64_t rest = rounded % unit;
    for (int i = decimals - 1; i >= 0; --i) {
        out[i] = static_cast<char>('0' + rest % 10);
        rest /= 10;
    }
    return out + decimals;
}

void append_f(std::string& out, double v, int width, int decimals) {
    if (width < 1 || decimals < 0) {
        throw std::invalid_argument("fortran_f: field F" + std::to_string(width) + "." +
                                    std::to_string(decimals) + " is not a FORTRAN field");
    }
    if (!std::isfinite(v)) return append_asterisks(out, width);
    if (is_printed_as_zero(v, width)) return append_right_justified(out, "0.0", width);
    const double magnitude = std::fabs(v);
    // An integer part of more than `width` digits cannot fit; checking first
    // keeps the formatted text short.
    if (magnitude >= power_of_ten(width)) return append_asterisks(out, width);

    // "-" + digits + "." (Fw.0), digits of "0.72111" or "441099"
    DigitBuffer buffer(static_cast<std::size_t>(width + decimals) + 4);
    char* first = buffer.begin();
    const bool negative = std::signbit(v);
    if (negative) *first++ = '-';
    char* end = fixed_digits_fast(first, magnitude, decimals);
    if (end == nullptr) {
        const auto [last, ec] =
            std::to_chars(first, buffer.end() - 1, magnitude, std::chars_format::fixed, decimals);
        if (ec != std::errc{}) return append_asterisks(out, width);  // cannot happen: sized above
        end = last;
    }
    if (decimals == 0) *end++ = '.';
    std::string_view text(buffer.begin(), static_cast<std::size_t>(end - buffer.begin()));
    if (static_cast<int>(text.size()) > width && decimals > 0 && first[0] == '0' &&
        first[1] == '.') {
        // The optional leading zero: drop it, keeping the sign.
        char* start = first + 1;
        if (negative) *--start = '-';
        text = std::string_view(start, static_cast<std::size_t>(end - start));
    }
    append_right_justified(out, text, width);
}

void append_e(std::string& out, double v, int width, int decimals) {
    if (width < 1 || decimals < 1) {
        throw std::invalid_argument("fortran_e: field E" + std::to_string(width) + "." +
                                    std::to_string(decimals) + " is not a FORTRAN field");
    }
    if (!std::isfinite(v)) return append_asterisks(out, width);
    if (is_printed_as_zero(v, width)) return append_right_justified(out, "0.0", width);

    // d.ddde+XX, correctly rounded, including the carry of 0.99995 into the
    // next power of ten.
    DigitBuffer c_text(static_cast<std::size_t>(decimals) + 32);
    const auto [c_end, ec] = std::to_chars(c_text.begin(), c_text.end(), std::fabs(v),
                                           std::chars_format::scientific, decimals - 1);
    if (ec != std::errc{}) return append_asterisks(out, width);  // cannot happen: sized above
    const std::string_view c(c_text.begin(), static_cast<std::size_t>(c_end - c_text.begin()));
    const std::size_t e_pos = c.find('e');
    std::string mantissa_digits(c.substr(0, 1));
    if (decimals > 1) mantissa_digits += c.substr(2, e_pos - 2);
    // The exponent after 'e': a sign, then digits (the buffer ends there).
    const std::string_view exponent_text_c = c.substr(e_pos + 1);
    int c_exponent = 0;
    std::from_chars(exponent_text_c.data() + 1, exponent_text_c.data() + exponent_text_c.size(),
                    c_exponent);
    if (exponent_text_c.front() == '-') c_exponent = -c_exponent;
    const int exponent = c_exponent + 1;  // mantissa 0.d...d

    std::string exponent_text;
    const int abs_exponent = std::abs(exponent);
    const std::string digits = std::to_string(abs_exponent);
    if (abs_exponent <= 99) {
        exponent_text =
            std::string("E") + (exponent < 0 ? '-' : ' ') + (abs_exponent < 10 ? "0" : "") + digits;
    } else if (abs_exponent <= 999) {
        exponent_text = std::string(1, exponent < 0 ? '-' : '+') + digits;
    } else {
        return append_asterisks(out, width);
    }

    const std::string sign = std::signbit(v) ? "-" : "";
    std::string text = sign + "0." + mantissa_digits + exponent_text;
    if (static_cast<int>(text.size()) > width) {
        text = sign + "." + mantissa_digits + exponent_text;  // the optional leading zero
    }
    append_right_justified(out, text, width);
}

}  // namespace

std::string fortran_f(double v, int width, int decimals) {
    std::string out;
    append_f(out, v, width, decimals);
    return out;
}

std::string fortran_e(double v, int width, int decimals) {
    std::string out;
    append_e(out, v, width, decimals);
    return out;
}

namespace {
class EditListParser {
  public:
    explicit EditListParser(std::string_view text) : text_(text) {}

    std::vector<FortranEditItem> parse() {
        std::vector<FortranEditItem> items = parse_list();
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

    std::vector<FortranEditItem> parse_list() {
        std::vector<FortranEditItem> items;
        skip_blanks();
        while (!at_end_of_list()) {
            const int count = parse_optional_int(-1);
            skip_blanks();
            if (pos_ >= text_.size()) fail("a descriptor expected");
            const char c = static_cast<char>(text_[pos_] & ~0x20);  // upper case
            if (text_[pos_] == '(') {
                ++pos_;
                const std::vector<FortranEditItem> group = parse_list();
                if (pos_ >= text_.size() || text_[pos_] != ')') fail("')' expected");
                ++pos_;
                for (int i = 0; i < (count < 0 ? 1 : count); ++i) {
                    items.insert(items.end(), group.begin(), group.end());
                }
            } else if (c == 'X') {
                ++pos_;
                items.insert(items.end(), static_cast<std::size_t>(count < 0 ? 1 : count),
                             FortranEditItem{'X'});
            } else if (c == 'F' || c == 'E') {
                ++pos_;
                FortranEditItem item{c};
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

FortranEditList::FortranEditList(std::string_view edit_list)
    : text_(edit_list), items_(EditListParser(edit_list).parse()) {}

void FortranEditList::append(std::string& record, std::span<const double> values) const {
    std::size_t next = 0;
    for (const FortranEditItem& item : items_) {
        if (item.kind == 'X') {
            record += ' ';
            continue;
        }
        if (next == values.size()) return;
        const double v = values[next++];
        if (item.kind == 'F') {
            append_f(record, v, item.width, item.decimals);
        } else {
            append_e(record, v, item.width, item.decimals);
        }
    }
    if (next != values.size()) {
        throw std::length_error("fortran_record: " + std::to_string(values.size()) +
                                " values for the " + std::to_string(next) +
                                " fields of edit list \"" + text_ + "\"");
    }
}

std::string FortranEditList::write(std::span<const double> values) const {
    std::string record;
    append(record, values);
    return record;
}

std::string fortran_record(std::string_view edit_list, std::span<const double> values) {
    return FortranEditList(edit_list).write(values);
}

}  // namespace paraload
