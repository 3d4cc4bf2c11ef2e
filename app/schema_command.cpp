// paraload schema: every input of a case (input_schema()), as a readable
// table, as JSON (one object per row) or as the key tables of
// docs/case-format.md.
#include <algorithm>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "paraload/input/schema.hpp"
#include "paraload/input/units.hpp"

namespace paraload::app {

namespace {

std::string deck_text(const InputRow& r) {
    if (r.table != nullptr) return "not in a deck";
    if (r.deck.run_card > 0) {
        if (r.kind == InputKind::text) return "run card " + std::to_string(r.deck.run_card);
        return "run card " + std::to_string(r.deck.run_card) + ", field " +
               std::to_string(r.deck.field);
    }
    if (r.deck.values == 0) return "common text card " + std::to_string(r.deck.order);
    return "common, " + std::to_string(r.deck.values) + " values";
}

std::string units_text(const InputRow& r) {
    if (r.dimension == Dimension::dimensionless) return r.kind == InputKind::text ? "" : "none";
    return unit_list(r.dimension);
}

nlohmann::json row_json(const InputRow& r) {
    nlohmann::json j;
    j["path"] = r.path;
    j["kind"] = kind_name(r.kind);
    j["dimension"] = r.dimension == Dimension::dimensionless
                         ? std::string("none")
                         : std::string(dimension_name(r.dimension));
    j["si_unit"] = si_unit(r.dimension);
    j["units"] = units_text(r);
    j["fortran"] = r.fortran;
    j["deck"] = deck_text(r);
    j["required"] = r.required();
    j["default"] = r.default_value;
    if (r.kind != InputKind::text) {
        j["sign"] = r.sign == Sign::positive       ? "> 0"
                    : r.sign == Sign::non_negative ? ">= 0"
                                                   : "any";
        j["low"] = r.low;  // SI (radians for angles)
        j["high"] = r.high;
        j["range"] = range_text(r);
        j["range_reason"] = r.range_reason;
    }
    if (!r.abscissa.empty()) j["abscissa"] = r.abscissa;
    // A row of the opening's tables: a case names its entry by number
    // (decelerator.opening.stages[2].fill_constant, from 1).
    if (r.table != nullptr) {
        j["table"] = r.table->path;
        j["repeated"] = r.table->repeated;
    }
    j["doc"] = r.doc;
    return j;
}

}  // namespace

int schema_command(const SchemaArgs& a) {
    const auto& rows = input_schema();
    if (a.json) {
        nlohmann::json list = nlohmann::json::array();
        for (const auto& r : rows) list.push_back(row_json(r));
        std::cout << list.dump(2) << '\n';
        return kExitOk;
    }
    if (a.markdown) {
        std::cout << schema_markdown();
        return kExitOk;
    }
    std::size_t width = 0;
    for (const auto& r : rows) width = std::max(width, r.path.size());
    const auto pad = [](std::string s, std::size_t w) {
        return s.size() < w ? s + std::string(w - s.size(), ' ') : s + " ";
    };
    std::cout << pad("path", width + 2) << pad("FORTRAN", 9) << pad("kind", 8) << pad("default", 17)
              << "range [units accepted]\n";
    for (const auto& r : rows) {
        std::string range = range_text(r);
        const std::string units = units_text(r);
        if (!units.empty() && units != "none") range += " [" + units + "]";
        std::cout << pad(std::string(r.path), width + 2) << pad(std::string(r.fortran), 9)
                  << pad(std::string(kind_name(r.kind)), 8) << pad(std::string(r.default_value), 17)
                  << range << "\n";
    }
    std::cout << "\n"
              << rows.size()
              << " inputs; `paraload schema --json` gives every field of each row "
                 "(the deck card, the reason for each range, the documentation).\n";
    return kExitOk;
}

}  // namespace paraload::app
