#include "paraload/io/case/case_file.hpp"

#include "paraload/io/read_input_file.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>

#include "paraload/io/case/toml_library.hpp"

#include "paraload/inflation/opening_input.hpp"

#include "paraload/input/schema.hpp"
#include "paraload/input/units.hpp"
#include "paraload/input/validation.hpp"

namespace paraload {

namespace {

std::vector<std::string_view> split(std::string_view path) {
    std::vector<std::string_view> parts;
    std::size_t start = 0;
    while (true) {
        const auto dot = path.find('.', start);
        parts.push_back(path.substr(start, dot - start));
        if (dot == std::string_view::npos) return parts;
        start = dot + 1;
    }
}

std::string join(const std::vector<std::string_view>& parts, std::size_t n) {
    std::string s;
    for (std::size_t i = 0; i < n; ++i) {
        if (i) s += '.';
        s += parts[i];
    }
    return s;
}

std::string shortest(double v) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

std::string quote_text(std::string_view s) {
    return "\"" + clip(s) + "\"";
}

int line_of(const toml::node& n) {
    return static_cast<int>(n.source().begin.line);
}

std::string describe(const toml::node& n) {
    switch (n.type()) {
        case toml::node_type::string:
            return "the string " + quote_text(n.as_string()->get());
        case toml::node_type::integer:
            return "the integer " + std::to_string(n.as_integer()->get());
        case toml::node_type::floating_point:
            return "the number " + shortest(n.as_floating_point()->get());
        case toml::node_type::boolean:
            return std::string("the boolean ") + (n.as_boolean()->get() ? "true" : "false");
        case toml::node_type::array:
            return "an array";
        case toml::node_type::table:
            return "a table";
        case toml::node_type::date:
            return "a date";
        case toml::node_type::time:
            return "a time";
        case toml::node_type::date_time:
            return "a date-time";
        case toml::node_type::none:
            break;
    }
    return "nothing";
}

std::optional<double> number_of(const toml::node& n) {
    if (const auto* i = n.as_integer()) return static_cast<double>(i->get());
    if (const auto* f = n.as_floating_point()) return f->get();
    return std::nullopt;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diag = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1])});
            diag = up;
        }
    }
    return row[b.size()];
}

// The keys the reader looks up, as a tree of dotted paths: a key of the file
// that is neither one of them nor a table on the way to one is unknown.
class KnownKeys {
  public:
    void add(std::string_view path, bool hidden = false) {
        const auto parts = split(path);
        for (std::size_t n = 1; n <= parts.size(); ++n) {
            const std::string p = join(parts, n);
            if (n == parts.size()) {
                leaves_.insert(p);
            } else {
                tables_.insert(p);
            }
            const std::string parent = join(parts, n - 1);
            auto& kids = children_[parent];
            if (std::find(kids.begin(), kids.end(), std::string(parts[n - 1])) == kids.end()) {
                kids.emplace_back(parts[n - 1]);
                if (hidden && n == parts.size()) hidden_.insert(p);
            }
        }
    }
    bool leaf(const std::string& p) const { return leaves_.count(p) > 0; }
    bool table(const std::string& p) const { return tables_.count(p) > 0; }
    // The visible keys of table `parent` ("" for the top level).
    std::vector<std::string> children(const std::string& parent) const {
        std::vector<std::string> out;
        const auto it = children_.find(parent);
        if (it == children_.end()) return out;
        for (const auto& k : it->second)
            if (!hidden_.count(parent.empty() ? k : parent + "." + k)) out.push_back(k);
        return out;
    }

  private:
    std::set<std::string> leaves_, tables_, hidden_;
    std::map<std::string, std::vector<std::string>> children_;
};

// One table of keys a run reads: a [[runs]] entry (prefix "runs[2].") or
// the top level (prefix "").
struct Layer {
    const toml::table* table = nullptr;
    std::string prefix;
    int line = 0;  // the [[runs]] entry's line; 0 for the top level
};

struct Lookup {
    const toml::node* node = nullptr;
    const toml::table* parent = nullptr;  // the table holding the key
    const Layer* layer = nullptr;
    std::string display;  // the key path as the user wrote it (with the layer's prefix)
    int line = 0;         // the node's line, or where the missing key belongs
};

// A problem found while reading one run, before its file and run are known.
struct Found {
    int line = 0;
    std::string field;
    std::string message;
};

// Reads one run's Case from its layers (the run's [[runs]] entry first, then
// the top level).
class RunReader {
  public:
    RunReader(std::vector<Layer> layers, KnownKeys& known, const std::string& file, int run_number)
        : layers_(std::move(layers)), known_(known), file_(file), run_number_(run_number) {}

    std::vector<Found> problems;

    CaseRun read() {
        CaseRun run;
        Case& c = run.input;
        read_titles(c);
        read_model(run);
        read_integration(run);
        read_scalars(c, "forebody.", "forebody.aero.");
        read_aero(c.forebody.aero, "forebody");
        read_scalars(c, "decelerator.", "decelerator.deck_only.");
        const bool staged = given("decelerator.opening");
        const bool table_given = given("decelerator.inflation");
        read_decelerator_tables(c.decelerator, !staged || table_given);
        read_opening(c, table_given);
        read_scalars(c, "decelerator.deck_only.");
        read_scalars(c, "riser.");
        read_spring_constant(c.riser);
        read_scalars(c, "bridle.");
        read_scalars(c, "suspension_lines.");
        read_gust(c.gust);
        read_scalars(c, "reaction_control.");
        read_scalars(c, "initial.");
        read_scalars(c, "run.");
        c.origin = {file_, run_number_, layers_.front().line > 0 ? layers_.front().line : 1};
        if (staged && !table_given) {
            c.decelerator.inflation = opening_stand_in_table(c);
        }
        validate(c);
        return run;
    }

  private:
    // --- Lookup ------------------------------------------------------------

    Lookup find(std::string_view path) {
        known_.add(path);
        const auto parts = split(path);
        Lookup missing;
        missing.display = std::string(path);
        std::size_t best_depth = 0;
        bool placed = false;
        for (const Layer& layer : layers_) {
            const toml::table* t = layer.table;
            std::size_t depth = 0;
            for (; depth + 1 < parts.size(); ++depth) {
                const toml::node* n = t->get(parts[depth]);
                if (n == nullptr) break;
                if (!n->is_table()) {
                    table_expected(layer.prefix + join(parts, depth + 1), *n);
                    missing.line = -1;  // reported
                    return missing;
                }
                t = n->as_table();
            }
            if (depth + 1 == parts.size()) {
                if (const toml::node* n = t->get(parts.back())) {
                    return {n, t, &layer, layer.prefix + std::string(path), line_of(*n)};
                }
            }
            // Where the missing key belongs: the deepest table on its path.
            const int table_line = depth > 0 ? line_of(*t) : layer.line;
            if (table_line > 0 && (!placed || depth > best_depth)) {
                missing.line = table_line;
                best_depth = depth;
                placed = true;
            }
        }
        return missing;
    }

    void table_expected(const std::string& display, const toml::node& n) {
        if (!reported_tables_.insert(display).second) return;
        add(line_of(n), display,
            "expected a table of keys (a [" + display + "] section or { ... }), found " +
                describe(n));
    }

    void add(int line, std::string field, std::string message) {
        problems.push_back({line, std::move(field), std::move(message)});
    }

    void bad(std::string_view path) { bad_.insert(std::string(path)); }
    bool is_bad(const std::string& path) const { return bad_.count(path) > 0; }

