#include "paraload/io/case/case_writer.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include "paraload/input/schema.hpp"
#include "paraload/io/case/case_file.hpp"
#include "paraload/model_options.hpp"

namespace paraload {

namespace {

// The deck reader's factor, and the unit table's "deg": the same double.
constexpr double kRadPerDeg = std::numbers::pi / 180.0;

// The shortest degree value d with d * pi/180 == rad, as text; none when no
// double near rad / (pi/180) gives rad back.
std::optional<std::string> degrees(double rad) {
    if (!std::isfinite(rad)) return std::nullopt;
    const double d0 = rad / kRadPerDeg;
    std::vector<double> candidates{d0};
    double up = d0, down = d0;
    for (int i = 0; i < 4; ++i) {
        up = std::nextafter(up, std::numeric_limits<double>::infinity());
        down = std::nextafter(down, -std::numeric_limits<double>::infinity());
        candidates.push_back(up);
        candidates.push_back(down);
    }
    std::optional<std::string> best;
    for (const double d : candidates) {
        if (d * kRadPerDeg != rad || std::signbit(d) != std::signbit(rad)) continue;
        const std::string t = toml_number(d);
        if (!best || t.size() < best->size()) best = t;
    }
    return best;
}

struct Entry {
    Entry(std::string k, std::string v, std::string u, std::string c, bool b)
        : key(std::move(k)),
          value(std::move(v)),
          unit(std::move(u)),
          comment(std::move(c)),
          block(b) {}
    std::string key;      // relative to the section: "mass", "cg_offset.axial"
    std::string value;    // TOML text, possibly over several lines
    std::string unit;     // non-empty: `KEY_unit = "UNIT"` goes with it
    std::string comment;  // "M [kg] mass"
    bool block = false;   // several lines: the comment goes above
    // In a table of parallel arrays: the comments of the whole table, written
    // above its first array, and the width its keys are padded to.
    std::string preface;
    std::size_t key_width = 0;
};

struct Section {
    std::string name;    // the path of its keys: "decelerator", "decelerator.opening.stages[2]"
    std::string header;  // "[decelerator]", "[[decelerator.opening.stages]]"
    std::vector<Entry> entries;
};

std::string comment_for(const std::string& path, const std::string& unit) {
    const InputRow* r = find_input(path);
    if (r == nullptr) return {};
    std::string c(r->fortran);
    if (!unit.empty()) c += (c.empty() ? "[" : " [") + unit + "]";
    return c + (c.empty() ? "" : " ") + std::string(r->comment);
}

Dimension dimension_at(const std::string& path) {
    const InputRow* r = find_input(path);
    return r ? r->dimension : Dimension::dimensionless;
}

std::string join_array(const std::vector<std::string>& items) {
    std::string s = "[";
    for (std::size_t i = 0; i < items.size(); ++i) s += (i ? ", " : "") + items[i];
    return s + "]";
}

// Right-aligns element i of every array to the widest element i.
std::vector<std::string> aligned(const std::vector<std::vector<std::string>>& arrays) {
    std::vector<std::size_t> width;
    for (const auto& a : arrays) {
        if (width.size() < a.size()) width.resize(a.size(), 0);
        for (std::size_t i = 0; i < a.size(); ++i) width[i] = std::max(width[i], a[i].size());
    }
    std::vector<std::string> out;
    for (const auto& a : arrays) {
        std::vector<std::string> padded;
        for (std::size_t i = 0; i < a.size(); ++i)
            padded.push_back(std::string(width[i] - a[i].size(), ' ') + a[i]);
        out.push_back(join_array(padded));
    }
    return out;
}

std::vector<std::string> numbers(const std::vector<double>& v) {
    std::vector<std::string> out;
    for (const double x : v) out.push_back(toml_number(x));
    return out;
}

class Builder {
  public:
    std::vector<Section> sections;

    void section(std::string name, std::string header = {}) {
        if (header.empty()) header = "[" + name + "]";
        sections.push_back({std::move(name), std::move(header), {}});
    }

