// The case's [decelerator.opening] (case.hpp's OpeningModel, plain inputs)
// as the opening component's own structs: the stage sequence from line
// stretch and the canopy's shape for its air mass.
#pragma once

#include <string>
#include <vector>

#include "paraload/case.hpp"
#include "paraload/inflation/canopy_air_mass.hpp"
#include "paraload/inflation/opening_phases.hpp"

namespace paraload {

// The stages and the release triggers (the deployment's line length and
// extraction time are the model's: build_model() sets them).
OpeningSequence opening_sequence(const OpeningModel& input);

// The canopy's air from the case's shape ratios, with the momentum force
// when the case asks for it.
CanopyShape opening_canopy_shape(const OpeningModel& input);

// A problem with the inputs: the field relative to `decelerator.opening`
// ("stages[2].overinflation"; stages from 1) and what is expected ("a
// factor >= 1 is expected (1: no overshoot)").
struct OpeningProblem {
    std::string field;
    std::string message;
};

std::vector<OpeningProblem> check_opening_input(const OpeningModel& input);

}  // namespace paraload
