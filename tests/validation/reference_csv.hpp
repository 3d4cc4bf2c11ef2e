// Reads the manual's printed values (tests/validation/data/*.csv) as text,
// keeping each value's printed decimals.
#pragma once

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace paraload::test {

struct PrintedValue {
    std::string text;  // as printed, e.g. "-0.0000", "441099."
    bool legible() const { return !text.empty(); }
    double value() const { return std::stod(text); }
    int decimals() const {
        const auto dot = text.find('.');
        return dot == std::string::npos ? 0 : static_cast<int>(text.size() - dot - 1);
    }
};

inline std::vector<std::string> split_csv_line(std::string line) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::vector<std::string> out;
    std::string cell;
    std::istringstream in(line);
    while (std::getline(in, cell, ',')) out.push_back(cell);
    if (!line.empty() && line.back() == ',') out.emplace_back();
    return out;
}

// Rows of name -> printed value.
inline std::vector<std::map<std::string, PrintedValue>> read_reference_rows(
    const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open " + path);
    std::string line;
    std::getline(in, line);
    const auto header = split_csv_line(line);
    std::vector<std::map<std::string, PrintedValue>> rows;
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        const auto cells = split_csv_line(line);
        std::map<std::string, PrintedValue> row;
        for (std::size_t i = 0; i < header.size(); ++i)
            row[header[i]] = {i < cells.size() ? cells[i] : ""};
        rows.push_back(row);
    }
    return rows;
}

// Whether `ours` prints as `printed` at the printed number of decimals.
inline bool identical_at_print_precision(double ours, const PrintedValue& printed) {
    const double unit = std::pow(10.0, -printed.decimals());
    // Half a unit of the last printed digit, less a hair for values that
    // land exactly on a rounding boundary.
    return std::fabs(ours - printed.value()) < 0.5 * unit * (1 + 1e-9);
}

inline bool within_tolerance(double ours, const PrintedValue& printed) {
    const double unit = std::pow(10.0, -printed.decimals());
    return std::fabs(ours - printed.value()) <=
           std::max(3 * unit, 0.002 * std::fabs(printed.value()));
}

}  // namespace paraload::test
