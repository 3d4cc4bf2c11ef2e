#include "paraload/study/dispersions.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <set>
#include <span>
#include <stdexcept>

#include "paraload/io/case/toml_library.hpp"

namespace paraload::study {

namespace {

std::string number(double v) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

int line_of(const toml::node& n) {
    return static_cast<int>(n.source().begin.line);
}

std::string describe(const toml::node& n) {
    if (const auto* s = n.as_string()) {
        std::string q(s->get().substr(0, 60));
        return "the string \"" + q + (s->get().size() > 60 ? "...\"" : "\"");
    }
    if (const auto* i = n.as_integer()) return "the integer " + std::to_string(i->get());
    if (const auto* f = n.as_floating_point()) return "the number " + number(f->get());
    if (const auto* b = n.as_boolean())
        return std::string("the boolean ") + (b->get() ? "true" : "false");
    if (n.is_array()) return "an array";
    if (n.is_table()) return "a table";
    return "a date or time";
}

std::optional<double> number_of(const toml::node& n) {
    if (const auto* i = n.as_integer()) return static_cast<double>(i->get());
    if (const auto* f = n.as_floating_point()) return f->get();
    return std::nullopt;
}

const std::vector<std::pair<std::string_view, DistributionKind>> kinds = {
    {"normal", DistributionKind::normal},
    {"truncated_normal", DistributionKind::truncated_normal},
    {"uniform", DistributionKind::uniform},
    {"lognormal", DistributionKind::lognormal},
    {"triangular", DistributionKind::triangular},
    {"choice", DistributionKind::choice},
    {"bernoulli", DistributionKind::bernoulli},
};

// The parameters each distribution takes (beyond distribution and apply),
// and which of them are required.
struct Keys {
    std::vector<std::string_view> allowed, required;
};
Keys keys_of(DistributionKind k) {
    switch (k) {
        case DistributionKind::normal:
            return {{"mean", "sigma"}, {"sigma"}};
        case DistributionKind::truncated_normal:
            return {{"mean", "sigma", "lower", "upper"}, {"sigma", "lower", "upper"}};
        case DistributionKind::uniform:
            return {{"lower", "upper"}, {"lower", "upper"}};
        case DistributionKind::lognormal:
            return {{"median", "log_sigma"}, {"log_sigma"}};
        case DistributionKind::triangular:
            return {{"lower", "mode", "upper"}, {"lower", "upper"}};
        case DistributionKind::choice:
            return {{"values", "weights"}, {"values"}};
        case DistributionKind::bernoulli:
            return {{"probability"}, {"probability"}};
    }
    return {};
}

std::string list(const std::vector<std::string_view>& v) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (i) s += i + 1 == v.size() ? " or " : ", ";
        s += v[i];
    }
    return s;
}

// An input's kind and unit in a message: "m/s", "m/s, a table", "a flag".
std::string kind_text(const InputInfo& info) {
    if (info.is_flag) return "a flag";
    return std::string(si_unit(info.dimension)) + (info.is_table ? ", a table" : "");
}

// A flag's value as a case file writes it: "true", "peak".
std::string flag_word(const InputInfo& info, bool on) {
    return on ? info.on_word : info.off_word;
}

// The dispersion of `inputs` that already holds `path`, as its own input or
// in its `also`; nullptr when none.
struct Owner {
    const DispersedInput* input = nullptr;
    bool in_also = false;
};
Owner owner_of(std::span<const DispersedInput> inputs, const std::string& path) {
    for (const DispersedInput& other : inputs) {
        if (other.path == path) return {&other, false};
        for (const LinkedInput& l : other.also)
            if (l.path == path) return {&other, true};
    }
    return {};
}

class Reader {
  public:
    Reader(std::string file, const CaseInputs& schema) : file_(std::move(file)), schema_(schema) {}