    // A required key that is absent.
    void missing(const Lookup& l, std::string_view path, const std::string& expected) {
        bad(path);
        if (l.line < 0) return;  // a table on its path is not a table: reported
        add(l.line, l.display, "expected " + expected + ", found no value (the key is required)");
    }

    static bool angular(Dimension d) {
        return d == Dimension::angle || d == Dimension::angular_rate;
    }

    static std::string last_key(std::string_view path) {
        return std::string(path.substr(path.rfind('.') + 1));
    }

    // A bare number for an angle or an angular rate: radians or degrees?
    // Both are common, and a wrong guess is a factor of 57: refused.
    static std::string bare_angle(Dimension d, double v, const std::string& array = {}) {
        const bool rate = d == Dimension::angular_rate;
        const std::string deg = rate ? "deg/s" : "deg";
        const std::string rad = rate ? "rad/s" : "rad";
        const std::string n = shortest(v);
        char in_rad[32];
        std::snprintf(in_rad, sizeof in_rad, "%.4g", v * std::numbers::pi / 180);
        std::string message = "expected " + std::string(dimension_name(d)) +
                              " with its unit (such as \"" + n + " " + deg + "\" or \"" + in_rad +
                              " " + rad + "\"), found the bare number " + n;
        if (!array.empty())
            message +=
                " (or give the array's unit beside it: " + array + "_unit = \"" + deg + "\")";
        return message;
    }

    static Dimension dimension(std::string_view path) {
        const InputRow* r = find_input(path);
        return r ? r->dimension : Dimension::dimensionless;
    }

    // --- Values ------------------------------------------------------------

    std::string text(std::string_view path) {
        const Lookup l = find(path);
        if (l.node == nullptr) return {};
        if (const auto* s = l.node->as_string()) return s->get();
        add(l.line, l.display, "expected a string (text in quotes), found " + describe(*l.node));
        bad(path);
        return {};
    }

    std::optional<bool> flag(std::string_view path) {
        const Lookup l = find(path);
        if (l.node == nullptr) return std::nullopt;
        if (const auto* b = l.node->as_boolean()) return b->get();
        add(l.line, l.display, "expected true or false, found " + describe(*l.node));
        return std::nullopt;
    }

    // Whether a layer holds `path`, without making it a known key.
    bool given(std::string_view path) const {
        const auto parts = split(path);
        for (const Layer& layer : layers_) {
            const toml::node* n = layer.table;
            for (const auto part : parts) {
                const auto* t = n ? n->as_table() : nullptr;
                n = t ? t->get(part) : nullptr;
            }
            if (n) return true;
        }
        return false;
    }

    bool present(std::string_view path) {
        known_.add(path);
        return find(path).node != nullptr;
    }

    // A quantity: a number in SI or a string with a unit. Absent: `fallback`,
    // or a problem when there is none.
    double quantity(std::string_view path, std::optional<double> fallback = std::nullopt) {
        const Dimension dim = dimension(path);
        const Lookup l = find(path);
        if (l.node == nullptr) {
            if (fallback) return *fallback;
            missing(l, path, expected_quantity(dim));
            return 0;
        }
        if (const auto v = number_of(*l.node)) {
            if (!angular(dim)) return *v;
            add(l.line, l.display, bare_angle(dim, *v));
            bad(path);
            return 0;
        }
        if (const auto* s = l.node->as_string()) {
            const auto q = parse_quantity(s->get(), dim);
            if (q.si) return *q.si;
            add(l.line, l.display, q.error);
        } else {
            add(l.line, l.display,
                "expected " + expected_quantity(dim) + ", found " + describe(*l.node));
        }
        bad(path);
        return 0;
    }

    // A whole number of steps.
    int count(std::string_view path, int fallback) {
        const Lookup l = find(path);
        if (l.node == nullptr) return fallback;
        if (const auto* i = l.node->as_integer()) {
            const auto v = i->get();
            if (v >= INT_MIN && v <= INT_MAX) return static_cast<int>(v);
        }
        add(l.line, l.display,
            "expected a whole number of steps (an integer such as 2), found " + describe(*l.node));
        bad(path);
        return 1;
    }

    // An array of quantities: numbers in SI or strings with units, or numbers
    // in the unit of a sibling key `NAME_unit`.
    std::vector<double> series(std::string_view path, bool required = true) {
        const Dimension dim = dimension(path);
        const std::string unit_key = std::string(path) + "_unit";
        if (dim != Dimension::dimensionless) known_.add(unit_key, true);
        const Lookup l = find(path);
        if (l.node == nullptr) {
            if (required) missing(l, path, "an array, each element " + expected_quantity(dim));
            return {};
        }
        const auto* array = l.node->as_array();
        if (array == nullptr) {
            add(l.line, l.display,
                "expected an array, each element " + expected_quantity(dim) + ", found " +
                    describe(*l.node));
            bad(path);
            return {};
        }
        // The unit key counts only beside the array, in the same table.
        const Unit* unit = nullptr;
        std::string unit_display;
        if (dim != Dimension::dimensionless) {
            const auto last = split(path).back();
            if (const toml::node* u = l.parent->get(std::string(last) + "_unit")) {
                unit_display = l.display + "_unit";
                const auto* s = u->as_string();
                unit = s ? find_unit(s->get()) : nullptr;
                if (unit == nullptr || unit->dimension != dim) {
                    add(line_of(*u), unit_display,
                        "expected the unit of " + std::string(dimension_name(dim)) + " (" +
                            unit_list(dim) + "), found " + describe(*u) +
                            (s && unit
                                 ? ", which is " + std::string(dimension_name(unit->dimension))
                             : s ? ", an unknown unit"
                                 : ""));
                    bad(path);
                    return {};
                }
            }
        }
        std::vector<double> out;
        bool ok = true;
        for (std::size_t i = 0; i < array->size(); ++i) {
            const toml::node& e = *array->get(i);
            const std::string at = l.display + "[" + std::to_string(i + 1) + "]";
            if (const auto v = number_of(e)) {
                out.push_back(unit ? *v * unit->factor : *v);
                if (unit == nullptr && angular(dim)) {
                    // One message for the array: its first bare element.
                    if (ok) add(line_of(e), at, bare_angle(dim, *v, last_key(path)));
                    ok = false;
                }
                continue;
            }
            ok = false;
            out.push_back(0);
            if (const auto* s = e.as_string(); s && unit == nullptr) {
                const auto q = parse_quantity(s->get(), dim);
                if (q.si) {
                    out.back() = *q.si;
                    ok = true;
                    continue;
                }
                add(line_of(e), at, q.error);
            } else if (unit != nullptr) {
                add(line_of(e), at,
                    "expected a number in " + std::string(unit->name) + " (the unit given by " +
                        unit_display + "), found " + describe(e));
            } else {
                add(line_of(e), at,
                    "expected " + expected_quantity(dim) + ", found " + describe(e));
            }
        }
        if (!ok) bad(path);
        return out;
    }

