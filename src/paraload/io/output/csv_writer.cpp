#include "paraload/io/output/csv_writer.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <string>

namespace paraload {
namespace {

void append_value(std::string& line, double v) {
    if (!std::isfinite(v)) {
        line += "nan";
        return;
    }
    char buffer[32];  // the longest shortest form of a double is 24 characters
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
    line.append(buffer, ec == std::errc{} ? end : buffer);
}

}  // namespace

std::string csv_column_heading(const PrintColumn& column) {
    std::string heading(column.name);
    if (column.unit.empty()) return heading;  // a bare number (Mach, a coefficient)
    heading += " [";
    // "m/s2" is written m/s^2: an exponent is a digit after a letter.
    for (std::size_t i = 0; i < column.unit.size(); ++i) {
        const char c = column.unit[i];
        if (c >= '0' && c <= '9' && i > 0 &&
            std::isalpha(static_cast<unsigned char>(column.unit[i - 1])))
            heading += '^';
        heading += c;
    }
    return heading + ']';
}

void write_csv_header(std::ostream& out) {
    std::string line = "RUN";
    for (const PrintColumn& column : kPrintColumnTable) {
        line += ',';
        line += csv_column_heading(column);
    }
    line += '\n';
    out << line;
}

void write_csv_rows(std::ostream& out, const RunResult& result) {
    const std::string run = std::to_string(result.run_number);
    std::string line;
    for (const PrintRecord& block : result.blocks) {
        line = run;
        for (const PrintColumn& column : kPrintColumnTable) {
            line += ',';
            append_value(line, block.*column.field);
        }
        line += '\n';
        out << line;
    }
}

}  // namespace paraload
