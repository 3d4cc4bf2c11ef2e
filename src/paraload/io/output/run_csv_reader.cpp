#include "paraload/io/output/run_csv_reader.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "paraload/io/output/csv_writer.hpp"

namespace paraload {
namespace {

std::vector<std::string_view> split(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t start = 0;
    for (;;) {
        const std::size_t end = line.find(',', start);
        out.push_back(line.substr(start, end == std::string_view::npos ? end : end - start));
        if (end == std::string_view::npos) return out;
        start = end + 1;
    }
}

std::string_view strip(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
        s.remove_suffix(1);
    return s;
}

bool parse_double(std::string_view text, double& v) {
    text = strip(text);
    if (text == "nan" || text == "NaN" || text == "-nan") {
        v = std::numeric_limits<double>::quiet_NaN();
        return true;
    }
    if (text.empty()) return false;
    if (text.front() == '+') text.remove_prefix(1);
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    return ec == std::errc{} && end == text.data() + text.size();
}

bool parse_int(std::string_view text, int& v) {
    text = strip(text);
    if (text.empty()) return false;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    return ec == std::errc{} && end == text.data() + text.size();
}

}  // namespace

std::vector<PlotData> parse_run_csv(std::string_view text, const std::string& file_name) {
    auto refuse = [&](long line, const std::string& field, const std::string& message) {
        throw InputError(
            {{file_name, line > 0 ? "line " + std::to_string(line) : "", field, message}});
    };
    const std::string title = std::filesystem::path(file_name).filename().string();

    std::vector<std::string_view> lines;
    {
        std::size_t start = 0;
        while (start < text.size()) {
            const std::size_t end = text.find('\n', start);
            lines.push_back(text.substr(start, end == std::string_view::npos ? end : end - start));
            if (end == std::string_view::npos) break;
            start = end + 1;
        }
    }
    if (lines.empty() || strip(lines[0]).empty())
        refuse(1, "",
               "expected the header of a paraload CSV (RUN,T [s],X [m],...), found an empty line");

    const std::vector<std::string_view> header = split(lines[0]);
    if (strip(header[0]) != "RUN")
        refuse(1, "",
               "expected the header of a paraload CSV, starting with RUN, found \"" +
                   std::string(strip(lines[0]).substr(0, 40)) + "\"");
    // A heading is NAME [UNIT] (or a bare NAME: the header before units were
    // added, and bare numbers); columns are found by NAME.
    std::vector<std::string_view> names(header.size()), units(header.size());
    for (std::size_t h = 0; h < header.size(); ++h) {
        const std::string_view heading = strip(header[h]);
        const std::size_t open = heading.find('[');
        names[h] = strip(heading.substr(0, open));
        if (open != std::string_view::npos) {
            const std::size_t close = heading.find(']', open);
            if (close == std::string_view::npos || !strip(heading.substr(close + 1)).empty())
                refuse(1, std::string(names[h]),
                       "expected a column heading NAME or NAME [UNIT], found \"" +
                           std::string(heading.substr(0, 40)) + "\"");
            units[h] = strip(heading.substr(open + 1, close - open - 1));
        }
    }
    const auto& columns = plot_columns();
    std::vector<std::size_t> index(columns.size());
    for (std::size_t c = 0; c < columns.size(); ++c) {
        std::size_t found = 0;
        for (std::size_t h = 1; h < header.size(); ++h)
            if (names[h] == columns[c].name) found = h;
        if (found == 0)
            refuse(1, columns[c].name,
                   std::string("the header has no column ") + columns[c].name +
                       " (expected the header paraload writes: RUN,T [s],X [m],XD [m/s],...)");
        // A plotted column in another unit would be drawn against the wrong axis.
        for (const PrintColumn& printed : kPrintColumnTable) {
            if (printed.name != columns[c].name) continue;
            const std::string expected = csv_column_heading(printed);
            if (!units[found].empty() && std::string(strip(header[found])) != expected)
                refuse(1, columns[c].name,
                       "expected the column in the unit paraload writes, \"" + expected +
                           "\", found \"" + std::string(strip(header[found])) + "\"");
        }
        index[c] = found;
    }

    // The drag area, for the opening figure: optional (a CSV may leave it
    // out), in paraload's unit when one is given.
    std::size_t drag_area = 0;
    for (std::size_t h = 1; h < header.size(); ++h)
        if (names[h] == "CAAP") drag_area = h;
    for (const PrintColumn& printed : kPrintColumnTable) {
        if (drag_area == 0 || std::string_view(printed.name) != "CAAP") continue;
        const std::string expected = csv_column_heading(printed);
        if (!units[drag_area].empty() && std::string(strip(header[drag_area])) != expected)
            refuse(1, "CAAP",
                   "expected the column in the unit paraload writes, \"" + expected +
                       "\", found \"" + std::string(strip(header[drag_area])) + "\"");
    }

    std::vector<PlotData> runs;
    std::map<int, std::size_t> by_run;
    for (std::size_t i = 1; i < lines.size(); ++i) {
        const long line_number = static_cast<long>(i) + 1;
        if (strip(lines[i]).empty()) {
            // Only trailing blank lines are allowed.
            for (std::size_t k = i + 1; k < lines.size(); ++k)
                if (!strip(lines[k]).empty())
                    refuse(line_number, "", "blank line in the middle of the file");
            break;
        }
        const std::vector<std::string_view> fields = split(lines[i]);
        if (fields.size() != header.size())
            refuse(line_number, "",
                   "expected " + std::to_string(header.size()) +
                       " fields as in the header, found " + std::to_string(fields.size()));
        int run = 0;
        if (!parse_int(fields[0], run) || run < 1)
            refuse(line_number, "RUN",
                   "expected a run number (an integer >= 1), found \"" +
                       std::string(strip(fields[0])) + "\"");
        auto [it, added] = by_run.try_emplace(run, runs.size());
        if (added) {
            PlotData d;
            d.title = title;
            d.run_number = run;
            runs.push_back(std::move(d));
        }
        PlotData& d = runs[it->second];
        // Every column must be a number, plotted or not.
        for (std::size_t h = 1; h < fields.size(); ++h) {
            double v = 0;
            if (!parse_double(fields[h], v))
                refuse(line_number, std::string(names[h]),
                       "expected a number, found \"" + std::string(strip(fields[h])) + "\"");
        }
        for (std::size_t c = 0; c < columns.size(); ++c) {
            double v = 0;
            parse_double(fields[index[c]], v);
            (d.*columns[c].values).push_back(v);
        }
        if (drag_area > 0) {
            double v = 0;
            parse_double(fields[drag_area], v);
            d.CAAP.push_back(v);
        }
    }
    if (runs.empty()) refuse(0, "", "no rows after the header: nothing to plot");
    return runs;
}

std::vector<PlotData> read_run_csv(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError({{path, "", "", "cannot read the file"}});
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw InputError({{path, "", "", "cannot read the file"}});
    return parse_run_csv(text.str(), path);
}

}  // namespace paraload
