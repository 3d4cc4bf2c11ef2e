// A small event-locating driver for the opening's tests: Boost odeint's
// dense-output dopri5 integrates a test's own equations, and after each
// step the opening's armed events are checked for a rise through zero,
// located on the dense output with TOMS 748 (integrate/event_location.hpp)
// and the earliest applied. The library's drivers will do the same through
// the redesigned event interface; this one exists so the component can be
// tested before that lands.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <boost/numeric/odeint.hpp>

#include "paraload/inflation/opening_phases.hpp"
#include "paraload/integrate/event_location.hpp"

namespace paraload::test {

struct LocatedEvent {
    double time = 0;
    OpeningEventKind kind = OpeningEventKind::drag_area_corner;
    std::string description;
    double bracket = 0;  // width of the located bracket [s]
};

template <class State>
struct OpeningRun {
    using Rhs = std::function<void(const State&, State&, double, const OpeningState&)>;
    using Sample = std::function<FlightSample(double, const State&, const OpeningState&)>;
    // Called once per accepted step with the step's interval and the dense output.
    using Observe = std::function<void(double, double, const std::function<State(double)>&,
                                       const OpeningState&)>;

    const OpeningSequence* sequence = nullptr;
    Rhs rhs;
    Sample sample;
    Observe observe;
    double tolerance = 1e-12;        // odeint's absolute and relative tolerance
    double event_tolerance = 1e-12;  // bracket width [s]
    double first_step = 1e-4;        // [s]

    // From (t, x) to t_end or the first event, which is applied to `phase`
    // (x is left at the event's time). Returns the event, if one happened.
    std::optional<LocatedEvent> advance(double& t, State& x, double t_end,
                                        OpeningState& phase) const {
        namespace odeint = boost::numeric::odeint;
        if (!(t < t_end)) return std::nullopt;
        auto stepper =
            odeint::make_dense_output(tolerance, tolerance, odeint::runge_kutta_dopri5<State>());
        const OpeningState frozen = phase;
        auto system = [&](const State& y, State& dy, double time) { rhs(y, dy, time, frozen); };
        stepper.initialize(x, t, std::min(first_step, t_end - t));
        const std::vector<OpeningEvent> events = armed_events(*sequence, frozen);
        auto state_at = [&](double time) {
            State y = x;
            stepper.calc_state(time, y);
            return y;
        };
        auto g = [&](const OpeningEvent& e, double time, const State& y) {
            return e.switching(time, sample(time, y, frozen));
        };
        std::vector<double> before(events.size());
        for (std::size_t i = 0; i < events.size(); ++i) before[i] = g(events[i], t, x);
        while (stepper.current_time() < t_end) {
            const auto [a, b] = stepper.do_step(system);
            std::optional<std::size_t> fire;
            SignChange best{};
            for (std::size_t i = 0; i < events.size(); ++i) {
                const double after = g(events[i], b, stepper.current_state());
                if (before[i] < 0. && after >= 0.) {
                    auto gi = [&](double time) { return g(events[i], time, state_at(time)); };
                    const SignChange c =
                        locate_sign_change(gi, a, b, before[i], after, event_tolerance);
                    if (c.after <= t_end && (!fire || c.after < best.after)) {
                        fire = i;
                        best = c;
                    }
                }
                before[i] = after;
            }
            // Observed up to the event: past it the frozen phase's equations no longer hold.
            if (observe) observe(a, fire ? best.after : std::min(b, t_end), state_at, frozen);
            if (fire) {
                const OpeningEvent& e = events[*fire];
                t = best.after;
                x = state_at(t);
                if (e.action) e.action(t, sample(t, x, frozen), phase);
                return LocatedEvent{t, e.kind, e.description, best.after - best.before};
            }
        }
        t = t_end;
        x = state_at(t_end);
        return std::nullopt;
    }
};

}  // namespace paraload::test