    // Coefficients: one row per Mach number, one value per angle of attack,
    // flattened row-major. `rows`, `columns` are checked when known.
    std::vector<double> grid(std::string_view path, std::size_t rows, std::size_t columns,
                             bool shape_known, const std::string& mach_key,
                             const std::string& alpha_key) {
        const Lookup l = find(path);
        const std::string expected =
            "an array of rows of numbers, one row per Mach number of " + mach_key;
        if (l.node == nullptr) {
            missing(l, path, expected);
            return {};
        }
        const auto* array = l.node->as_array();
        if (array == nullptr) {
            add(l.line, l.display, "expected " + expected + ", found " + describe(*l.node));
            bad(path);
            return {};
        }
        bool ok = true;
        if (shape_known && array->size() != rows) {
            add(l.line, l.display,
                "expected " + std::to_string(rows) + " rows (one per Mach number of " + mach_key +
                    "), found " + std::to_string(array->size()));
            ok = false;
        }
        std::vector<double> out;
        for (std::size_t i = 0; i < array->size(); ++i) {
            const toml::node& r = *array->get(i);
            const std::string row_at = l.display + "[" + std::to_string(i + 1) + "]";
            const auto* row = r.as_array();
            if (row == nullptr) {
                add(line_of(r), row_at,
                    "expected a row of numbers (one per angle of attack of " + alpha_key +
                        "), found " + describe(r));
                ok = false;
                continue;
            }
            if (shape_known && row->size() != columns) {
                add(line_of(r), row_at,
                    "expected " + std::to_string(columns) + " values (one per angle of attack of " +
                        alpha_key + "), found " + std::to_string(row->size()));
                ok = false;
            }
            for (std::size_t j = 0; j < row->size(); ++j) {
                const toml::node& e = *row->get(j);
                if (const auto v = number_of(e)) {
                    out.push_back(*v);
                    continue;
                }
                out.push_back(0);
                add(line_of(e), row_at + "[" + std::to_string(j + 1) + "]",
                    "expected a number, found " + describe(e));
                ok = false;
            }
        }
        if (!ok) bad(path);
        return out;
    }

    // Arrays `names` of `group` against the abscissae `x_name`: one value per point.
    void same_length(const std::string& group, const std::string& x_name, std::size_t n,
                     std::initializer_list<std::pair<const char*, std::vector<double>*>> ys) {
        const std::string x_path = group + "." + x_name;
        for (const auto& [name, y] : ys) {
            const std::string path = group + "." + name;
            if (is_bad(x_path)) bad(path);
            if (is_bad(path) || is_bad(x_path) || y->size() == n) continue;
            const Lookup l = find(path);
            if (l.node == nullptr) continue;
            add(l.line, l.display,
                "expected " + std::to_string(n) + " values (one per point of " + x_path +
                    "), found " + std::to_string(y->size()));
            bad(path);
        }
    }

    // --- Groups ------------------------------------------------------------

    void read_titles(Case& c) {
        for (const InputRow& r : input_schema())
            if (r.kind == InputKind::text && r.table == nullptr) r.access.text(c) = text(r.path);
    }

    // The real and integer inputs whose paths start with `prefix` (and not
    // with `except`), in the schema's order, each with its row's default; one
    // whose default is another input's value is read after that input.
    void read_scalars(Case& c, std::string_view prefix, std::string_view except = {}) {
        std::vector<const InputRow*> later;
        for (const InputRow& r : input_schema()) {
            if (!r.path.starts_with(prefix) || (!except.empty() && r.path.starts_with(except)))
                continue;
            if (r.kind != InputKind::real && r.kind != InputKind::integer) continue;
            if (r.table != nullptr) continue;  // the opening's: read_opening()
            if (find_input(r.default_value) && !read_.count(std::string(r.default_value))) {
                later.push_back(&r);
                continue;
            }
            read_scalar(c, r);
        }
        for (const InputRow* r : later) read_scalar(c, *r);
    }

    void read_scalar(Case& c, const InputRow& r) {
        std::optional<double> fallback;
        const InputRow* source = find_input(r.default_value);
        if (source != nullptr) {
            fallback = source->kind == InputKind::integer ? source->access.integer(c)
                                                          : source->access.real(c);
        } else if (!r.required()) {
            double v = 0;
            const auto d = r.default_value;
            std::from_chars(d.data(), d.data() + d.size(), v);
            fallback = v;
        }
        if (r.kind == InputKind::integer) {
            r.access.integer(c) = count(r.path, fallback ? static_cast<int>(*fallback) : 1);
        } else {
            r.access.real(c) = quantity(r.path, fallback);
        }
        if (source != nullptr && is_bad(std::string(source->path))) bad(r.path);
        read_.insert(std::string(r.path));
    }

    void read_model(CaseRun& run) {
        EquationSet set = EquationSet::manual;
        const Lookup l = find("model.equations");
        if (l.node != nullptr) {
            const auto* s = l.node->as_string();
            if (s && s->get() == "1973") {
                set = EquationSet::listing_1973;
            } else if (!s || s->get() != "manual") {
                add(l.line, l.display,
                    "expected \"1973\" (the program as listed) or \"manual\" (the manual's "
                    "equations), found " +
                        describe(*l.node));
            }
        }
        run.options = ModelOptions::for_set(set);
        for (const auto& sw : model_switches()) {
            std::string key(sw.name);
            std::replace(key.begin(), key.end(), '-', '_');
            if (const auto value = flag("model." + key)) {
                run.options.*(sw.member) = *value;
                run.switches.emplace_back(std::string(sw.name), *value);
            }
        }
    }

    // A positive number, or for `dim` time also a string with a unit; absent: nothing.
    std::optional<double> positive(std::string_view path, Dimension dim, const std::string& what) {
        const Lookup l = find(path);
        if (l.node == nullptr) return std::nullopt;
        std::optional<double> v = number_of(*l.node);
        std::string error;
        if (!v && dim != Dimension::dimensionless && l.node->as_string()) {
            const auto q = parse_quantity(l.node->as_string()->get(), dim);
            v = q.si;
            error = q.error;
        }
        if (v && *v > 0 && std::isfinite(*v)) return v;
        add(l.line, l.display,
            error.empty() ? "expected " + what + ", found " + describe(*l.node) : error);
        bad(path);
        return std::nullopt;
    }

    // One of `names` (a string); absent or not one of them: nothing.
    std::optional<std::string> choice(std::string_view path, const std::string& expected,
                                      std::initializer_list<std::string_view> names) {
        const Lookup l = find(path);
        if (l.node == nullptr) return std::nullopt;
        if (const auto* s = l.node->as_string()) {
            for (std::string_view n : names)
                if (s->get() == n) return s->get();
        }
        add(l.line, l.display, "expected " + expected + ", found " + describe(*l.node));
        bad(path);
        return std::nullopt;
    }