    std::string path(const std::string& key) const { return sections.back().name + "." + key; }

    void text(const std::string& key, const std::string& value) {
        add({key, toml_string(value), {}, comment_for(path(key), ""), false});
    }

    void count(const std::string& key, int value) {
        add({key, std::to_string(value), {}, comment_for(path(key), "steps"), false});
    }

    void quantity(const std::string& key, double value) {
        const Dimension dim = dimension_at(path(key));
        if (dim == Dimension::angle || dim == Dimension::angular_rate) {
            // Always with a unit: a bare number is refused for an angle.
            const bool angle = dim == Dimension::angle;
            const std::string unit = angle ? "deg" : "deg/s";
            if (const auto d = degrees(value)) {
                add({key, "\"" + *d + " " + unit + "\"", {}, comment_for(path(key), unit), false});
            } else {
                const std::string rad = angle ? "rad" : "rad/s";
                add({key,
                     "\"" + toml_number(value) + " " + rad + "\"",
                     {},
                     comment_for(path(key), rad),
                     false});
            }
            return;
        }
        add({key,
             toml_number(value),
             {},
             comment_for(path(key), std::string(si_unit(dim))),
             false});
    }

    // Parallel arrays of one table, aligned column by column. An array of
    // angles is written in degrees (with KEY_unit = "deg") when every value
    // gives its radians back.
    void series(const std::vector<std::pair<std::string, std::vector<double>>>& arrays) {
        std::vector<std::vector<std::string>> texts;
        std::vector<std::string> unit_keys, comment_units;
        for (const auto& [key, values] : arrays) {
            const Dimension dim = dimension_at(path(key));
            std::vector<std::string> t;
            bool in_degrees = dim == Dimension::angle && !values.empty();
            for (std::size_t i = 0; in_degrees && i < values.size(); ++i) {
                const auto d = degrees(values[i]);
                if (d) t.push_back(*d);
                in_degrees = d.has_value();
            }
            if (!in_degrees) t = numbers(values);
            texts.push_back(std::move(t));
            // Angles always carry a unit (radians when not every value has
            // an exact degree value).
            const bool in_radians = dim == Dimension::angle && !in_degrees;
            unit_keys.push_back(in_degrees ? "deg" : in_radians ? "rad" : "");
            comment_units.push_back(in_degrees ? "deg" : std::string(si_unit(dim)));
        }
        const auto lines = aligned(texts);
        std::size_t key_width = 0;
        std::string preface;
        for (std::size_t i = 0; i < arrays.size(); ++i) {
            key_width = std::max(key_width, arrays[i].first.size());
            preface += "# " + comment_for(path(arrays[i].first), comment_units[i]) + "\n";
        }
        for (std::size_t i = 0; i < arrays.size(); ++i) {
            const std::string& key = arrays[i].first;
            Entry e{key, lines[i], unit_keys[i], comment_for(path(key), comment_units[i]), false};
            if (arrays.size() > 1) {
                e.preface = i == 0 ? preface : "";
                e.key_width = key_width;
            }
            add(std::move(e));
        }
    }

    // A flag: true or false, or one of the row's two words.
    void flag(const std::string& key, const InputRow& r, bool value) {
        std::string text = value ? "true" : "false";
        if (!r.words.empty()) {
            const auto bar = r.words.find('|');
            text =
                toml_string(std::string(value ? r.words.substr(bar + 1) : r.words.substr(0, bar)));
        }
        add({key, text, {}, comment_for(path(key), ""), false});
    }

    // Disreef triggers, values in SI: one inline table, or an array of them.
    void triggers(const std::string& key, const std::vector<DisreefTrigger>& list) {
        std::vector<std::string> items;
        for (const DisreefTrigger& t : list) {
            const TriggerKey* k = trigger_key_of(t);
            items.push_back("{ " + std::string(k ? k->key : "unknown") + " = " +
                            toml_number(t.value) + " }");
        }
        const std::string value = items.size() == 1 ? items.front() : join_array(items);
        add({key, value, {}, comment_for(path(key), ""), false});
    }

