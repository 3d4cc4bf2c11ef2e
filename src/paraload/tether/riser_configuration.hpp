// Shared by the lagged and the converged bridle solves: where the riser is
// attached for a bridle configuration, and the solution read off SUBR's
// variables.
#pragma once

#include "paraload/tether/spring_law.hpp"
#include "paraload/tether/tether_solver.hpp"

namespace paraload {

// Puts the riser on a configuration: its end on the forebody, LAM, LT0, K
// and the sector limits the listing prints as PHI1, PHI2 (the sigmas with
// both legs taut, the eta of the slack side otherwise). `ks` is the line
// stiffness KS, `kphi` the bridle's K_phi (eq. 135).
void apply_configuration(const TetherParams& p, TetherMemory& m, BridleConfiguration choice,
                         double ks, double kphi);

// The solution as SUBR leaves it in `m`, with the riser `r` and its force,
// into `out` (whose passes and flags the solve has set).
void solution_from(const TetherMemory& m, const RiserKinematics& r, const RiserForce& force,
                   TetherSolution& out);

}  // namespace paraload