    void read_integration(CaseRun& run) {
        CaseIntegration& in = run.integration;
        if (const auto m = choice("integration.method",
                                  "\"rk4\" (fixed step DT1, DT2), \"dopri5\" (adaptive, located "
                                  "events) or \"ros34pw2\" (adaptive, linearly implicit, located "
                                  "events)",
                                  {"rk4", "dopri5", "ros34pw2"})) {
            in.method = parse_method(*m);
            IntegratorSettings settings;
            settings.method = *in.method;
            const Lookup l = find("integration.method");
            if (integrator_problem(settings, run.options))  // the 1973 call sequence
                add(l.line, l.display,
                    "expected \"rk4\" under the 1973 call sequence (model.equations = \"1973\" "
                    "or model.lagged_bridle = true: its right-hand side keeps SUBR's memory "
                    "between calls, which rejected steps and event searches would corrupt), "
                    "found \"" +
                        *m + "\"");
        }
        in.rtol = positive("integration.rtol", Dimension::dimensionless,
                           "a relative tolerance (a number > 0, such as 1e-6)");
        in.atol = positive("integration.atol", Dimension::dimensionless,
                           "an absolute tolerance (a number > 0, such as 1e-6)");
        in.max_step = positive("integration.max_step", Dimension::time,
                               "a largest step > 0 in s (a number, or a string such as \"0.5 s\")");
        if (const auto r = choice("integration.rk4_stability",
                                  "\"stop\", \"warn\" or \"off\" (what a fixed step beyond "
                                  "RK4's stability limit for the riser does)",
                                  {"stop", "warn", "off"})) {
            using S = IntegratorSettings::Rk4Stability;
            in.rk4_stability = *r == "stop" ? S::stop : *r == "warn" ? S::warn : S::off;
        }
        if (const Lookup l = find("integration.max_evaluations"); l.node != nullptr) {
            const auto* i = l.node->as_integer();
            if (i != nullptr && i->get() > 0) {
                in.max_evaluations = static_cast<long>(i->get());
            } else {
                add(l.line, l.display,
                    "expected a whole number of right-hand-side evaluations > 0 (such as "
                    "100000000), found " +
                        describe(*l.node));
                bad("integration.max_evaluations");
            }
        }
    }

    void read_aero(AeroTables& a, const std::string& body) {
        const std::string mach_key = body + ".aero.mach";
        const std::string alpha_key = body + ".aero.alpha";
        const auto mach = series(mach_key);
        const auto alpha = series(alpha_key);
        const bool shape = !is_bad(mach_key) && !is_bad(alpha_key);
        const auto table = [&](const char* name) {
            const std::string path = body + ".aero." + name;
            Table2D t{mach, alpha,
                      grid(path, mach.size(), alpha.size(), shape, mach_key, alpha_key)};
            if (!shape) bad(path);
            return t;
        };
        a.axial = table("axial");
        a.normal = table("normal");
        a.moment = table("moment");
        a.damping_moment = table("damping_moment");
    }

    // `table_required`: false under inflation by stages without a table.
    void read_decelerator_tables(Decelerator& d, bool table_required) {
        auto& inf = d.inflation;
        inf.time = series("decelerator.inflation.time", table_required);
        inf.area = series("decelerator.inflation.area", table_required);
        inf.added_mass = series("decelerator.inflation.added_mass", table_required);
        inf.pitch_inertia = series("decelerator.inflation.pitch_inertia", table_required);
        same_length("decelerator.inflation", "time", inf.time.size(),
                    {{"area", &inf.area},
                     {"added_mass", &inf.added_mass},
                     {"pitch_inertia", &inf.pitch_inertia}});
        read_aero(d.aero, "decelerator");
    }

    void read_spring_constant(Riser& r) {
        auto& k = r.spring_constant;
        k.x = series("riser.spring_constant.tension");
        k.y = series("riser.spring_constant.stiffness");
        same_length("riser.spring_constant", "tension", k.x.size(), {{"stiffness", &k.y}});
    }

    void read_gust(Table1D& g) {
        // No gust table: still air (one point, 0 m/s).
        const bool time_given = present("gust.time");
        const bool velocity_given = present("gust.velocity");
        const bool given = time_given || velocity_given;
        g.x = series("gust.time", given);
        g.y = series("gust.velocity", given);
        if (!given) {
            g = {{0.0}, {0.0}};
            return;
        }
        same_length("gust", "time", g.x.size(), {{"velocity", &g.y}});
    }

    // --- decelerator.opening: inflation by stages ----------------------------
    //
    // An optional table with an array of stage tables: the rows of the
    // schema's opening tables (input_schema(), InputRow::table), read here
    // with the table's forms of value and message (a range in the expected
    // form, the stage's line for a missing key). A new key of either table
    // is a new schema row; nothing here changes.

    // A quantity of `dim` at `n` (a number in SI or a string with a unit;
    // dynamic pressures: a number in Pa or a string in Pa, kPa, N/m^2,
    // lbf/ft^2), inside [low, high] (`low_open`: > low).
    std::optional<double> opening_value(const toml::node* n, const std::string& display,
                                        Dimension dim, bool pressure, double low, double high,
                                        bool low_open, int fallback_line) {
        const std::string unit_text = pressure ? "Pa" : std::string(si_unit(dim));
        const std::string expected =
            pressure ? std::string(
                           "a dynamic pressure (a number in Pa, or a string such as "
                           "\"5 kPa\")")
                     : expected_quantity(dim);
        if (n == nullptr) {
            add(fallback_line, display,
                "expected " + expected + ", found no value (the key is required)");
            return std::nullopt;
        }
        std::optional<double> v = number_of(*n);
        if (!v && n->as_string()) {
            const std::string& text = n->as_string()->get();
            if (pressure) {
                static const std::pair<const char*, double> kUnits[] = {
                    {"Pa", 1.}, {"kPa", 1000.}, {"N/m^2", 1.}, {"lbf/ft^2", 47.88025898}};
                double number = 0;
                const auto start = text.find_first_not_of(' ');
                const char* b = text.data() + (start == std::string::npos ? text.size() : start);
                const auto r = std::from_chars(b, text.data() + text.size(), number);
                std::string unit(r.ptr, text.data() + text.size());
                unit.erase(0, unit.find_first_not_of(' '));
                unit.erase(unit.find_last_not_of(' ') + 1);
                if (r.ec == std::errc())
                    for (const auto& [name, factor] : kUnits)
                        if (unit == name) v = number * factor;
                if (!v) {
                    add(line_of(*n), display, "expected " + expected + ", found " + describe(*n));
                    return std::nullopt;
                }
            } else {
                const auto q = parse_quantity(text, dim);
                if (!q.si) {
                    add(line_of(*n), display, q.error);
                    return std::nullopt;
                }
                v = q.si;
            }
        }
        if (!v) {
            add(line_of(*n), display, "expected " + expected + ", found " + describe(*n));
            return std::nullopt;
        }
        if (!std::isfinite(*v) || (low_open ? !(*v > low) : !(*v >= low)) || !(*v <= high)) {
            add(line_of(*n), display,
                "expected " + expected + " " + (low_open ? "> " : "in [") + shortest(low) +
                    (low_open ? ", <= " : ", ") + shortest(high) + (low_open ? "" : "]") + " " +
                    unit_text + ", found " + shortest(*v) + " " + unit_text);
            return std::nullopt;
        }
        return v;
    }