    Dispersions read(const toml::table& root) {
        Dispersions d;
        const toml::node* top = root.get("dispersions");
        if (!top) return d;
        const toml::table* table = top->as_table();
        if (!table) {
            add(line_of(*top), "dispersions", "expected a table, found " + describe(*top));
            finish();
            return d;
        }
        const toml::node* correlation = nullptr;
        for (const auto& [key, node] : *table) {
            const std::string k(key.str());
            if (k == "seed") {
                const auto* i = node.as_integer();
                if (!i || i->get() < 0)
                    add(line_of(node), "dispersions.seed",
                        "expected an integer >= 0, found " + describe(node));
                else
                    d.seed = static_cast<std::uint64_t>(i->get());
            } else if (k == "sampling") {
                const auto* s = node.as_string();
                const auto sampling = s ? sampling_from_name(s->get()) : std::nullopt;
                if (!sampling)
                    add(line_of(node), "dispersions.sampling",
                        "expected \"mc\" or \"lhs\", found " + describe(node));
                else
                    d.sampling = sampling;
            } else if (k == "correlation") {
                correlation = &node;
            } else {
                entry(k, node, d);
            }
        }
        // toml++ iterates a table by key; the study's input order (which
        // keys the random numbers) is the file's.
        std::stable_sort(d.inputs.begin(), d.inputs.end(),
                         [](const auto& a, const auto& b) { return a.line < b.line; });
        if (correlation) d.correlation = read_correlation(*correlation, d);
        finish();
        return d;
    }

  private:
    // An input, or a table on the way to one ([dispersions.initial.velocity]).
    void entry(const std::string& path, const toml::node& node, Dispersions& d) {
        const std::string field = "dispersions." + path;
        const toml::table* t = node.as_table();
        if (!t) {
            add(line_of(node), field,
                "expected a table with a distribution (such as { distribution = \"normal\", "
                "sigma = ... }), found " +
                    describe(node));
            return;
        }
        if (!t->contains("distribution")) {
            bool any = false;
            for (const auto& [key, child] : *t) {
                if (child.is_table()) {
                    any = true;
                    entry(path + "." + std::string(key.str()), child, d);
                } else {
                    add(line_of(child), field + "." + std::string(key.str()),
                        "unknown key: " + field +
                            " has no distribution, so it is not an input's dispersion");
                }
            }
            if (!any && t->empty())
                add(line_of(node), field, "expected a distribution, found an empty table");
            return;
        }
        input(path, *t, d);
    }

