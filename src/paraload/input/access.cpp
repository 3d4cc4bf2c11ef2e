#include "paraload/input/access.hpp"

#include <charconv>
#include <cmath>
#include <limits>

#include "paraload/input/units.hpp"
#include "paraload/input/validation.hpp"

namespace paraload {

namespace {

[[noreturn]] void refuse(std::string field, std::string message) {
    throw InputError({InputProblem{{}, {}, std::move(field), std::move(message)}});
}

// The row at `path` and its entry; the case must have that entry.
ResolvedInput resolved(const Case& c, std::string_view path) {
    ResolvedInput r = resolve_input(path);
    if (r.row == nullptr)
        refuse(clip(path),
               "expected the path of an input (`paraload schema` lists them), found \"" +
                   clip(path) + "\"");
    if (!r.error.empty()) refuse(clip(path), r.error);
    if (const std::string absent = input_absent(c, *r.row, r.index); !absent.empty())
        refuse(clip(path), absent);
    return r;
}

const InputRow& row_at(std::string_view path) {
    if (const InputRow* r = find_input(path)) return *r;
    refuse(clip(path), "expected the path of an input (`paraload schema` lists them), found \"" +
                           clip(path) + "\"");
}

// A flag's two spellings: false, true.
std::pair<std::string, std::string> flag_words(const InputRow& row) {
    if (row.words.empty()) return {"false", "true"};
    const auto bar = row.words.find('|');
    return {std::string(row.words.substr(0, bar)), std::string(row.words.substr(bar + 1))};
}

std::string_view expected_value(const InputRow& row) {
    switch (row.kind) {
        case InputKind::text:
            return "a text";
        case InputKind::real:
            return "a number";
        case InputKind::integer:
            return "a whole number";
        case InputKind::column:
            return "a column of numbers";
        case InputKind::grid:
            return "a table of rows of numbers";
        case InputKind::flag:
            return "a flag";
        case InputKind::triggers:
            return "a list of disreef triggers";
    }
    return {};
}

[[noreturn]] void wrong_kind(const InputRow& row, std::string_view given) {
    refuse(std::string(row.path), "expected " + std::string(expected_value(row)) + " (a " +
                                      std::string(kind_name(row.kind)) + " input), found " +
                                      std::string(given));
}

// Applies `change` to a copy of the case, checks the row, and keeps the copy.
template <typename Change>
void change_checked(Case& c, const InputRow& row, Change change, std::size_t index = 0) {
    Case next = c;
    change(next);
    if (row.access.after_set) row.access.after_set(next);
    auto problems = check_input(next, row, index);
    if (!problems.empty()) throw InputError(std::move(problems));
    c = std::move(next);
}

}  // namespace

InputValue get_input(const Case& c, std::string_view path) {
    const auto [r, index, error] = resolved(c, path);
    const InputRow& row = *r;
    Case& m = const_cast<Case&>(c);  // read only: the access is by reference
    if (row.table != nullptr) {
        switch (row.kind) {
            case InputKind::real:
                return row.access.real_in(m, index);
            case InputKind::flag: {
                const auto [no, yes] = flag_words(row);
                return row.access.flag_in(m, index) ? yes : no;
            }
            case InputKind::triggers:
                return disreef_text(row.access.triggers_in(m, index));
            default:
                break;
        }
        wrong_kind(row, "a row of a table without access");
    }
    switch (row.kind) {
        case InputKind::flag:
        case InputKind::triggers:
            wrong_kind(row, "a row outside a table");
        case InputKind::text:
            return row.access.text(m);
        case InputKind::real:
            return row.access.real(m);
        case InputKind::integer:
            return static_cast<double>(row.access.integer(m));
        case InputKind::column:
            return row.access.column(m);
        case InputKind::grid: {
            const Table2D& t = row.access.grid(m);
            InputGrid rows;
            const std::size_t n = t.alpha.size();
            for (std::size_t i = 0; n > 0 && i * n < t.values.size(); ++i)
                rows.emplace_back(
                    t.values.begin() + static_cast<long>(i * n),
                    t.values.begin() + static_cast<long>(std::min(t.values.size(), (i + 1) * n)));
            return rows;
        }
    }
    return {};
}

void set_input(Case& c, std::string_view path, double si) {
    const auto [r, index, error] = resolved(c, path);
    const InputRow& row = *r;
    if (row.table != nullptr && row.kind == InputKind::real) {
        change_checked(
            c, row, [&, i = index](Case& n) { row.access.real_in(n, i) = si; }, index);
    } else if (row.table != nullptr) {
        wrong_kind(row, "a number");
    } else if (row.kind == InputKind::real) {
        change_checked(c, row, [&](Case& n) { row.access.real(n) = si; });
    } else if (row.kind == InputKind::integer) {
        if (!(si == std::floor(si) && std::fabs(si) <= std::numeric_limits<int>::max()))
            refuse(std::string(row.path),
                   "expected a whole number of steps (such as 2), found " + value_text(row, si));
        change_checked(c, row, [&](Case& n) { row.access.integer(n) = static_cast<int>(si); });
    } else {
        wrong_kind(row, "a number");
    }
}

void set_input(Case& c, std::string_view path, const std::vector<double>& si) {
    const InputRow& row = row_at(path);
    if (row.kind != InputKind::column) wrong_kind(row, "a column of numbers");
    change_checked(c, row, [&](Case& n) { row.access.column(n) = si; });
}

void set_input(Case& c, std::string_view path, const InputGrid& rows) {
    const InputRow& row = row_at(path);
    if (row.kind != InputKind::grid) wrong_kind(row, "a table of rows");
    Table2D& t = row.access.grid(c);
    if (rows.size() != t.mach.size())
        refuse(std::string(row.path), "expected " + std::to_string(t.mach.size()) +
                                          " rows (one per Mach number), found " +
                                          std::to_string(rows.size()));
    for (std::size_t i = 0; i < rows.size(); ++i) {
        if (rows[i].size() != t.alpha.size())
            refuse(std::string(row.path) + "[" + std::to_string(i + 1) + "]",
                   "expected " + std::to_string(t.alpha.size()) +
                       " values (one per angle of attack), found " +
                       std::to_string(rows[i].size()));
    }
    change_checked(c, row, [&](Case& n) {
        Table2D& g = row.access.grid(n);
        g.values.clear();
        for (const auto& r : rows) g.values.insert(g.values.end(), r.begin(), r.end());
    });
}

void set_input(Case& c, std::string_view path, std::string_view text) {
    const auto [r, index, error] = resolved(c, path);
    const InputRow& row = *r;
    if (row.kind == InputKind::flag) {
        const auto [no, yes] = flag_words(row);
        if (text != no && text != yes)
            refuse(entry_path(row, index),
                   "expected " + range_text(row) + ", found \"" + clip(text) + "\"");
        set_flag(c, path, text == yes);
        return;
    }
    if (row.kind == InputKind::triggers)
        refuse(entry_path(row, index),
               "expected an input of one value (a stage's triggers are set in the case file), "
               "found a list of disreef triggers");
    if (row.kind == InputKind::text) {
        change_checked(c, row, [&](Case& n) { row.access.text(n) = std::string(text); });
        return;
    }
    if (row.kind == InputKind::integer) {
        int v = 0;
        const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
        if (r.ec != std::errc() || r.ptr != text.data() + text.size())
            refuse(std::string(row.path),
                   "expected a whole number of steps (such as 2), found \"" + clip(text) + "\"");
        set_input(c, path, static_cast<double>(v));
        return;
    }
    if (row.kind != InputKind::real) wrong_kind(row, "a text");
    if (row.dimension == Dimension::dimensionless) {
        double v = 0;
        const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
        if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(v))
            refuse(std::string(row.path), "expected a number, found \"" + clip(text) + "\"");
        set_input(c, path, v);
        return;
    }
    const auto q = parse_quantity(text, row.dimension);
    if (!q.si) refuse(std::string(row.path), q.error);
    set_input(c, path, *q.si);
}