    void opening_table_keys(const toml::table& t, const std::string& display,
                            const std::vector<std::string>& keys) {
        for (auto&& [k, node] : t) {
            const std::string key(k.str());
            if (std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
            std::string list;
            for (const std::string& name : keys) list += (list.empty() ? "" : ", ") + name;
            add(static_cast<int>(k.source().begin.line), display + "." + clip(key),
                "expected a key of " + display + " (" + list + "), found the unknown key \"" +
                    clip(key) + "\"");
        }
    }

    // One disreef trigger: a table with one key naming the quantity.
    void read_trigger(const toml::node& n, const std::string& display,
                      std::vector<DisreefTrigger>& out) {
        std::string names;
        for (const TriggerKey& kind : disreef_trigger_keys())
            names += (names.empty() ? "" : ", ") + std::string(kind.key);
        const std::string expected = "a trigger: a table with one of " + names +
                                     " (such as { time_from_line_stretch = \"10 s\" })";
        const auto* t = n.as_table();
        if (t == nullptr || t->size() != 1) {
            add(line_of(n), display,
                "expected " + expected + ", found " + describe(n) +
                    (t ? " of " + std::to_string(t->size()) + " keys" : ""));
            return;
        }
        const auto first = t->begin();
        const toml::key& k = first->first;
        const toml::node& value = first->second;
        for (const TriggerKey& kind : disreef_trigger_keys()) {
            if (k.str() != kind.key) continue;
            const std::string key(kind.key);
            const auto v = opening_value(&value, display + "." + key, kind.dimension, kind.pressure,
                                         kind.low, kind.high, false, line_of(n));
            if (v) out.push_back({kind.quantity, kind.falls_below, *v});
            return;
        }
        add(static_cast<int>(k.source().begin.line), display + "." + clip(k.str()),
            "expected " + expected + ", found the unknown key \"" + clip(k.str()) + "\"");
    }

    static std::string key_of(const InputRow& r) {
        return std::string(r.path.substr(r.path.rfind('.') + 1));
    }

    // The keys of an opening's table: its rows' and its inner tables'.
    static std::vector<std::string> table_keys(const InputTable& t) {
        std::vector<std::string> keys;
        for (const InputRow* r : rows_of(t)) keys.push_back(key_of(*r));
        const InputTable& stages = opening_stage_table();
        if (&t == &opening_table())
            keys.emplace_back(stages.path.substr(stages.path.rfind('.') + 1));
        return keys;
    }

    // Row `r`'s key of table `t` (at `where`; `line`, the table's, for a
    // missing key) into entry `index` of the case's opening, or its default
    // when absent; false when refused.
    bool opening_input(const toml::table& t, const std::string& where, int line, const InputRow& r,
                       Case& c, std::size_t index) {
        const std::string key = key_of(r);
        const std::string display = where + "." + key;
        const toml::node* n = t.get(key);
        switch (r.kind) {
            case InputKind::real: {
                if (n == nullptr && !r.required()) {
                    double v = 0;
                    const auto d = r.default_value;
                    std::from_chars(d.data(), d.data() + d.size(), v);
                    r.access.real_in(c, index) = v;
                    return true;
                }
                // `> 0` when the sign is positive from a range that starts at 0.
                const bool low_open = r.sign == Sign::positive && r.low <= 0;
                const auto v =
                    opening_value(n, display, r.dimension, false, r.low, r.high, low_open, line);
                if (v) r.access.real_in(c, index) = *v;
                return v.has_value();
            }
            case InputKind::flag: {
                const auto bar = r.words.find('|');
                const std::string no =
                    r.words.empty() ? "false" : std::string(r.words.substr(0, bar));
                const std::string yes =
                    r.words.empty() ? "true" : std::string(r.words.substr(bar + 1));
                bool& flag = r.access.flag_in(c, index);
                if (n == nullptr) {
                    flag = r.default_value == yes || r.default_value == "\"" + yes + "\"";
                    return true;
                }
                if (r.words.empty() && n->as_boolean()) {
                    flag = n->as_boolean()->get();
                    return true;
                }
                const auto* s = r.words.empty() ? nullptr : n->as_string();
                if (s && (s->get() == no || s->get() == yes)) {
                    flag = s->get() == yes;
                    return true;
                }
                add(line_of(*n), display,
                    "expected " + std::string(r.range_reason) + ", found " + describe(*n));
                return false;
            }
            case InputKind::triggers: {
                auto& out = r.access.triggers_in(c, index);
                if (n == nullptr) return true;
                const std::size_t before = problems.size();
                if (const auto* list = n->as_array()) {
                    for (std::size_t k = 0; k < list->size(); ++k)
                        read_trigger(*list->get(k), display + "[" + std::to_string(k + 1) + "]",
                                     out);
                } else {
                    read_trigger(*n, display, out);
                }
                return problems.size() == before;
            }
            default:
                return false;  // no such row in an opening's table
        }
    }

    // [decelerator.opening] and its stages, row by row of the schema's
    // opening tables; the relations between them at the stages' lines.
    void read_opening(Case& c, bool table_given) {
        const Lookup l = find(opening_table().path);
        if (l.node == nullptr) return;
        const std::string at = l.display;
        const auto* t = l.node->as_table();
        if (t == nullptr) {
            add(l.line, at,
                "expected a table of keys (a [decelerator.opening] section), found " +
                    describe(*l.node));
            return;
        }
        opening_table_keys(*t, at, table_keys(opening_table()));
        c.decelerator.opening.emplace();
        // Given, the table's added mass and inertia win over the shape's.
        c.decelerator.opening->air_mass_from_table = table_given;
        const int line = l.line;
        bool ok = true;
        for (const InputRow* r : rows_of(opening_table()))
            ok = opening_input(*t, at, line, *r, c, 0) && ok;
        // A key the case does not have as an input (a deployment's at line
        // stretch) is refused where it is given.
        for (const InputRow* r : rows_of(opening_table()))
            if (const toml::node* n = t->get(key_of(*r)))
                if (const std::string why = input_absent(c, *r, 0); ok && !why.empty()) {
                    add(line_of(*n), at + "." + key_of(*r), why);
                    ok = false;
                }
        const std::string stages_key = table_keys(opening_table()).back();
        const toml::node* stages = t->get(stages_key);
        const auto* array = stages ? stages->as_array() : nullptr;
        if (array == nullptr || array->empty()) {
            add(stages ? line_of(*stages) : line, at + "." + stages_key,
                "expected an array of stage tables ([[decelerator.opening.stages]] entries, the "
                "last full open), found " +
                    (stages ? (array ? std::string("an empty array") : describe(*stages))
                            : std::string("no value (the key is required)")));
            c.decelerator.opening.reset();
            return;
        }
        std::vector<int> stage_lines;
        for (std::size_t i = 0; i < array->size(); ++i) {
            const toml::node& e = *array->get(i);
            const std::string where = at + "." + stages_key + "[" + std::to_string(i + 1) + "]";
            c.decelerator.opening->stages.emplace_back();
            stage_lines.push_back(line_of(e));
            const auto* st = e.as_table();
            if (st == nullptr) {
                add(line_of(e), where, "expected a stage table, found " + describe(e));
                ok = false;
                continue;
            }
            opening_table_keys(*st, where, table_keys(opening_stage_table()));
            for (const InputRow* r : rows_of(opening_stage_table()))
                ok = opening_input(*st, where, line_of(e), *r, c, i) && ok;
        }
        if (!ok || !opening_relations(*c.decelerator.opening, *t, at, line, stage_lines))
            c.decelerator.opening.reset();
    }

    // The relations between the opening's inputs, at the stages' lines, then
    // anything else the component refuses; true when none fails.
    bool opening_relations(const OpeningModel& o, const toml::table& t, const std::string& at,
                           int line, const std::vector<int>& stage_lines) {
        bool related = true;
        double previous = o.initial_drag_area;
        std::string previous_name = "initial_drag_area";
        for (std::size_t i = 0; i < o.stages.size(); ++i) {
            const OpeningStage& s = o.stages[i];
            const std::string where = at + ".stages[" + std::to_string(i + 1) + "]";
            const bool last = i + 1 == o.stages.size();
            if (!s.skipped && s.drag_area < previous) {
                add(stage_lines[i], where + ".drag_area",
                    "expected a steady drag area >= " + shortest(previous) + " m^2 (that of " +
                        previous_name + ": the stages open in order), found " +
                        shortest(s.drag_area) + " m^2");
                related = false;
            }
            if (!s.skipped && s.drag_area >= previous) {
                previous = s.drag_area;
                previous_name = "stages[" + std::to_string(i + 1) + "]";
            }
            if (last && s.skipped) {
                add(stage_lines[i], where + ".skipped",
                    "expected the last stage (full open) not skipped, found skipped = true");
                related = false;
            }
            if (!last && !s.skipped && s.disreef.empty()) {
                add(stage_lines[i], where + ".disreef",
                    "expected a disreef trigger for a reefed stage (every stage but the last, "
                    "such as disreef = { time_from_line_stretch = \"10 s\" }), found none");
                related = false;
            }
        }
        if (!related) return false;
        for (const OpeningProblem& p : check_opening_input(o)) {
            related = false;
            // At the key's line when the field is a key of the table.
            const toml::node* key = t.get(p.field);
            add(key ? line_of(*key) : line, at + "." + p.field,
                "expected " + p.message + ", found otherwise");
        }
        return related;
    }

    // --- validate_case(), in key paths --------------------------------------

    struct Reference {
        std::string path;  // logical key path, without indices
        std::string display;
        int line = 0;
        std::string given;  // the value as the file gives it, when a string with a unit
    };

    // "SSPI(3)" -> decelerator.inflation.area[3] at the element's line.
    Reference reference(std::string_view name) {
        std::vector<std::size_t> index;
        std::string_view base = name;
        if (const auto open = name.find('('); open != std::string_view::npos) {
            base = name.substr(0, open);
            std::string_view rest = name.substr(open + 1);
            while (!rest.empty() && rest.front() != ')') {
                std::size_t v = 0;
                const auto r = std::from_chars(rest.data(), rest.data() + rest.size(), v);
                index.push_back(v);
                rest.remove_prefix(static_cast<std::size_t>(r.ptr - rest.data()));
                if (!rest.empty() && rest.front() == ',') rest.remove_prefix(1);
                if (r.ec != std::errc()) break;
            }
        }
        const InputRow* key = find_input_by_fortran(base);
        if (key == nullptr) return {std::string(name), std::string(name), 0, {}};
        const Lookup l = find(key->path);
        Reference ref{std::string(key->path), l.display, l.line < 0 ? 0 : l.line, {}};
        const toml::node* n = l.node;
        for (const std::size_t i : index) {
            ref.display += "[" + std::to_string(i) + "]";
            const auto* a = n ? n->as_array() : nullptr;
            n = a && i >= 1 && i <= a->size() ? a->get(i - 1) : nullptr;
            if (n) ref.line = line_of(*n);
        }
        const Dimension dim = key->dimension;
        // A value given in another unit than the message's (SI; degrees for angles).
        if (n && n->is_string() && dim != Dimension::angle && dim != Dimension::angular_rate) {
            const std::string& text = n->as_string()->get();
            const auto q = parse_quantity(text, dim);
            const auto start = text.find_first_not_of(" +");
            double number = 0;
            if (start != std::string::npos)
                std::from_chars(text.data() + start, text.data() + text.size(), number);
            if (q.si && *q.si != number) {
                ref.given = " (in " + std::string(si_unit(dim)) + "; the file gives \"" +
                            clip(text) + "\")";
            }
        }
        return ref;
    }

    void validate(const Case& c) {
        for (const InputProblem& p : validate_case(c)) {
            std::vector<Reference> refs;
            std::size_t start = 0;
            int depth = 0;
            for (std::size_t i = 0; i <= p.field.size(); ++i) {
                if (i < p.field.size() && p.field[i] == '(') ++depth;
                if (i < p.field.size() && p.field[i] == ')') --depth;
                if (i == p.field.size() || (p.field[i] == ',' && depth == 0)) {
                    refs.push_back(reference(std::string_view(p.field).substr(start, i - start)));
                    start = i + 1;
                }
            }
            // A value already refused is not checked again.
            if (std::any_of(refs.begin(), refs.end(),
                            [&](const Reference& r) { return is_bad(r.path); }))
                continue;
            std::string field;
            for (const auto& r : refs) field += (field.empty() ? "" : ", ") + r.display;
            add(refs.front().line, field, p.message + (refs.size() == 1 ? refs.front().given : ""));
        }
    }

    std::vector<Layer> layers_;
    KnownKeys& known_;
    const std::string& file_;
    int run_number_;
    std::set<std::string> bad_;
    std::set<std::string> read_;  // the scalar inputs read so far
    std::set<std::string> reported_tables_;
};

class FileReader {
  public:
    FileReader(const toml::table& root, std::string file) : root_(root), file_(std::move(file)) {}

