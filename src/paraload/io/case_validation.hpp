// Physical checks of one case, shared by every reader (1973 card decks, TOML
// case files): what the model cannot run, or would run into nonsense.
//
// Each problem names the input by its FORTRAN name ("DT1", "KH2", "SSPI(3)",
// "CCA(2,5)", or a list such as "LH1,LH2" when a relation between inputs fails)
// and gives values in the deck's units (degrees, deg/s); `file` and `location`
// are left empty for the reader to fill.
#pragma once

#include <vector>

#include "paraload/case.hpp"
#include "paraload/io/input_error.hpp"

namespace paraload {

// Every problem found, in the order of the deck's cards; empty when the case
// can run.
std::vector<InputProblem> validate_case(const Case& c);

}  // namespace paraload
