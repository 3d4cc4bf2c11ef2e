// Fixed-step RK4 at the case's DT1, DT2 for either call sequence: the 1973
// listing's (lagged bridle iteration; its in-place RK4 and four calls per
// step plus one per printed block, side effects carried) or the pure one
// (Boost.Odeint's RK4). The print schedule, the DT switch at TDTC, the stop
// conditions and "RUN ENDED BY CONSTRAINT" as the main program has them,
// and the riser's RK4 stability check (run/run_control.hpp has the details).
#pragma once

#include "paraload/run/recorder.hpp"
#include "paraload/run/run_control.hpp"

namespace paraload::run_internal {

RunResult run_fixed_step(const Model& m, int run_number, const IntegratorSettings& settings,
                         const RunOutputs& outputs);

}  // namespace paraload::run_internal