    // [sequence] phases = ["drogue", "main"]: one name per [[runs]] entry;
    // every phase but the last releases its decelerator.
    void read_sequence(CaseFile& out, const std::vector<Layer>& overlays, bool multi) {
        known_.add("sequence.phases");
        const toml::node* node = root_.get("sequence");
        if (node == nullptr) return;
        const auto* table = node->as_table();
        const toml::node* phases = table ? table->get("phases") : nullptr;
        const auto* array = phases ? phases->as_array() : nullptr;
        std::vector<std::string> names;
        if (array)
            for (std::size_t i = 0; i < array->size(); ++i) {
                const auto* s = array->get(i)->as_string();
                if (s == nullptr || s->get().empty() ||
                    std::find(names.begin(), names.end(), s->get()) != names.end()) {
                    names.clear();
                    break;
                }
                names.push_back(s->get());
            }
        const std::size_t runs = multi ? overlays.size() : 1;
        if (names.size() < 2 || names.size() != runs) {
            add(line_of(phases ? *phases : *node), "sequence.phases",
                "expected an array of " +
                    std::string(runs < 2 ? "two or more" : std::to_string(runs)) +
                    " distinct phase names, one per [[runs]] entry (the phases of the flight in "
                    "order, such as [\"drogue\", \"main\"]), found " +
                    (phases ? describe(*phases) : std::string("no value (the key is required)")));
            return;
        }
        bool ok = true;
        for (std::size_t i = 0; i + 1 < names.size(); ++i) {
            const auto& opening = out.runs[i].input.decelerator.opening;
            if (opening && !opening->release.empty()) continue;
            add(overlays[i].line, overlays[i].prefix + "decelerator.opening.release",
                "expected the release of phase \"" + names[i] +
                    "\"'s decelerator (a trigger "
                    "such as release = { altitude_below = \"3000 m\" } in its "
                    "[decelerator.opening]: the phase \"" +
                    names[i + 1] + "\" starts there), found none");
            ok = false;
        }
        if (ok) out.sequence = std::move(names);
    }