    // A coefficient table: one row per Mach number.
    void grid(const std::string& key, const Table2D& t) {
        const std::size_t columns = t.alpha.size();
        std::vector<std::vector<std::string>> rows;
        for (std::size_t start = 0; start < t.values.size();
             start += std::max<std::size_t>(columns, 1)) {
            const std::size_t end =
                std::min(t.values.size(), start + std::max<std::size_t>(columns, 1));
            rows.push_back(numbers(std::vector<double>(t.values.begin() + static_cast<long>(start),
                                                       t.values.begin() + static_cast<long>(end))));
        }
        while (rows.size() < t.mach.size()) rows.emplace_back();
        std::string value = "[\n";
        for (const auto& line : aligned(rows)) value += "    " + line + ",\n";
        value += "]";
        add({key, value, {}, comment_for(path(key), ""), true});
    }

  private:
    void add(Entry e) { sections.back().entries.push_back(std::move(e)); }
};

// The rows of an opening's table, entry `index`: a stage's triggers only
// when it has some (the default: none).
void table_entries(Builder& b, Case& m, const InputTable& t, std::size_t index) {
    for (const InputRow* r : rows_of(t)) {
        const std::string key(r->path.substr(r->path.rfind('.') + 1));
        // An input the case does not have (a deployment's at line stretch):
        // the reader refuses it.
        if (!input_absent(m, *r, index).empty()) continue;
        switch (r->kind) {
            case InputKind::real:
                b.quantity(key, r->access.real_in(m, index));
                break;
            case InputKind::flag:
                b.flag(key, *r, r->access.flag_in(m, index));
                break;
            case InputKind::triggers:
                if (!r->access.triggers_in(m, index).empty())
                    b.triggers(key, r->access.triggers_in(m, index));
                break;
            default:
                break;  // no such row in an opening's table
        }
    }
}

// [decelerator.opening] and one [[decelerator.opening.stages]] per stage.
void opening_sections(Builder& b, Case& m) {
    if (!m.decelerator.opening) return;
    const InputTable& top = opening_table();
    b.section(std::string(top.path));
    table_entries(b, m, top, 0);
    const InputTable& stages = opening_stage_table();
    for (std::size_t i = 0; i < m.decelerator.opening->stages.size(); ++i) {
        b.section(std::string(stages.path) + "[" + std::to_string(i + 1) + "]",
                  "[[" + std::string(stages.path) + "]]");
        table_entries(b, m, stages, i);
    }
}

// The schema's rows in file order: each in its section, the columns of one
// table (an abscissa and the columns against it) written side by side. A
// case with [decelerator.opening] and the stand-in inflation table the reader
// gives it leaves the table out.
std::vector<Section> sections_of(const Case& c) {
    Builder b;
    Case& m = const_cast<Case&>(c);  // read only: the access is by reference
    const auto& rows = input_schema();
    const auto& inf = c.decelerator.inflation;
    const InflationSchedule stand_in = opening_stand_in_table(c);
    const bool stand_in_table =
        c.decelerator.opening && inf.time == stand_in.time && inf.area == stand_in.area &&
        inf.added_mass == stand_in.added_mass && inf.pitch_inertia == stand_in.pitch_inertia;
    bool opening_written = false;
    for (std::size_t i = 0; i < rows.size();) {
        const InputRow& r = rows[i];
        if (r.table != nullptr) {
            if (!opening_written) opening_sections(b, m);
            opening_written = true;
            ++i;
            continue;
        }
        if (stand_in_table && section_of(r) == "decelerator.inflation") {
            ++i;
            continue;
        }
        const std::string section(section_of(r));
        if (b.sections.empty() || b.sections.back().name != section) b.section(section);
        const std::string key(r.path.substr(section.size() + 1));
        ++i;
        switch (r.kind) {
            case InputKind::text:
                b.text(key, r.access.text(m));
                break;
            case InputKind::real:
                b.quantity(key, r.access.real(m));
                break;
            case InputKind::integer:
                b.count(key, r.access.integer(m));
                break;
            case InputKind::grid:
                b.grid(key, r.access.grid(m));
                break;
            case InputKind::column: {
                std::vector<std::pair<std::string, std::vector<double>>> table{
                    {key, r.access.column(m)}};
                for (; i < rows.size() && rows[i].abscissa == r.path; ++i)
                    table.emplace_back(std::string(rows[i].path.substr(section.size() + 1)),
                                       rows[i].access.column(m));
                b.series(table);
                break;
            }
            case InputKind::flag:
            case InputKind::triggers:
                break;  // rows of the opening's tables, above
        }
    }
    return b.sections;
}

constexpr std::size_t kCommentColumn = 44;
constexpr std::size_t kLineWidth = 100;

void write_line(std::ostream& out, const std::string& line, const std::string& comment) {
    if (comment.empty()) {
        out << line << "\n";
    } else if (std::max(line.size() + 2, kCommentColumn) + comment.size() + 2 > kLineWidth) {
        out << "# " << comment << "\n" << line << "\n";
    } else {
        out << line
            << std::string(kCommentColumn > line.size() ? kCommentColumn - line.size() : 2, ' ')
            << "# " << comment << "\n";
    }
}

// One key; `in_table`: as part of its table of parallel arrays (the top level).
void write_entry(std::ostream& out, const std::string& key, const Entry& e, bool in_table) {
    if (!e.unit.empty())
        write_line(out, key + "_unit = " + toml_string(e.unit), "the unit of " + key);
    if (e.block) {
        if (!e.comment.empty()) out << "# " << e.comment << "\n";
        out << key << " = " << e.value << "\n";
        return;
    }
    if (in_table && e.key_width > 0) {
        out << e.preface << key << std::string(e.key_width - std::min(e.key_width, key.size()), ' ')
            << " = " << e.value << "\n";
        return;
    }
    write_line(out, key + " = " + e.value, e.comment);
}

// The [model] table: `equations` and the switches `set` gives explicitly;
// the others as comments with the value they follow from `equations`.
void write_model(std::ostream& out, EquationSet equations = EquationSet::listing_1973,
                 const std::vector<std::pair<std::string, bool>>& set = {}) {
    const std::string name(equation_set_name(equations));
    out << "\n[model]\n";
    out << "equations = \"" << name << "\"  # "
        << (equations == EquationSet::listing_1973
                ? "the program as listed; \"manual\": the manual's equations\n"
                : "the manual's equations; \"1973\": the program as listed\n");
    out << "# The switches (docs/deviations.md) follow `equations` unless set here; under \""
        << name << "\":\n";
    const ModelOptions o = ModelOptions::for_set(equations);
    for (const auto& sw : model_switches()) {
        std::string key(sw.name);
        std::replace(key.begin(), key.end(), '-', '_');
        bool value = o.*(sw.member);
        bool given = false;
        for (const auto& [n, v] : set)
            if (n == sw.name) value = v, given = true;
        out << (given ? "" : "# ") << key << " = " << (value ? "true" : "false") << "  # "
            << sw.description << "\n";
    }
}

// The [integration] table, when the run sets any of it.
void write_integration(std::ostream& out, const CaseIntegration& in) {
    if (!in.method && !in.rtol && !in.atol && !in.max_step && !in.rk4_stability &&
        !in.max_evaluations)
        return;
    out << "\n[integration]\n";
    if (in.method) out << "method = \"" << method_name(*in.method) << "\"\n";
    if (in.rtol) out << "rtol = " << toml_number(*in.rtol) << "\n";
    if (in.atol) out << "atol = " << toml_number(*in.atol) << "\n";
    if (in.max_step) out << "max_step = " << toml_number(*in.max_step) << "  # [s]\n";
    if (in.rk4_stability) {
        using S = IntegratorSettings::Rk4Stability;
        const S r = *in.rk4_stability;
        out << "rk4_stability = \""
            << (r == S::stop   ? "stop"
                : r == S::warn ? "warn"
                               : "off")
            << "\"\n";
    }
    if (in.max_evaluations) out << "max_evaluations = " << *in.max_evaluations << "\n";
}

}  // namespace

std::string toml_number(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    if (v == 0) return std::signbit(v) ? "-0.0" : "0";
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    std::string s(buf, r.ptr);
    const bool integral = s.find_first_of(".e") == std::string::npos;
    if (integral && std::abs(v) >= 1e15) {
        r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
        s.assign(buf, r.ptr);
    }
    return s;
}

std::string toml_string(const std::string& text) {
    std::string s = "\"";
    for (const char ch : text) {
        const auto c = static_cast<unsigned char>(ch);
        if (ch == '"' || ch == '\\') {
            s += '\\';
            s += ch;
        } else if (c < 0x20 || c == 0x7F) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04X", static_cast<unsigned>(c));
            s += buf;
        } else {
            s += ch;
        }
    }
    return s + "\"";
}

