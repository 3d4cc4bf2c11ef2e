// Physical checks of one case, shared by every reader (1973 card decks, TOML
// case files), by set_input() and by build_model(): what the model cannot
// run, or would run into nonsense.
//
// Each input's own checks come from its schema row (schema.hpp): finite, its
// sign, its plausible range (the limit and the reason named). Then the
// relations between inputs: the bridle and suspension triangles, IY against
// the c.g. offset, THEDU >= THEDL, the run's times (TTT after T, the
// inflation schedule started by T, DT1 no longer than the run, HHH below Z),
// and the riser's spring-mass mode against what an integrator can follow.
//
// Each problem names the input by its FORTRAN name ("DT1", "KH2", "SSPI(3)",
// "CCA(2,5)", or a list such as "LH1,LH2" when a relation between inputs fails)
// and gives values in the deck's units (degrees, deg/s); `file` and `location`
// are left empty for the reader to fill.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "paraload/case.hpp"
#include "paraload/input/input_error.hpp"
#include "paraload/input/schema.hpp"

namespace paraload {

// The shortest period of the riser's spring-mass mode a run may have [s]:
// 2 pi / omega with omega = sqrt(K_max (1/M + 1/(MP + min MMA))). Below it
// every integrator needs more than ~1e6 steps per second of flight (RK4 is
// stable up to a step of 0.45 periods; the adaptive methods resolve the
// mode), hours of computing for a descent: the case is refused instead.
inline constexpr double kShortestRiserPeriod = 1e-6;

// Every problem found, in the order of the deck's cards; empty when the case
// can run.
std::vector<InputProblem> validate_case(const Case& c);

// The checks of one input's own value as it stands in `c` (finite, sign,
// range; a table's abscissae increasing), not its relations to others.
// Fields are named by key path (`decelerator.inflation.area[3]`,
// `forebody.aero.axial[2][5]`, elements from 1).
// A row of an optional or repeated table is checked in entry `index` (from
// 0), which the case must have (else the problem says so).
std::vector<InputProblem> check_input(const Case& c, const InputRow& row, std::size_t index = 0);

}  // namespace paraload