    void input(const std::string& path, const toml::table& t, Dispersions& d) {
        const std::string field = "dispersions." + path;
        const int line = line_of(t);
        const auto info = schema_.describe(path);
        if (!info) {
            const std::string why = schema_.why_none(path);
            add(line, field,
                why.empty() ? "expected the path of an input, found \"" + path +
                                  "\", which is none (paraload schema lists them)"
                            : why);
            return;
        }
        if (const Owner owner = owner_of(d.inputs, path); owner.input) {
            add(line, field,
                "expected each input dispersed once, found it dispersed also at line " +
                    std::to_string(owner.input->line) + (owner.in_also ? " (its also)" : ""));
            return;
        }
        DispersedInput in;
        in.path = path;
        in.line = line;
        in.is_flag = info->is_flag;

        // distribution
        const toml::node& dist = *t.get("distribution");
        const auto* dist_name = dist.as_string();
        const auto kind = std::find_if(kinds.begin(), kinds.end(), [&](const auto& k) {
            return dist_name && k.first == dist_name->get();
        });
        if (kind == kinds.end()) {
            std::vector<std::string_view> names;
            for (const auto& k : kinds) names.push_back(k.first);
            add(line_of(dist), field + ".distribution",
                "expected " + list(names) + ", found " + describe(dist));
            return;
        }
        in.distribution.kind = kind->second;
        const bool bernoulli = kind->second == DistributionKind::bernoulli;
        if (info->is_flag && !bernoulli) {
            add(line_of(dist), field + ".distribution",
                "expected \"bernoulli\" for a flag (" + path + " is " + flag_word(*info, false) +
                    " or " + flag_word(*info, true) + "; probability = P sets it " +
                    flag_word(*info, true) + " in a fraction P of the cases), found " +
                    describe(dist));
            return;
        }
        if (!info->is_flag && bernoulli) {
            std::vector<std::string_view> names;
            for (const auto& k : kinds)
                if (k.second != DistributionKind::bernoulli) names.push_back(k.first);
            add(line_of(dist), field + ".distribution",
                "expected " + list(names) + " for an input of numbers (" + path + ", in " +
                    kind_text(*info) + "; a bernoulli draws a flag), found " + describe(dist));
            return;
        }

        // apply
        if (const toml::node* a = t.get("apply")) {
            const auto* s = a->as_string();
            const std::string v = s ? s->get() : "";
            if (v == "absolute")
                in.application = Application::absolute;
            else if (v == "relative")
                in.application = Application::relative;
            else if (v == "factor")
                in.application = Application::factor;
            else {
                add(line_of(*a), field + ".apply",
                    "expected \"absolute\", \"relative\" or \"factor\", found " + describe(*a));
                return;
            }
            if (info->is_flag && in.application != Application::absolute) {
                add(line_of(*a), field + ".apply",
                    "expected no apply for a flag (the draw is the flag's value: 1 " +
                        flag_word(*info, true) + ", 0 " + flag_word(*info, false) + "), found " +
                        describe(*a));
                return;
            }
        }
        if (info->is_table && in.application != Application::factor) {
            add(line, field,
                "expected apply = \"factor\" for a table (" + path +
                    " is a table; a factor multiplies every value), found apply = \"" +
                    std::string(application_name(in.application)) + "\"");
            return;
        }
        if (in.application == Application::relative &&
            kind->second == DistributionKind::lognormal) {
            add(line_of(dist), field + ".distribution",
                "expected a lognormal with apply = \"factor\" or \"absolute\", found apply = "
                "\"relative\" (nominal * (1 + q) of a lognormal q is not lognormal)");
            return;
        }
        in.nominal = in.application == Application::factor ? 1.0 : info->nominal;

        // the parameters
        const Keys keys = keys_of(kind->second);
        bool ok = true;
        for (const auto& [key, node] : t) {
            const std::string k(key.str());
            if (k == "distribution" || k == "apply" || k == "also") continue;
            if (std::find(keys.allowed.begin(), keys.allowed.end(), k) == keys.allowed.end()) {
                add(line_of(node), field + "." + k,
                    "unknown key for a " + std::string(kind->first) + " distribution, expected " +
                        list(keys.allowed));
                ok = false;
            }
        }
        for (const auto& k : keys.required)
            if (!t.contains(k)) {
                add(line, field + "." + std::string(k),
                    "expected " + std::string(k) + " for a " + std::string(kind->first) +
                        " distribution, found no value (the key is required)");
                ok = false;
            }
        if (!ok) return;

        const double centre = in.application == Application::absolute   ? info->nominal
                              : in.application == Application::relative ? 0.0
                                                                        : 1.0;
        Distribution& q = in.distribution;
        q.mean = q.mode = q.median = centre;
        const auto param = [&](std::string_view k, double& out) {
            if (const toml::node* n = t.get(k)) {
                const std::string at = field + "." + std::string(k);
                const auto v = k == "log_sigma" || k == "probability"
                                   ? pure_number(*n, at)
                                   : parameter(*n, at, in.application, info->dimension);
                if (!v) return false;
                out = *v;
            }
            return true;
        };
        ok = param("mean", q.mean) && param("sigma", q.sigma) && param("lower", q.lower) &&
             param("upper", q.upper) && param("mode", q.mode) && param("median", q.median) &&
             param("log_sigma", q.log_sigma) && param("probability", q.probability);
        if (!ok) return;
        if (!read_list(t, "values", field, in.application, info->dimension, q.values) ||
            !read_list(t, "weights", field, Application::factor, Dimension::dimensionless,
                       q.weights))
            return;
        if (kind->second == DistributionKind::triangular && !t.contains("mode")) {
            // The nominal as the mode only when it lies between the bounds.
            if (!(q.lower <= q.mode && q.mode <= q.upper)) {
                add(line, field + ".mode",
                    "expected a mode between lower and upper (the default, the nominal " +
                        number(q.mode) + ", is not), found no value");
                return;
            }
        }
        if (const std::string p = q.problem(); !p.empty()) {
            // A probability's problem at its key; the others at the table,
            // as they may concern several keys.
            if (bernoulli)
                add(line_of(*t.get("probability")), field + ".probability", p);
            else
                add(line, field, p);
            return;
        }
        if (info->is_flag && !flag_plausible(in, path, *info, t, field)) return;
        if (in.application != Application::factor && !info->is_flag && !plausible(in, *info, field))
            return;
        if (const toml::node* a = t.get("also"); a && !linked(*a, *info, field, d, in)) return;
        d.inputs.push_back(std::move(in));
    }