    CaseFile read() {
        CaseFile out;
        out.file = file_;
        known_.add("runs");
        read_outputs(out.outputs);

        // The runs and their problems; a problem of the top level is found in
        // every run that reads it.
        std::vector<std::vector<Found>> found;
        std::vector<Layer> overlays;
        const Layer top{&root_, "", 0};
        bool multi = false;
        if (const toml::node* runs = root_.get("runs")) {
            multi = true;
            const auto* array = runs->as_array();
            if (array == nullptr || array->empty()) {
                add(line_of(*runs), "runs",
                    "expected an array of tables ([[runs]] entries, one per run), found " +
                        (array ? std::string("an empty array") : describe(*runs)));
            } else {
                for (std::size_t i = 0; i < array->size(); ++i) {
                    const toml::node& e = *array->get(i);
                    const std::string name = "runs[" + std::to_string(i + 1) + "]";
                    if (!e.is_table()) {
                        add(line_of(e), name,
                            "expected a table of the keys this run overrides (a [[runs]] entry), "
                            "found " +
                                describe(e));
                        continue;
                    }
                    overlays.push_back({e.as_table(), name + ".", line_of(e)});
                }
            }
        }
        // Without a usable [[runs]] entry the top level is read as one run,
        // so that its own problems are found too.
        if (overlays.empty()) {
            overlays.push_back(top);
            multi = false;
        }

        int number = 0;
        for (const Layer& overlay : overlays) {
            std::vector<Layer> layers{overlay};
            if (multi) layers.push_back(top);
            RunReader reader(layers, known_, file_, ++number);
            out.runs.push_back(reader.read());
            found.push_back(std::move(reader.problems));
        }

        read_sequence(out, overlays, multi);

        // Unknown keys.
        walk(root_, "", "");
        if (multi) {
            for (const Layer& overlay : overlays) walk(*overlay.table, "", overlay.prefix);
        }

        merge(found, multi);
        if (!problems_.empty()) {
            std::stable_sort(problems_.begin(), problems_.end(), [](const auto& a, const auto& b) {
                const int la = a.first > 0 ? a.first : INT_MAX;
                const int lb = b.first > 0 ? b.first : INT_MAX;
                return la < lb;
            });
            std::vector<InputProblem> problems;
            for (auto& [line, p] : problems_) problems.push_back(std::move(p));
            throw CaseFileError(std::move(problems));
        }
        return out;
    }

  private:
    void add(int line, std::string field, std::string message) {
        problems_.emplace_back(
            line, InputProblem{file_, line > 0 ? "line " + std::to_string(line) : std::string(),
                               std::move(field), std::move(message)});
    }

    void read_outputs(CaseOutputs& o) {
        const std::filesystem::path dir = std::filesystem::path(file_).parent_path();
        const auto one = [&](const char* name, std::string& out) {
            const std::string path = std::string("outputs.") + name;
            known_.add(path);
            const toml::node* group = root_.get("outputs");
            if (group == nullptr) return;
            const auto* t = group->as_table();
            if (t == nullptr) {
                if (std::string_view(name) == "csv") {
                    add(line_of(*group), "outputs",
                        "expected a table of keys (an [outputs] section or { ... }), found " +
                            describe(*group));
                }
                return;
            }
            const toml::node* n = t->get(name);
            if (n == nullptr) return;
            const auto* s = n->as_string();
            if (s == nullptr || s->get().empty()) {
                add(line_of(*n), path,
                    "expected a file name (a path relative to the case file's directory), "
                    "found " +
                        (s ? std::string("an empty string") : describe(*n)));
                return;
            }
            const std::filesystem::path p(s->get());
            out = (p.is_absolute() || dir.empty() ? p : dir / p).lexically_normal().string();
        };
        one("csv", o.csv);
        one("listing", o.listing);
        one("summary", o.summary);
        one("plots", o.plots);
    }

    // Reports the keys of `t` (at logical path `path`) that no run reads.
    void walk(const toml::table& t, const std::string& path, const std::string& prefix) {
        for (auto&& [k, node] : t) {
            const std::string key(k.str());
            const std::string p = path.empty() ? key : path + "." + key;
            if (path.empty() && prefix.empty() && key == "runs") continue;
            // A study's table (study/dispersions.hpp reads it); a run ignores it.
            if (path.empty() && prefix.empty() && key == "dispersions") continue;
            if (path.empty() && !prefix.empty() && (key == "runs" || key == "outputs")) {
                add(static_cast<int>(k.source().begin.line), prefix + key,
                    "expected a key that a run may override, found \"" + key + "\" (" +
                        (key == "runs" ? "runs do not nest" : "outputs are shared by every run") +
                        ": give it at the top level)");
                continue;
            }
            if (key.find('.') == std::string::npos && known_.leaf(p)) {
                // A unit key goes with its array, in the same table.
                const std::string array = key.size() > 5 && key.ends_with("_unit")
                                              ? key.substr(0, key.size() - 5)
                                              : std::string();
                if (!array.empty() && known_.leaf(path.empty() ? array : path + "." + array) &&
                    t.get(array) == nullptr) {
                    add(static_cast<int>(k.source().begin.line), prefix + p,
                        "expected the array " + array + " beside its unit key, found no " + array +
                            " in this table");
                }
                continue;
            }
            if (key.find('.') == std::string::npos && known_.table(p)) {
                if (const auto* sub = node.as_table()) walk(*sub, p, prefix);
                continue;
            }
            unknown(static_cast<int>(k.source().begin.line), path, key, prefix);
        }
    }

    void unknown(int line, const std::string& parent, const std::string& key,
                 const std::string& prefix) {
        auto kids = known_.children(parent);
        if (!prefix.empty() && parent.empty()) {
            kids.erase(
                std::remove_if(kids.begin(), kids.end(),
                               [](const std::string& k) { return k == "runs" || k == "outputs"; }),
                kids.end());
        }
        std::string list;
        for (const auto& k : kids) list += (list.empty() ? "" : ", ") + k;
        std::string best;
        std::size_t best_distance = 3;
        for (const auto& k : kids) {
            const std::size_t d = edit_distance(key, k);
            if (d < best_distance && d <= std::max<std::size_t>(1, key.size() / 3)) {
                best = k;
                best_distance = d;
            }
        }
        const std::string display = clip(prefix + (parent.empty() ? key : parent + "." + key));
        add(line, display,
            "expected " + (parent.empty() ? std::string("a top-level key") : "a key of " + parent) +
                " (" + list + "), found the unknown key \"" + clip(key) + "\"" +
                (best.empty() ? "" : " (did you mean \"" + best + "\"?)"));
    }

    // One problem per (line, field, message); in a file with [[runs]], a
    // problem of the top level found in some runs only says in which.
    void merge(const std::vector<std::vector<Found>>& found, bool multi) {
        std::vector<std::pair<Found, std::vector<int>>> merged;
        for (std::size_t r = 0; r < found.size(); ++r) {
            for (const Found& f : found[r]) {
                auto it = std::find_if(merged.begin(), merged.end(), [&](const auto& m) {
                    return m.first.line == f.line && m.first.field == f.field &&
                           m.first.message == f.message;
                });
                if (it == merged.end()) {
                    merged.push_back({f, {static_cast<int>(r) + 1}});
                } else if (it->second.back() != static_cast<int>(r) + 1) {
                    it->second.push_back(static_cast<int>(r) + 1);
                }
            }
        }
        for (auto& [f, runs] : merged) {
            std::string message = f.message;
            if (multi && !f.field.starts_with("runs[") && runs.size() < found.size()) {
                message += runs.size() == 1 ? " (in run " : " (in runs ";
                for (std::size_t i = 0; i < runs.size(); ++i)
                    message += (i ? ", " : "") + std::to_string(runs[i]);
                message += ")";
            }
            add(f.line, f.field, message);
        }
    }