CaseTomlNotes case_toml_header(const std::string& source) {
    return {{"paraload case file, written from " + source + ".",
             "docs/case-format.md describes every key. Values are SI (m, kg, s, N); angles",
             "are in degrees where the degree value reads back to the same radians."},
            {}};
}

std::string write_case_toml(const CaseRun& run, const CaseTomlNotes& notes) {
    std::ostringstream out;
    for (const std::string& line : notes.header) out << (line.empty() ? "#" : "# " + line) << "\n";
    write_model(out, run.options.equations, run.switches);
    write_integration(out, run.integration);
    for (const Section& s : sections_of(run.input)) {
        out << "\n" << s.header << "\n";
        for (const Entry& e : s.entries) {
            const auto note = notes.inputs.find(s.name + "." + e.key);
            if (note != notes.inputs.end())
                for (const std::string& line : note->second) out << "# " << line << "\n";
            write_entry(out, e.key, e, true);
        }
    }
    return out.str();
}

std::string convert_deck_to_toml(const Deck& deck) {
    std::ostringstream out;
    const std::size_t n = deck.runs.size();
    out << "# paraload case file, converted from the 1973 card deck " << deck.file << ".\n"
        << "# docs/case-format.md describes every key. Beside each key: the manual's FORTRAN\n"
        << "# name (NASA-CR-124259, section IV-1), the unit, and what it is. Values are SI (m,\n"
        << "# kg, s, N) as in the deck; angles are in degrees as on the deck's cards.\n";
    if (n > 1) {
        out << "#\n# The deck has " << n << " runs. The top level holds the tables they share "
            << "and the\n# values of run 1; each [[runs]] entry at the end is one run and gives "
            << "what\n# differs from run 1.\n";
    }
    write_model(out);
    if (n == 0) return out.str();

    const auto base = sections_of(deck.runs.front());
    for (const Section& s : base) {
        out << "\n" << s.header << "\n";
        for (const Entry& e : s.entries) write_entry(out, e.key, e, true);
    }
    if (n == 1) return out.str();
    for (std::size_t r = 0; r < n; ++r) {
        const Case& c = deck.runs[r];
        out << "\n# Run " << r + 1;
        if (c.origin.first_card > 0) out << " (deck card " << c.origin.first_card << ")";
        out << (r == 0 ? ": the top-level values.\n" : ": what differs from run 1.\n");
        out << "[[runs]]\n";
        if (r == 0) continue;
        const auto mine = sections_of(c);
        for (std::size_t i = 0; i < mine.size(); ++i) {
            for (std::size_t j = 0; j < mine[i].entries.size(); ++j) {
                const Entry& e = mine[i].entries[j];
                const Entry& first = base[i].entries[j];
                if (e.value == first.value && e.unit == first.unit) continue;
                write_entry(out, mine[i].name + "." + e.key, e, false);
            }
        }
    }
    return out.str();
}

}  // namespace paraload