    // `also`: inputs moved by the same draw. Each is an input of the same
    // dimension and kind (a table only by a factor), not dispersed on its
    // own, and within its plausible range at the draw's bounds.
    bool linked(const toml::node& node, const InputInfo& info, const std::string& field,
                const Dispersions& d, DispersedInput& in) {
        const std::string at = field + ".also";
        const toml::array* names = node.as_array();
        if (!names || names->empty()) {
            add(line_of(node), at,
                "expected a non-empty array of input paths (such as [\"initial.decelerator."
                "speed\"]), found " +
                    describe(node));
            return false;
        }
        for (const toml::node& n : *names) {
            const auto* s = n.as_string();
            const std::string path = s ? s->get() : "";
            const auto other = s ? schema_.describe(path) : std::nullopt;
            std::string problem;
            if (!s)
                problem = "expected an input's path as a string, found " + describe(n);
            else if (!other)
                problem = "expected the path of an input, found \"" + path +
                          "\", which is none (paraload schema lists them)";
            else if (other->is_table != info.is_table || other->is_flag != info.is_flag ||
                     (in.application != Application::factor && !info.is_flag &&
                      other->dimension != info.dimension))
                problem = "expected an input of the same kind and dimension as " + in.path + " (" +
                          kind_text(info) + "), found " + path + " (" + kind_text(*other) + ")";
            else if (owner_of(d.inputs, path).input || owner_of(std::span(&in, 1), path).input)
                problem = "expected an input not dispersed otherwise, found " + path +
                          ", which is already";
            if (!problem.empty()) {
                add(line_of(n), at, problem);
                return false;
            }
            LinkedInput l{path, in.application == Application::factor ? 1.0 : other->nominal};
            in.also.push_back(l);
            // A linked flag takes the draw's value: it must be able to.
            if (info.is_flag) {
                if (!flag_plausible(in, path, *other, n, at + " " + path)) return false;
                continue;
            }
            if (in.application == Application::factor) continue;
            // The linked input's own range at the draw's bounds.
            DispersedInput shifted = in;
            shifted.nominal = l.nominal;
            if (in.application == Application::absolute) {
                Distribution& q = shifted.distribution;
                const double by = l.nominal - in.nominal;
                q.mean += by;
                q.median += by;
                q.mode += by;
                q.lower += by;
                q.upper += by;
                for (double& v : q.values) v += by;
            }
            if (!plausible(shifted, *other, at + " " + path)) return false;
        }
        return true;
    }

    // A flag drawn true with probability p: the case must be able to run
    // with it true (p > 0) and false (p < 1); the case's own refusal is
    // quoted. `at` gives the line of the problem.
    bool flag_plausible(const DispersedInput& in, const std::string& path, const InputInfo& info,
                        const toml::node& at, const std::string& field) {
        const double p = in.distribution.probability;
        for (const bool on : {true, false}) {
            if (on ? !(p > 0) : !(p < 1)) continue;
            const std::string why = schema_.why_refused(path, on);
            if (why.empty()) continue;
            const toml::node* key = at.is_table() ? at.as_table()->get("probability") : &at;
            add(line_of(key ? *key : at), field + (at.is_table() ? ".probability" : ""),
                "expected probability = " + std::string(on ? "0" : "1") +
                    " (the case cannot run with " + path + " = " + flag_word(info, on) + ": " +
                    why + "), found " + number(p));
            return false;
        }
        return true;
    }

    // Bounded distributions: their bounds, as values of the input, within
    // its plausible range; unbounded ones: the mean or median.
    bool plausible(const DispersedInput& in, const InputInfo& info, const std::string& field) {
        if (!info.minimum && !info.maximum) return true;
        const Distribution& q = in.distribution;
        std::vector<std::pair<std::string, double>> ends;
        switch (q.kind) {
            case DistributionKind::normal:
                ends = {{"mean", q.mean}};
                break;
            case DistributionKind::lognormal:
                ends = {{"median", q.median}};
                break;
            case DistributionKind::truncated_normal:
            case DistributionKind::uniform:
            case DistributionKind::triangular:
                ends = {{"lower", q.lower}, {"upper", q.upper}};
                break;
            case DistributionKind::choice:
                for (double v : q.values) ends.push_back({"values", v});
                break;
            case DistributionKind::bernoulli:
                return true;  // a flag's: flag_plausible()
        }
        const double lo = info.minimum.value_or(-HUGE_VAL), hi = info.maximum.value_or(HUGE_VAL);
        for (const auto& [name, v] : ends) {
            const double value = apply(in.application, in.nominal, v);
            if (value < lo || value > hi) {
                add(in.line, field + "." + name,
                    "expected a value within the input's plausible range [" + number(lo) + ", " +
                        number(hi) + "] " + std::string(si_unit(info.dimension)) + ", found " +
                        number(value) + " " + std::string(si_unit(info.dimension)));
                return false;
            }
        }
        return true;
    }

