#include "paraload/io/output/csv_writer.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <string>

#include "paraload/run/print_record_builder.hpp"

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

std::string csv_column_unit(const PrintColumn& column) {
    std::string unit;
    // "m/s2" is written m/s^2: an exponent is a digit after a letter.
    for (std::size_t i = 0; i < column.unit.size(); ++i) {
        const char c = column.unit[i];
        if (c >= '0' && c <= '9' && i > 0 &&
            std::isalpha(static_cast<unsigned char>(column.unit[i - 1])))
            unit += '^';
        unit += c;
    }
    return unit;
}

std::string csv_column_heading(const PrintColumn& column) {
    std::string heading(column.name);
    if (column.unit.empty()) return heading;  // a bare number (Mach, a coefficient)
    return heading + " [" + csv_column_unit(column) + ']';
}

bool same_row(const PrintRecord& a, const PrintRecord& b) {
    for (const PrintColumn& column : kPrintColumnTable) {
        const double x = a.*column.field, y = b.*column.field;
        if (!(x == y) && !(std::isnan(x) && std::isnan(y))) return false;
    }
    return true;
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

namespace {

void append_row(std::string& line, const std::string& run, const PrintRecord& block) {
    line = run;
    for (const PrintColumn& column : kPrintColumnTable) {
        line += ',';
        append_value(line, block.*column.field);
    }
    line += '\n';
}

}  // namespace

void write_csv_rows(std::ostream& out, const RunResult& result) {
    const std::string run = std::to_string(result.run_number);
    std::string line;
    for (std::size_t i = 0; i < result.blocks.size(); ++i) {
        const PrintRecord& block = result.blocks[i];
        // The final block repeats the last scheduled row when the run ends
        // on the schedule (an adaptive run ending at T = TTT): once is enough.
        if (i > 0 && static_cast<int>(i) == result.final_block &&
            same_row(block, result.blocks[i - 1]))
            continue;
        append_row(line, run, block);
        out << line;
    }
}

CsvRecorder::CsvRecorder(const Model& model, std::ostream& out, int run_number)
    : model_(model), out_(out), run_(std::to_string(run_number)) {}

void CsvRecorder::row(double t, const State& s, const Evaluation& e, bool final) {
    const PrintRecord block = build_print_record(model_, t, s, e);
    if (final && have_last_ && same_row(block, last_)) return;
    append_row(line_, run_, block);
    out_ << line_;
    last_ = block;
    have_last_ = true;
}

}  // namespace paraload
