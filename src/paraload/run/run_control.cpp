#include "paraload/run/run_control.hpp"

#include <chrono>
#include <stdexcept>

#include "paraload/run/adaptive_run.hpp"
#include "paraload/run/fixed_step_run.hpp"
#include "paraload/run/print_schedule.hpp"

namespace paraload {

RunResult run_case(const Model& m, int run_number, const StepObserver* observer) {
    return run_case(m, run_number, IntegratorSettings::rk4(), observer);
}

RunResult run_case(const Model& m, int run_number, const IntegratorSettings& settings,
                   const StepObserver* observer) {
    RunOutputs outputs;
    outputs.observer = observer;
    return run_case(m, run_number, settings, outputs);
}

RunResult run_case(const Model& m, int run_number, const IntegratorSettings& settings,
                   const RunOutputs& outputs) {
    if (auto problem = integrator_problem(settings, m.options))
        throw std::invalid_argument(*problem);
    const auto start = std::chrono::steady_clock::now();
    RunResult result;
    if (settings.method == IntegrationMethod::rk4) {
        result = run_internal::run_fixed_step(m, run_number, settings, outputs);
    } else {
        result.run_number = run_number;
        run_internal::run_adaptive(m, settings, outputs, result);
    }
    result.stats.wall_time =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (Recorder* rec : outputs.recorders) rec->end(result);
    return result;
}

}  // namespace paraload
