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
    if (options.lagged_bridle_iteration)
        return std::string(
            "the adaptive integrator (dopri5) needs a pure right-hand side; the 1973 call "
            "sequence (lagged-bridle on, the default of --equations 1973) keeps SUBR's memory "
            "between calls and runs with rk4 only");
    if (!(s.rtol >= 0.) || !(s.atol > 0.) || !std::isfinite(s.rtol) || !std::isfinite(s.atol))
        return std::string("dopri5 needs rtol >= 0 and atol > 0, both finite");
    if (!(s.max_step >= 0.) || !(s.initial_step >= 0.) || !(s.min_step > 0.))
        return std::string("dopri5 needs max_step >= 0, initial_step >= 0 and min_step > 0");
    if (s.max_step > 0. && s.max_step < s.min_step)
        return std::string("dopri5 needs max_step >= min_step");
    if (!(s.event_time_tolerance > 0.))
        return std::string("the event time tolerance must be positive");
    return std::nullopt;
}

std::string_view method_name(IntegrationMethod m) {
    return m == IntegrationMethod::rk4 ? "rk4" : "dopri5";
}

std::optional<IntegrationMethod> parse_method(std::string_view name) {
    if (name == "rk4") return IntegrationMethod::rk4;
    if (name == "dopri5") return IntegrationMethod::dopri5;
    return std::nullopt;
}

}  // namespace paraload
