// What one run produces: the initial-geometry block, the printed blocks, and
// every warning or fault with the time it happened.
#pragma once

#include <string>
#include <vector>

#include "paraload/integrate/events.hpp"
#include "paraload/integrate/integrator_settings.hpp"
#include "paraload/run/print_record.hpp"

namespace paraload {

struct Diagnostic {
    enum class Severity { warning, fatal };
    Severity severity = Severity::warning;
    double time = 0;        // simulated time [s]
    int blocks_before = 0;  // printed blocks that precede it (for the listing)
    std::string code;       // short stable id, e.g. "bridle-not-converged"
    std::string message;    // one line, names the quantities involved
    // The results after this warning cannot be trusted (RK4 past its
    // stability limit under `warn`, a state grown beyond physical bounds):
    // the command reports it on standard error and exits with its own status.
    bool unreliable = false;
};

enum class EndReason {
    end_time,      // T > TTT
    end_altitude,  // Z < HHH
    numerical_failure,
    interrupted,  // IntegratorSettings::stop_request was set (a signal)
    released,     // the decelerator was released (decelerator.opening.release)
};

struct RunResult {
    int run_number = 1;
    InitialGeometryReport geometry{};
    std::vector<PrintRecord> blocks;
    // Index in `blocks` of the final block printed after "RUN ENDED BY
    // CONSTRAINT" (the listing prints one more block after the message);
    // -1 when the run stopped on a numerical failure.
    int final_block = -1;
    // Printed rows made (blocks.size() when RunOutputs::keep_blocks), and the
    // final row's T, Z and X (final_block >= 0 only).
    int rows = 0;
    double final_time = 0, final_altitude = 0, final_range = 0;
    EndReason end_reason = EndReason::end_time;
    std::vector<Diagnostic> diagnostics;
    long steps = 0;
    long rhs_evaluations = 0;
    // Peak riser tension over every step (not only the printed blocks);
    // under dopri5 each maximum that may be the peak is located on the
    // dense output.
    double peak_tension = 0;       // [N]
    double peak_tension_time = 0;  // [s]
    // The discontinuities met, in time order (integrate/events.hpp).
    std::vector<Event> events;
    // The integrator's work (steps, rejections, evaluations by purpose,
    // wall time); stats.evaluations == rhs_evaluations.
    IntegratorStats stats;
};

}  // namespace paraload
