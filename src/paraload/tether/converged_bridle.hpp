// The converged bridle solve (IterationPolicy::converged): the equations of
// SUBR as a fixed point in the stretch of the bridle legs (and, if elastic,
// of the suspension lines), from the unstretched reference at every call.
#pragma once

#include "paraload/tether/tether_solver.hpp"

namespace paraload {

// Into `out` (every member set), which the right-hand side keeps in its
// Evaluation: no copy of the solution.
void solve_converged_bridle(const TetherParams& p, const State& s, const Attitudes& att,
                            TetherMemory& memory, const IterationPolicy& policy,
                            TetherSolution& out);

}  // namespace paraload
