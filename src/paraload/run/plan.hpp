// Planning a run: what an input asks for (run/run_request.hpp) with what the
// caller overrides (the command line, a study, Python), into the model
// options, the integrator and the outputs that run. One precedence for all:
//
//   equations   the case's set and switches; an override of the set replaces
//               it and re-applies the switches the case sets; then the
//               override's reaction control, then its switches in order;
//   integrator  default_integrator() for those options, then the case's
//               [integration] table, then the overrides (the method, each
//               tolerance, the RK4 stability check);
//   outputs     each path the overrides name, else the case file's.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "paraload/integrate/integrator_settings.hpp"
#include "paraload/model_options.hpp"
#include "paraload/run/run_request.hpp"

namespace paraload {

struct RunOverrides {
    std::optional<EquationSet> equations;
    std::optional<bool> reaction_control;
    std::vector<std::pair<std::string, bool>> switches;  // model_switches() names, in order
    std::optional<IntegrationMethod> method;
    std::optional<double> rtol, atol, max_step;  // each positive and finite
    std::optional<IntegratorSettings::Rk4Stability> rk4_stability;
    std::optional<long> max_evaluations;  // > 0
    CaseOutputs outputs;                  // a non-empty path wins over the case file's
};

struct RunPlan {
    ModelOptions options;
    IntegratorSettings integrator;
    CaseOutputs outputs;
};

// A plan that cannot run: an unknown switch, a tolerance that is not a
// positive finite number, an integrator the equations cannot use (dopri5
// with the 1973 call sequence). The message says which and why.
class PlanError : public std::invalid_argument {
  public:
    using std::invalid_argument::invalid_argument;
};

// Throws PlanError.
RunPlan plan(const CaseRun& run, const RunOverrides& overrides,
             const CaseOutputs& case_outputs = {});

// The outputs alone: each override's path, else the case's.
CaseOutputs plan_outputs(const CaseOutputs& from_case, const CaseOutputs& overrides);

// Why `value` cannot be a tolerance or a step (`name` = "rtol", "atol",
// "max_step"): not a number, infinite, zero or negative; or nothing.
std::optional<std::string> positive_finite_problem(const std::string& name, double value);

}  // namespace paraload
