#include "paraload/run/plan.hpp"

#include <charconv>
#include <cmath>

namespace paraload {
namespace {

std::string shortest(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char buffer[32];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, ec == std::errc{} ? end : buffer);
}

ModelOptions options_for(const CaseRun& run, const RunOverrides& o) {
    ModelOptions options = run.options;
    if (o.equations) {
        options = ModelOptions::for_set(*o.equations);
        for (const auto& [name, value] : run.switches)
            if (auto err = set_switch(options, name, value)) throw PlanError(*err);
    }
    if (o.reaction_control) options.reaction_control = *o.reaction_control;
    for (const auto& [name, value] : o.switches)
        if (auto err = set_switch(options, name, value)) throw PlanError(*err);
    return options;
}

IntegratorSettings integrator_for(const ModelOptions& options, const CaseIntegration& c,
                                  const RunOverrides& o) {
    for (const auto& [name, value] :
         {std::pair{"rtol", o.rtol}, std::pair{"atol", o.atol}, std::pair{"max_step", o.max_step}})
        if (value)
            if (auto problem = positive_finite_problem(name, *value)) throw PlanError(*problem);
    // The defaults differ by method only (rtol = atol = 1e-6, max_step = 1 s).
    IntegratorSettings s = default_integrator(options);
    if (o.method) {
        s.method = *o.method;
    } else if (c.method) {
        s.method = *c.method;
    }
    if (c.rtol) s.rtol = *c.rtol;
    if (c.atol) s.atol = *c.atol;
    if (c.max_step) s.max_step = *c.max_step;
    if (c.rk4_stability) s.rk4_stability = *c.rk4_stability;
    if (c.max_evaluations) s.max_evaluations = *c.max_evaluations;
    if (o.rtol) s.rtol = *o.rtol;
    if (o.atol) s.atol = *o.atol;
    if (o.max_step) s.max_step = *o.max_step;
    if (o.rk4_stability) s.rk4_stability = *o.rk4_stability;
    if (o.max_evaluations) {
        if (*o.max_evaluations <= 0)
            throw PlanError("max_evaluations: expected a whole number of evaluations > 0, found " +
                            std::to_string(*o.max_evaluations));
        s.max_evaluations = *o.max_evaluations;
    }
    if (auto problem = integrator_problem(s, options)) {
        // A conflict the overrides make (the 1973 equations over a case's
        // dopri5) names the case's choice; one the case makes alone was
        // refused by its reader.
        const bool from_case = !o.method && c.method;
        throw PlanError(*problem + (from_case ? " (integration.method = \"" +
                                                    std::string(method_name(s.method)) +
                                                    "\" in the case file, with the equations "
                                                    "chosen over the case file's)"
                                              : std::string()));
    }
    return s;
}

std::string pick(const std::string& override_path, const std::string& from_case) {
    return override_path.empty() ? from_case : override_path;
}

}  // namespace

std::optional<std::string> positive_finite_problem(const std::string& name, double value) {
    if (std::isfinite(value) && value > 0) return std::nullopt;
    return name + ": expected a positive, finite number (such as 1e-6), found " + shortest(value);
}

CaseOutputs plan_outputs(const CaseOutputs& from_case, const CaseOutputs& overrides) {
    return {pick(overrides.csv, from_case.csv), pick(overrides.listing, from_case.listing),
            pick(overrides.summary, from_case.summary), pick(overrides.plots, from_case.plots)};
}

RunPlan plan(const CaseRun& run, const RunOverrides& overrides, const CaseOutputs& case_outputs) {
    RunPlan p;
    p.options = options_for(run, overrides);
    p.integrator = integrator_for(p.options, run.integration, overrides);
    p.outputs = plan_outputs(case_outputs, overrides.outputs);
    return p;
}

}  // namespace paraload
