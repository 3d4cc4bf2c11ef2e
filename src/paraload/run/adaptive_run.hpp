// The adaptive run (pure call sequence only): Dormand-Prince 5(4) or the
// Rosenbrock-W method ROS34PW2 (IntegratorSettings::method), each with its
// dense output; printed rows at their exact times; steps ending exactly at
// the tables' corners, TDTC and TTT; riser slack/taut, bridle configuration,
// reaction control and Z = HHH located on the dense output and stepped to,
// the integration restarted there (run/run_control.hpp, docs/numerics.md).
#pragma once

#include "paraload/run/recorder.hpp"
#include "paraload/run/run_control.hpp"

namespace paraload::run_internal {

// Fills `result` (its run_number set by the caller).
void run_adaptive(const Model& m, const IntegratorSettings& settings, const RunOutputs& outputs,
                  RunResult& result);

}  // namespace paraload::run_internal