bool get_flag(const Case& c, std::string_view path) {
    const auto [r, index, error] = resolved(c, path);
    if (r->kind != InputKind::flag) wrong_kind(*r, "a flag");
    return r->access.flag_in(const_cast<Case&>(c), index);  // read only
}

void set_flag(Case& c, std::string_view path, bool on) {
    const auto [r, index, error] = resolved(c, path);
    const InputRow& row = *r;
    if (row.kind != InputKind::flag) wrong_kind(row, "a flag");
    change_checked(
        c, row, [&, i = index](Case& n) { row.access.flag_in(n, i) = on; }, index);
}

void scale_input(Case& c, std::string_view path, double factor) {
    const auto [r, index, error] = resolved(c, path);
    const InputRow& row = *r;
    if (!std::isfinite(factor))
        refuse(entry_path(row, index),
               "expected a finite scale factor, found " + std::to_string(factor));
    if (row.table != nullptr && row.kind == InputKind::real) {
        change_checked(
            c, row, [&, i = index](Case& n) { row.access.real_in(n, i) *= factor; }, index);
        return;
    }
    switch (row.kind) {
        case InputKind::real:
            change_checked(c, row, [&](Case& n) { row.access.real(n) *= factor; });
            return;
        case InputKind::column:
            change_checked(c, row, [&](Case& n) {
                for (double& v : row.access.column(n)) v *= factor;
            });
            return;
        case InputKind::grid:
            change_checked(c, row, [&](Case& n) {
                for (double& v : row.access.grid(n).values) v *= factor;
            });
            return;
        case InputKind::text:
        case InputKind::integer:
        case InputKind::flag:
        case InputKind::triggers:
            break;
    }
    refuse(entry_path(row, index),
           "expected an input of numbers to scale (a real, a column or a "
           "table), found a " +
               std::string(kind_name(row.kind)) + " input");
}

}  // namespace paraload
