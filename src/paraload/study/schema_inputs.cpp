#include "paraload/study/schema_inputs.hpp"

#include <limits>
#include <variant>

#include "paraload/dynamics/model.hpp"
#include "paraload/input/access.hpp"
#include "paraload/input/schema.hpp"
#include "paraload/io/case/case_file.hpp"
#include "paraload/io/case/case_writer.hpp"

namespace paraload::study {

namespace {

// "decelerator.opening.stages[3].disreef: expected ...", the field left out
// when it is the flag's own `path`.
std::string first_of(const InputError& e, std::string_view path) {
    const InputProblem& p = e.problems().front();
    return (p.field.empty() || p.field == path ? "" : p.field + ": ") + p.message;
}

}  // namespace

std::optional<InputInfo> SchemaInputs::describe(std::string_view path) const {
    if (!why_none(path).empty()) return std::nullopt;
    const InputRow* row = find_input(path);
    if (row == nullptr || row->kind == InputKind::text || row->kind == InputKind::triggers)
        return std::nullopt;
    InputInfo info;
    if (row->kind == InputKind::flag) {
        info.is_flag = true;
        info.nominal = get_flag(case_, path) ? 1 : 0;
        if (!row->words.empty()) {
            const auto bar = row->words.find('|');
            info.off_word = row->words.substr(0, bar);
            info.on_word = row->words.substr(bar + 1);
        }
        return info;
    }
    info.dimension = row->dimension;
    info.is_table = row->kind == InputKind::column || row->kind == InputKind::grid;
    if (!info.is_table) info.nominal = std::get<double>(get_input(case_, path));
    // The schema's open ends are the largest doubles.
    constexpr double open = std::numeric_limits<double>::max();
    if (row->low != -open) info.minimum = row->low;
    if (row->high != open) info.maximum = row->high;
    return info;
}

std::string SchemaInputs::why_none(std::string_view path) const {
    const ResolvedInput r = resolve_input(path);
    if (r.row == nullptr) return {};
    if (!r.error.empty()) return r.error;
    return input_absent(case_, *r.row, r.index);
}

std::string SchemaInputs::why_refused(std::string_view path, bool on) const {
    // The flag set as a draw sets it, the case written and read back as
    // `paraload rerun` writes it (the reader's checks name the key), then the
    // model built as a run builds it (under the default options: a problem
    // the case has already is not the flag's, below).
    const auto first_problem = [&](const Case& c) -> std::string {
        CaseRun probe;
        probe.input = c;
        try {
            parse_case_toml(write_case_toml(probe, {}), "the case");
            build_model(probe.input, ModelOptions{});
        } catch (const InputError& e) {
            return first_of(e, path);
        }
        return {};
    };
    Case flagged = case_;
    try {
        paraload::set_flag(flagged, path, on);
    } catch (const InputError& e) {
        return first_of(e, path);
    }
    const std::string problem = first_problem(flagged);
    return problem.empty() || problem == first_problem(case_) ? std::string() : problem;
}

void SchemaInputs::set(std::string_view path, double si) {
    set_input(case_, path, si);
}

void SchemaInputs::set_flag(std::string_view path, bool on) {
    paraload::set_flag(case_, path, on);
}

void SchemaInputs::scale(std::string_view path, double factor) {
    scale_input(case_, path, factor);
}

}  // namespace paraload::study