    std::optional<double> pure_number(const toml::node& n, const std::string& field) {
        const auto v = number_of(n);
        if (!v || !std::isfinite(*v)) {
            add(line_of(n), field, "expected a number, found " + describe(n));
            return std::nullopt;
        }
        return v;
    }

    // A parameter in the units of q: the input's (absolute), a fraction or
    // "N %" (relative), a number (factor).
    std::optional<double> parameter(const toml::node& n, const std::string& field, Application a,
                                    Dimension dimension) {
        if (a == Application::factor) return pure_number(n, field);
        if (a == Application::relative) {
            if (const auto v = number_of(n); v && std::isfinite(*v)) return v;
            if (const auto* s = n.as_string()) {
                std::string_view text = s->get();
                while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
                if (!text.empty() && text.back() == '%') {
                    text.remove_suffix(1);
                    while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
                    if (!text.empty() && text.front() == '+') text.remove_prefix(1);
                    double v = 0;
                    const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
                    if (r.ec == std::errc() && r.ptr == text.data() + text.size() &&
                        std::isfinite(v))
                        return v / 100;
                }
            }
            add(line_of(n), field,
                "expected a fraction of the nominal (such as 0.03 or \"3 %\"), found " +
                    describe(n));
            return std::nullopt;
        }
        if (const auto v = number_of(n); v && std::isfinite(*v)) return v;
        if (const auto* s = n.as_string()) {
            const QuantityResult q = parse_quantity(s->get(), dimension);
            if (q.si) return q.si;
            add(line_of(n), field, q.error);
            return std::nullopt;
        }
        add(line_of(n), field, expected_quantity(dimension) + ", found " + describe(n));
        return std::nullopt;
    }

    bool read_list(const toml::table& t, std::string_view key, const std::string& field,
                   Application a, Dimension dimension, std::vector<double>& out) {
        const toml::node* n = t.get(key);
        if (!n) return true;
        const std::string at = field + "." + std::string(key);
        const auto* array = n->as_array();
        if (!array || array->empty()) {
            add(line_of(*n), at, "expected a non-empty array, found " + describe(*n));
            return false;
        }
        for (std::size_t i = 0; i < array->size(); ++i) {
            const auto v =
                parameter(*array->get(i), at + "[" + std::to_string(i + 1) + "]", a, dimension);
            if (!v) return false;
            out.push_back(*v);
        }
        return true;
    }

    std::optional<Correlation> read_correlation(const toml::node& node, const Dispersions& d) {
        const std::string field = "dispersions.correlation";
        const auto* t = node.as_table();
        if (!t) {
            add(line_of(node), field,
                "expected a table with inputs and matrix, found " + describe(node));
            return std::nullopt;
        }
        for (const auto& [key, child] : *t)
            if (key.str() != "inputs" && key.str() != "matrix")
                add(line_of(child), field + "." + std::string(key.str()),
                    "unknown key, expected inputs or matrix");
        const toml::node* inputs = t->get("inputs");
        const toml::node* matrix = t->get("matrix");
        if (!inputs || !matrix) {
            add(line_of(node), field + (inputs ? ".matrix" : ".inputs"),
                "expected a value, found none (the key is required)");
            return std::nullopt;
        }
        Correlation c;
        const auto* names = inputs->as_array();
        if (!names || names->size() < 2) {
            add(line_of(*inputs), field + ".inputs",
                "expected an array of at least two dispersed inputs' paths, found " +
                    describe(*inputs));
            return std::nullopt;
        }
        for (std::size_t i = 0; i < names->size(); ++i) {
            const std::string at = field + ".inputs[" + std::to_string(i + 1) + "]";
            const auto* s = names->get(i)->as_string();
            const auto it = s ? std::find_if(d.inputs.begin(), d.inputs.end(),
                                             [&](const auto& in) { return in.path == s->get(); })
                              : d.inputs.end();
            if (it == d.inputs.end()) {
                add(line_of(*names->get(i)), at,
                    "expected the path of an input dispersed in [dispersions], found " +
                        describe(*names->get(i)));
                return std::nullopt;
            }
            const auto index = static_cast<std::size_t>(it - d.inputs.begin());
            if (std::find(c.inputs.begin(), c.inputs.end(), index) != c.inputs.end()) {
                add(line_of(*names->get(i)), at,
                    "expected each input once, found " + s->get() + " twice");
                return std::nullopt;
            }
            c.inputs.push_back(index);
        }
        const auto k = static_cast<Eigen::Index>(c.inputs.size());
        const auto* rows = matrix->as_array();
        if (!rows || static_cast<Eigen::Index>(rows->size()) != k) {
            add(line_of(*matrix), field + ".matrix",
                "expected " + std::to_string(k) + " rows (one per input), found " +
                    (rows ? std::to_string(rows->size()) + " rows" : describe(*matrix)));
            return std::nullopt;
        }
        c.rank_correlation.resize(k, k);
        for (Eigen::Index i = 0; i < k; ++i) {
            const toml::node& r = *rows->get(static_cast<std::size_t>(i));
            const std::string at = field + ".matrix[" + std::to_string(i + 1) + "]";
            const auto* row = r.as_array();
            if (!row || static_cast<Eigen::Index>(row->size()) != k) {
                add(line_of(r), at,
                    "expected a row of " + std::to_string(k) + " numbers, found " +
                        (row ? std::to_string(row->size()) + " values" : describe(r)));
                return std::nullopt;
            }
            for (Eigen::Index j = 0; j < k; ++j) {
                const auto v = pure_number(*row->get(static_cast<std::size_t>(j)),
                                           at + "[" + std::to_string(j + 1) + "]");
                if (!v) return std::nullopt;
                c.rank_correlation(i, j) = *v;
            }
        }
        if (const std::string p = correlation_problem(c.rank_correlation); !p.empty()) {
            add(line_of(*matrix), field + ".matrix", p);
            return std::nullopt;
        }
        return c;
    }

