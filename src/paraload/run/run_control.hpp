// Run control: the steps, the print schedule, the step-size switch and the
// stop conditions of the 1973 main program, for either call sequence.
//
// - Listing call sequence (lagged bridle iteration on): SUBR is called four
//   times per step, plus once at every printed step (label 101) before the
//   step is taken; that call's side effects on SUBR's memory carry on. The
//   step is the listing's in-place RK4 (integrate/legacy_rk4_1973.hpp).
// - Pure sequence: the right-hand side is a function of the state; the
//   printed block is an observation with no side effects; classical RK4;
//   the reaction control's phase advances once per step.
// Both: DT1 until the first step ending with T > TDTC, DT2 after (DTP1 ->
// DTP2 likewise, the print counter not reset); the run ends when T > TTT or
// Z < HHH, printing a block, "RUN ENDED BY CONSTRAINT", and a final block.
#pragma once

#include <functional>

#include "paraload/dynamics/equations_of_motion.hpp"
#include "paraload/run/run_result.hpp"

namespace paraload {

struct StepObserver {
    // Called at every accepted state (the start of each step, and the end of
    // the run) with the time, the state and the evaluation the step itself
    // made there (no extra evaluation): for peaks over every step.
    std::function<void(double t, const State&, const Evaluation&)> on_step;
};

RunResult run_case(const Model& m, int run_number, const StepObserver* observer = nullptr);

}  // namespace paraload
