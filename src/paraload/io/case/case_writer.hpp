// Converts a 1973 card deck to a TOML case file (docs/case-format.md).
//
// Every run of the deck is written, with the manual's FORTRAN name beside
// each key and `equations = "1973"`. Values are SI as in the deck; angles
// and angular rates are written in degrees ("-76 deg", `alpha_unit = "deg"`)
// when the degree value gives back the same radians, else in radians.
// Numbers are the shortest text that reads back to the same double, so
// parse_case_toml(convert_deck_to_toml(deck)) gives the deck's Cases bit for
// bit (Case::origin aside). A deck of several runs becomes a top level that
// holds the shared tables and run 1's values, then one [[runs]] entry per run
// giving what differs from run 1.
#pragma once

#include <string>

#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/run/run_request.hpp"

namespace paraload {

std::string convert_deck_to_toml(const Deck& deck);

// One run as a case file: its [model] equations and the switches it sets,
// its [integration] table, then every input as convert_deck_to_toml()
// writes them, so parse_case_toml() gives the same Case, options and
// integration back. `source` names where the run came from, in the header.
std::string write_case_toml(const CaseRun& run, const std::string& source);

// The shortest TOML number that reads back to `v` (an integer literal when
// `v` is a whole number below 1e15; "-0.0", "inf", "-inf", "nan").
std::string toml_number(double v);

// A TOML basic string: `"text"` with quotes, backslashes and control
// characters escaped.
std::string toml_string(const std::string& text);

}  // namespace paraload