    void add(int line, std::string field, std::string message) {
        problems_.push_back(
            {line, InputProblem{file_, line > 0 ? "line " + std::to_string(line) : "",
                                std::move(field), std::move(message)}});
    }

    void finish() {
        if (problems_.empty()) return;
        std::stable_sort(problems_.begin(), problems_.end(),
                         [](const auto& a, const auto& b) { return a.first < b.first; });
        std::vector<InputProblem> out;
        for (auto& p : problems_) out.push_back(std::move(p.second));
        throw InputError(std::move(out));
    }

    std::string file_;
    const CaseInputs& schema_;
    std::vector<std::pair<int, InputProblem>> problems_;
};

}  // namespace

Dispersions read_dispersions(std::string_view toml_text, const std::string& file,
                             const CaseInputs& schema) {
    toml::table root;
    try {
        root = toml::parse(toml_text, file);
    } catch (const toml::parse_error& e) {
        const int line = static_cast<int>(e.source().begin.line);
        throw InputError(
            {InputProblem{file, line > 0 ? "line " + std::to_string(line) : "", "",
                          "expected TOML, found a syntax error: " + std::string(e.description())}});
    }
    return Reader(file, schema).read(root);
}

DispersionSampler::DispersionSampler(const Dispersions& d, std::uint64_t seed,
                                     std::uint64_t case_count, Sampling sampling)
    : dispersions_(d), sampler_(seed, case_count, d.inputs.size(), sampling, d.correlation) {}

std::vector<double> DispersionSampler::values(std::uint64_t case_index) const {
    std::vector<double> u(dispersions_.inputs.size());
    sampler_.uniforms(case_index, u);
    for (std::size_t j = 0; j < u.size(); ++j) {
        const auto& in = dispersions_.inputs[j];
        u[j] = apply(in.application, in.nominal, in.distribution.quantile(u[j]));
    }
    return u;
}

double linked_value(const DispersedInput& in, const LinkedInput& linked, double value) {
    if (in.is_flag) return value;
    switch (in.application) {
        case Application::absolute:
            return linked.nominal + (value - in.nominal);
        case Application::relative:
            return in.nominal != 0 ? linked.nominal * (value / in.nominal) : linked.nominal;
        case Application::factor:
            return value;
    }
    return value;
}

void apply_values(const Dispersions& d, std::span<const double> values, CaseInputs& target) {
    if (values.size() != d.inputs.size()) throw std::invalid_argument("wrong number of values");
    for (std::size_t j = 0; j < values.size(); ++j) {
        const DispersedInput& in = d.inputs[j];
        const auto put = [&](const std::string& path, double v) {
            if (in.is_flag)
                target.set_flag(path, v != 0);
            else if (in.application == Application::factor)
                target.scale(path, v);
            else
                target.set(path, v);
        };
        put(in.path, values[j]);
        for (const LinkedInput& l : in.also) put(l.path, linked_value(in, l, values[j]));
    }
}

}  // namespace paraload::study
