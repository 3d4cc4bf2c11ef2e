#include "paraload/study/schema_inputs.hpp"

#include <limits>
#include <variant>

#include "paraload/input/access.hpp"
#include "paraload/input/schema.hpp"

namespace paraload::study {

std::optional<InputInfo> SchemaInputs::describe(std::string_view path) const {
    if (!why_none(path).empty()) return std::nullopt;
    const InputRow* row = find_input(path);
    if (row == nullptr || row->kind == InputKind::text || row->kind == InputKind::flag ||
        row->kind == InputKind::triggers)
        return std::nullopt;
    InputInfo info;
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

void SchemaInputs::set(std::string_view path, double si) {
    set_input(case_, path, si);
}

void SchemaInputs::scale(std::string_view path, double factor) {
    scale_input(case_, path, factor);
}

}  // namespace paraload::study
