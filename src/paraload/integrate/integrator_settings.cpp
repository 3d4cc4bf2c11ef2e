#include "paraload/integrate/integrator_settings.hpp"

#include <cmath>

namespace paraload {

IntegratorSettings default_integrator(const ModelOptions& options) {
    if (options.lagged_bridle_iteration) return IntegratorSettings::rk4();
    return IntegratorSettings::dopri5(1e-6, 1e-6, 1.0);
}

std::optional<std::string> integrator_problem(const IntegratorSettings& s,
                                              const ModelOptions& options) {
    if (s.method == IntegrationMethod::rk4) return std::nullopt;
    const std::string name(method_name(s.method));
    if (options.lagged_bridle_iteration)
        return "the adaptive integrator (" + name +
               ") needs a pure right-hand side; the 1973 call sequence (lagged-bridle on, the "
               "default of --equations 1973) keeps SUBR's memory between calls and runs with "
               "rk4 only";
    if (!(s.rtol >= 0.) || !(s.atol > 0.) || !std::isfinite(s.rtol) || !std::isfinite(s.atol))
        return name + " needs rtol >= 0 and atol > 0, both finite";
    if (!(s.max_step >= 0.) || !(s.initial_step >= 0.) || !(s.min_step > 0.))
        return name + " needs max_step >= 0, initial_step >= 0 and min_step > 0";
    if (s.max_step > 0. && s.max_step < s.min_step) return name + " needs max_step >= min_step";
    if (s.method == IntegrationMethod::ros34pw2 && s.jacobian_age < 1)
        return name + " needs jacobian_age >= 1";
    if (!(s.event_time_tolerance > 0.))
        return std::string("the event time tolerance must be positive");
    return std::nullopt;
}

std::string_view method_name(IntegrationMethod m) {
    switch (m) {
        case IntegrationMethod::rk4:
            return "rk4";
        case IntegrationMethod::dopri5:
            return "dopri5";
        case IntegrationMethod::ros34pw2:
            return "ros34pw2";
    }
    return "unknown";
}

std::optional<IntegrationMethod> parse_method(std::string_view name) {
    if (name == "rk4") return IntegrationMethod::rk4;
    if (name == "dopri5") return IntegrationMethod::dopri5;
    if (name == "ros34pw2") return IntegrationMethod::ros34pw2;
    return std::nullopt;
}

}  // namespace paraload
