#include "paraload/inflation/reef_stages.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace paraload {

double full_drag_area(const CanopyInflation& c) {
    return c.stages.empty() ? 0. : c.stages.back().drag_area;
}

double fill_constant_to_steady(double n_peak, double overfill, double j) {
    return n_peak * std::pow(overfill, -1. / j);
}

StageTiming stage_timing(const CanopyInflation& c, int stage, const StageStart& start) {
    const ReefStage& st = c.stages[stage];
    const double full = full_drag_area(c);
    StageTiming out;
    const double lambda = st.drag_area / full;
    const double lambda_start = start.drag_area / full;
    out.delta_lambda = lambda - lambda_start;
    if (!(out.delta_lambda > 0.)) {
        // Already at or above the steady area: no fill, only the relaxation.
        out.overfill = 0.;
        out.end_time = start.drag_area > st.drag_area ? st.deflation_time : 0.;
        return out;
    }
    out.overfill = (st.overinflation * lambda - lambda_start) / out.delta_lambda;
    const double inverse_j = 1. / st.growth_exponent;
    const double stretch = std::pow(out.overfill, inverse_j);  // t_p / t_f
    if (!(start.airspeed > 0.)) {
        // No airflow to fill the canopy: the stage never ends by itself.
        out.fill_time = out.peak_time = out.end_time = std::numeric_limits<double>::infinity();
        return out;
    }
    const double travel = c.nominal_diameter * std::sqrt(out.delta_lambda) /
                          std::pow(start.airspeed, st.velocity_exponent);
    if (st.fill_constant_to == FillConstantReference::steady) {
        out.fill_time = st.fill_constant * travel;
        out.peak_time = out.fill_time * stretch;
    } else {
        out.peak_time = st.fill_constant * travel;
        out.fill_time = out.peak_time / stretch;
    }
    out.end_time = out.peak_time + (st.overinflation > 1. ? st.deflation_time : 0.);
    return out;
}

DragAreaSample stage_drag_area(const CanopyInflation& c, int stage, const StageStart& start,
                               const StageTiming& tm, double tau) {
    const ReefStage& st = c.stages[stage];
    const double s_i = st.drag_area;
    const double s0 = start.drag_area;
    tau = std::max(tau, 0.);
    if (tau >= tm.end_time) return {s_i, 0.};
    if (!(tm.delta_lambda > 0.)) {
        // Relax from S_start (above S_i) to S_i over t_d.
        const double ratio = s_i / s0;
        const double value = s0 * std::pow(ratio, tau / st.deflation_time);
        return {value, value * std::log(ratio) / st.deflation_time};
    }
    if (tau < tm.peak_time) {
        if (std::isinf(tm.fill_time)) return {s0, 0.};
        const double j = st.growth_exponent;
        const double x = tau / tm.fill_time;
        const double grown = std::pow(x, j);
        // dS/dt at tau = 0 is infinite for j < 1; the limit from the right is used.
        const double rate =
            tau > 0. ? (s_i - s0) * j * grown / (x * tm.fill_time)
                     : (j == 1. ? (s_i - s0) / tm.fill_time
                                : (j < 1. ? std::numeric_limits<double>::infinity() : 0.));
        return {s0 + (s_i - s0) * grown, rate};
    }
    // Here C_o > 1 and t_d > 0, else end_time == peak_time.
    const double co = st.overinflation;
    const double value = co * s_i * std::pow(co, -(tau - tm.peak_time) / st.deflation_time);
    return {value, -value * std::log(co) / st.deflation_time};
}

double canopy_diameter(const CanopyInflation& c, double s) {
    return c.nominal_diameter * std::sqrt(std::max(s, 0.) / full_drag_area(c));
}

double canopy_diameter_rate(const CanopyInflation& c, double s, double rate) {
    if (!(s > 0.)) return 0.;
    return canopy_diameter(c, s) * rate / (2. * s);
}

std::vector<std::string> check_canopy_inflation(const CanopyInflation& c) {
    std::vector<std::string> p;
    auto finite_positive = [](double v) { return std::isfinite(v) && v > 0.; };
    if (!finite_positive(c.nominal_diameter))
        p.push_back("nominal_diameter: a diameter > 0 m is expected");
    if (c.stages.empty()) {
        p.push_back("stages: at least one stage (the full-open one) is expected");
        return p;
    }
    if (!(std::isfinite(c.initial_drag_area) && c.initial_drag_area >= 0.))
        p.push_back("initial_drag_area: a drag area >= 0 m^2 is expected");
    if (c.stages.back().skipped)
        p.push_back("stages[last].skipped: the full-open stage cannot be skipped");
    double previous = c.initial_drag_area;
    for (std::size_t i = 0; i < c.stages.size(); ++i) {
        const ReefStage& s = c.stages[i];
        const std::string at = "stages[" + std::to_string(i) + "].";
        if (!finite_positive(s.drag_area))
            p.push_back(at + "drag_area: a drag area > 0 m^2 is expected");
        else if (!s.skipped && s.drag_area < previous)
            p.push_back(at +
                        "drag_area: a stage's steady drag area must not be below the one before");
        if (!s.skipped) previous = std::max(previous, s.drag_area);
        if (!finite_positive(s.fill_constant))
            p.push_back(at + "fill_constant: a fill constant > 0 is expected");
        if (!(std::isfinite(s.velocity_exponent) && s.velocity_exponent >= 0.))
            p.push_back(at + "velocity_exponent: an exponent >= 0 is expected");
        if (!finite_positive(s.growth_exponent))
            p.push_back(at + "growth_exponent: an exponent > 0 is expected");
        if (!(std::isfinite(s.overinflation) && s.overinflation >= 1.))
            p.push_back(at + "overinflation: a factor >= 1 is expected (1: no overshoot)");
        if (!(std::isfinite(s.deflation_time) && s.deflation_time >= 0.))
            p.push_back(at + "deflation_time: a time >= 0 s is expected");
        if (i + 1 < c.stages.size() && !s.skipped && s.disreef.empty())
            p.push_back(at + "disreef: a reefed stage needs at least one disreef trigger");
        for (std::size_t k = 0; k < s.disreef.size(); ++k)
            check_trigger(s.disreef[k], at + "disreef[" + std::to_string(k) + "]", p);
    }
    return p;
}

}  // namespace paraload