    const toml::table& root_;
    std::string file_;
    KnownKeys known_;
    std::vector<std::pair<int, InputProblem>> problems_;
};

// Text refused before toml++ parses it, with a message that says what to
// write instead: a non-ASCII character outside strings and comments (never
// valid TOML there; usually a unit glued to a number), and a backslash of a
// basic string followed by a non-ASCII character. These are where toml++ 3.3
// reaches __builtin_unreachable() (marzer/tomlplusplus#295); the headers
// paraload compiles carry upstream's fix (cmake/patched_toml.cmake), so this
// check gives the message and is not what keeps the parse defined.
struct TextProblem {
    int line = 0;
    std::string message;
};

std::optional<TextProblem> unsafe_text(std::string_view t) {
    int line = 1;
    std::size_t line_start = 0;
    const auto column = [&](std::size_t i) {
        int c = 1;
        for (std::size_t k = line_start; k < i; ++k)
            if ((static_cast<unsigned char>(t[k]) & 0xC0) != 0x80) ++c;
        return c;
    };
    const auto byte = [&](std::size_t k) {
        return k < t.size() ? static_cast<unsigned>(static_cast<unsigned char>(t[k])) : 0u;
    };
    const auto code_point = [&](std::size_t i) {
        unsigned cp = byte(i);
        const int extra = cp >= 0xF0 ? 3 : cp >= 0xE0 ? 2 : cp >= 0xC0 ? 1 : 0;
        cp &= extra == 3 ? 0x07u : extra == 2 ? 0x0Fu : extra == 1 ? 0x1Fu : 0xFFu;
        for (int k = 1; k <= extra; ++k) cp = (cp << 6) | (byte(i + k) & 0x3Fu);
        char buf[16];
        std::snprintf(buf, sizeof buf, "U+%04X", cp);
        return std::string(buf);
    };
    const auto blank = [&](std::size_t k) {
        return k < t.size() && (t[k] == ' ' || t[k] == '\t' || t[k] == '\r');
    };
    const auto glued = [](char p) {
        return std::isalnum(static_cast<unsigned char>(p)) || p == '_' || p == '+' || p == '-' ||
               p == '.';
    };
    const auto ends_value = [](char p) {
        return p == ' ' || p == '\t' || p == '\r' || p == ',' || p == ']' || p == '}';
    };
    enum class In { code, comment, basic, literal, multi_basic, multi_literal };
    In in = In::code;
    // In a bare value once a quote has been glued to it (12.36"m²", 12.36N""m²"):
    // toml++ reads such a value on to the next value terminator, quotes
    // included, so no quote starts a string before that terminator.
    bool bare_value = false;
    for (std::size_t i = 0; i < t.size(); ++i) {
        const char c = t[i];
        if (c == '\n') {
            ++line;
            line_start = i + 1;
            bare_value = false;
            if (in == In::comment || in == In::basic || in == In::literal) in = In::code;
            continue;
        }
        const std::string_view rest = t.substr(i);
        switch (in) {
            case In::code:
                if (ends_value(c)) bare_value = false;
                if (c == '#') {
                    in = In::comment;
                } else if ((c == '"' || c == '\'') &&
                           (bare_value || (i > line_start && glued(t[i - 1])))) {
                    // A quote (or three) glued to a bare value: checked as bare text.
                    bare_value = true;
                } else if (rest.starts_with(R"(""")")) {
                    in = In::multi_basic;
                    i += 2;
                } else if (rest.starts_with(R"(''')")) {
                    in = In::multi_literal;
                    i += 2;
                } else if (c == '"') {
                    in = In::basic;
                } else if (c == '\'') {
                    in = In::literal;
                } else if (byte(i) >= 0x80) {
                    return TextProblem{
                        line, "expected valid TOML, found the character " + code_point(i) +
                                  " outside quotes at column " + std::to_string(column(i)) +
                                  " (a value with a unit is a string: \"12.36 m²\")"};
                }
                break;
            case In::comment:
                break;
            case In::basic:
            case In::multi_basic:
                if (c == '\\') {
                    std::size_t k = i + 1;
                    while (blank(k)) ++k;
                    if (byte(k) >= 0x80) {
                        // A backslash (and blanks), then a non-ASCII character:
                        // toml++ 3.3 skips whitespace after the backslash and
                        // asks whether that character is whitespace.
                        return TextProblem{
                            line,
                            "expected valid TOML that the TOML library can read, found a "
                            "backslash at column " +
                                std::to_string(column(i)) + " followed by the character " +
                                code_point(k) +
                                " (toml++ 3.3 cannot read it: remove the backslash)"};
                    }
                    if (in == In::multi_basic && k < t.size() && t[k] == '\n') {
                        // A line-ending backslash: toml++ skips the blanks and
                        // line ends after it.
                        while (blank(k) || (k < t.size() && t[k] == '\n')) ++k;
                        if (byte(k) >= 0x80) {
                            return TextProblem{
                                line,
                                "expected valid TOML that the TOML library can read, found a "
                                "line-ending backslash at column " +
                                    std::to_string(column(i)) + " followed by the character " +
                                    code_point(k) +
                                    " (toml++ 3.3 cannot read it: remove the backslash or start "
                                    "the next line with an ASCII character)"};
                        }
                    }
                    if (i + 1 < t.size() && t[i + 1] != '\n') ++i;  // the escaped character
                } else if (in == In::basic && c == '"') {
                    in = In::code;
                } else if (in == In::multi_basic && rest.starts_with(R"(""")")) {
                    std::size_t k = i + 3;  // up to two more quotes belong to the string
                    while (k < t.size() && k < i + 5 && t[k] == '"') ++k;
                    i = k - 1;
                    in = In::code;
                }
                break;
            case In::literal:
                if (c == '\'') in = In::code;
                break;
            case In::multi_literal:
                if (rest.starts_with(R"(''')")) {
                    std::size_t k = i + 3;
                    while (k < t.size() && k < i + 5 && t[k] == '\'') ++k;
                    i = k - 1;
                    in = In::code;
                }
                break;
        }
    }
    return std::nullopt;
}

}  // namespace

InflationSchedule opening_stand_in_table(const Case& c) {
    const double inertia = c.decelerator.opening ? c.decelerator.opening->pitch_inertia : 1.;
    return {{c.run.start_time}, {0.}, {0.}, {inertia > 0. ? inertia : 1.}};
}

std::string format_case_problem(const InputProblem& p) {
    std::string s = p.file;
    if (!p.location.empty()) s += ":" + p.location;
    if (!p.field.empty()) s += ": " + p.field;
    return s + ": " + p.message;
}

CaseFileError::CaseFileError(std::vector<InputProblem> problems) : InputError(problems) {
    for (const auto& p : this->problems()) {
        if (!text_.empty()) text_ += '\n';
        text_ += format_case_problem(p);
    }
}

CaseFile parse_case_toml(std::string_view text, const std::string& file_name) {
    if (const auto bad = unsafe_text(text)) {
        throw CaseFileError(
            {InputProblem{file_name, "line " + std::to_string(bad->line), {}, bad->message}});
    }
    toml::table root;
    try {
        root = toml::parse(text, std::string_view(file_name));
    } catch (const toml::parse_error& e) {
        const auto& at = e.source().begin;
        throw CaseFileError(
            {InputProblem{file_name,
                          at.line > 0 ? "line " + std::to_string(at.line) : std::string(),
                          {},
                          "expected valid TOML, found a syntax error at column " +
                              std::to_string(at.column) + ": " + std::string(e.description())}});
    }
    return FileReader(root, file_name).read();
}

CaseFile read_case_file(const std::string& path) {
    std::string why;
    const auto text = read_input_file(path, why);
    if (!text)
        throw CaseFileError(
            {InputProblem{path, {}, {}, "expected a readable case file, found " + why}});
    return parse_case_toml(*text, path);
}

}  // namespace paraload
