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
// Both, with fixed-step RK4 (IntegratorSettings::rk4()): DT1 until the
// first step ending with T > TDTC, DT2 after (DTP1 -> DTP2 likewise, the
// print counter not reset); the run ends when T > TTT or Z < HHH, printing
// a block, "RUN ENDED BY CONSTRAINT", and a final block. Before the run a
// warning if the stiffest riser mode the case can reach is beyond RK4's
// stability limit at DT1 or DT2; during it, a stop (fatal "rk4-unstable",
// or a warning: IntegratorSettings::rk4_stability) once the riser mode's
// accumulated amplification exceeds its limit.
//
// Pure sequence with dopri5 or ros34pw2 (IntegratorSettings::dopri5(...),
// ::ros34pw2(...), run/adaptive_run.hpp): steps of
// any size under the tolerances; printed rows from the dense output at
// T0 + k DTP1 DT1 (then every DTP2 DT2 after TDTC); steps end exactly at
// the inflation and gust tables' corners, at TDTC and at TTT; riser slack
// and taut, bridle configuration, reaction control on/ramp/off and Z = HHH
// are located on the dense output and stepped to, and the integration
// restarts there; the run ends at T = TTT or Z = HHH exactly. The reaction
// control's phase changes only at its located events. RunResult::events
// lists them all; docs/numerics.md has the details.
#pragma once

#include <functional>

#include "paraload/dynamics/equations_of_motion.hpp"
#include "paraload/integrate/integrator_settings.hpp"
#include "paraload/run/recorder.hpp"
#include "paraload/run/run_result.hpp"

namespace paraload {

struct StepObserver {
    // Called at every accepted state (the start of each step, and the end of
    // the run) with the time, the state and the evaluation the step itself
    // made there (no extra evaluation): for peaks over every step.
    std::function<void(double t, const State&, const Evaluation&)> on_step;
};

// Fixed-step RK4 at the case's DT1, DT2, for either call sequence (the 1973
// listing's bit for bit): run_case(m, n, IntegratorSettings::rk4(),
// observer). A run whose riser RK4 amplifies stops ("rk4-unstable");
// IntegratorSettings::rk4(Rk4Stability::warn or off) keeps it going.
RunResult run_case(const Model& m, int run_number, const StepObserver* observer = nullptr);

// With the given integrator. Throws std::invalid_argument when
// integrator_problem(settings, m.options) names a problem (dopri5 with the
// 1973 call sequence, bad tolerances). Under dopri5 the observer sees
// every accepted step's end, and the states on both sides of a located
// riser or bridle event.
RunResult run_case(const Model& m, int run_number, const IntegratorSettings& settings,
                   const StepObserver* observer = nullptr);

// With the recorders the caller chose (run/recorder.hpp): the observer and
// each recorder see every accepted state, the recorders every printed row
// and, at the end, the result; RunResult::blocks holds the printed rows
// only when outputs.keep_blocks.
RunResult run_case(const Model& m, int run_number, const IntegratorSettings& settings,
                   const RunOutputs& outputs);

}  // namespace paraload
