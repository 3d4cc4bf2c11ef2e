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

#include <map>
#include <string>
#include <vector>

#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/run/run_request.hpp"

namespace paraload {

std::string convert_deck_to_toml(const Deck& deck);

// Comments for write_case_toml(): lines (without "# ") at the top of the
// file, and lines above the key of an input, by its schema path.
struct CaseTomlNotes {
    std::vector<std::string> header;
    std::map<std::string, std::vector<std::string>, std::less<>> inputs;
};

// The usual header of a written case file: where it came from and how to
// read it.
CaseTomlNotes case_toml_header(const std::string& source);

// One run as a complete case file: [model] (its equations and the switches
// the run sets), [integration] (what the run sets), then every input of the
// schema as convert_deck_to_toml() writes it, so parse_case_toml() of the
// text gives back the run's case and plan bit for bit (its outputs are not
// written).
std::string write_case_toml(const CaseRun& run, const CaseTomlNotes& notes = {});

// The shortest TOML number that reads back to `v` (an integer literal when
// `v` is a whole number below 1e15; "-0.0", "inf", "-inf", "nan").
std::string toml_number(double v);

// A TOML basic string: `"text"` with quotes, backslashes and control
// characters escaped.
std::string toml_string(const std::string& text);

}  // namespace paraload
