// What an input asks of one run, before the command line or a study has its
// say: the case, its equations and switches, its [integration] table, and
// the outputs of the file. The readers (io/case, io/deck) fill these; plan()
// (run/plan.hpp) turns them, with the caller's overrides, into what runs.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "paraload/case.hpp"
#include "paraload/integrate/integrator_settings.hpp"
#include "paraload/model_options.hpp"

namespace paraload {

// Output files a case asks for, resolved against the case file's directory
// (absolute paths kept); empty = not requested.
struct CaseOutputs {
    std::string csv, listing, summary, plots;
};

// The [integration] table: the integrator and its tolerances. What is not
// set follows default_integrator() for the run's equations; the command
// line's --integrator, --rtol, --atol, --max-step and --rk4-stability win.
struct CaseIntegration {
    std::optional<IntegrationMethod> method;
    std::optional<double> rtol, atol;
    std::optional<double> max_step;  // [s]
    std::optional<IntegratorSettings::Rk4Stability> rk4_stability;
    std::optional<long> max_evaluations;  // the evaluation budget (> 0)
};

struct CaseRun {
    Case input;
    // model.equations' set (default "manual"), then the switches set in the file.
    ModelOptions options;
    // The switches the file sets, by their model_switches() name
    // ("elastic-suspension"), in model_switches() order: to re-apply them over
    // another equation set (for_set(), then set_switch() for each).
    std::vector<std::pair<std::string, bool>> switches;
    CaseIntegration integration;
};

}  // namespace paraload
