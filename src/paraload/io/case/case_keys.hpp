// The keys of a TOML case file that hold a deck input: each key's path, the
// manual's FORTRAN name and its dimension, a view of the input schema
// (paraload/input/schema.hpp) in the order of the deck's cards.
#pragma once

#include <string_view>
#include <vector>

#include "paraload/input/units.hpp"

namespace paraload {

enum class KeyKind {
    text,      // a string
    quantity,  // a number in SI, or a string with a unit
    count,     // a whole number (steps)
    series,    // an array of quantities (a table's column)
    grid,      // an array of rows of numbers, one row per Mach number
};

struct CaseKey {
    std::string_view path;     // "decelerator.inflation.area"
    std::string_view fortran;  // "SSPI"
    KeyKind kind;
    Dimension dimension;
    std::string_view meaning;  // a few words, for comments
};

// Every key that holds a deck input, in the order of the deck's cards within
// each group (titles, tables, then the run's cards).
const std::vector<CaseKey>& case_keys();

// The key at `path` or holding FORTRAN input `name`; nullptr when none.
const CaseKey* case_key_at(std::string_view path);
const CaseKey* case_key_of(std::string_view fortran_name);

}  // namespace paraload
