#include "paraload/run/fixed_step_run.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>

#include "paraload/dynamics/initial_state.hpp"
#include "paraload/integrate/legacy_rk4_1973.hpp"
#include "paraload/integrate/rk4_stability.hpp"
#include "paraload/integrate/state_vector.hpp"
#include "paraload/run/opening_events.hpp"
#include "paraload/run/print_schedule.hpp"
#include "paraload/run/row_sink.hpp"
#include "paraload/run/run_diagnostics.hpp"
#include "paraload/run/run_events.hpp"
#include "paraload/run/run_limits.hpp"
#include "paraload/run/step_checks.hpp"

namespace paraload::run_internal {
namespace {

// The two call sequences behind one interface.
class Sequence {
  public:
    explicit Sequence(const Model& m)
        : m_(m), listing_(m.options.lagged_bridle_iteration), memory_(initial_call_memory(m)) {}

    // The printed step's evaluation (label 101).
    void observe(double t, State& s, Evaluation& e) {
        ++evaluations_;
        ++print_evaluations_;
        if (listing_)
            evaluate_listing_call(m_, t, s, memory_, e, opening_);
        else
            evaluate(m_, t, s, rcs_, e, opening_);
    }

    // The reaction control's phase, once per step (pure sequence only).
    void begin_step(double t, const State& s) {
        if (listing_ || !m_.options.reaction_control) return;
        rcs_ = update_reaction_control(rcs_, s.forebody.pitch_rate, t, m_.input.reaction_control,
                                       false);
    }

    // One step; `check(t, state, evaluation, at_step_start)` sees every
    // evaluation (the first of a step is at the accepted state).
    template <typename Check>
    void step(double& t, double dt, State& s, Check&& check) {
        int stage = 0;
        if (listing_) {
            legacy_rk4_1973_step(s, t, dt, [&](State& st, double ts) -> Acceleration {
                ++evaluations_;
                evaluate_listing_call(m_, ts, st, memory_, scratch_, opening_);
                check(ts, st, scratch_, stage++ == 0);
                return scratch_.acceleration;
            });
            return;
        }
        StateVector x = pack(s);
        auto system = [&](const StateVector& xv, StateVector& dxdt, double ts) {
            ++evaluations_;
            const State st = unpack(xv);
            evaluate(m_, ts, st, rcs_, scratch_, opening_);
            check(ts, st, scratch_, stage++ == 0);
            dxdt = derivative(st, scratch_.acceleration);
        };
        stepper_.do_step(system, x, t, dt);
        s = unpack(x);
    }

    // The opening's state the evaluations read (null: the table).
    void set_opening(const OpeningState* opening) { opening_ = opening; }

    long evaluations() const { return evaluations_; }
    long print_evaluations() const { return print_evaluations_; }

    // The reaction control's state after the last call (listing) or the
    // last begin_step (pure), for the events a fixed-step run reports.
    const ReactionControlState& reaction_control() const {
        return listing_ ? memory_.reaction_control : rcs_;
    }

  private:
    const Model& m_;
    bool listing_;
    CallMemory memory_;
    ReactionControlState rcs_{};
    const OpeningState* opening_ = nullptr;
    Evaluation scratch_{};
    boost::numeric::odeint::runge_kutta4<StateVector> stepper_;
    long evaluations_ = 0;
    long print_evaluations_ = 0;
};

void set_fixed_stats(RunResult& r, long print_evaluations) {
    IntegratorStats& st = r.stats;
    st.method = IntegrationMethod::rk4;
    st.accepted_steps = r.steps;
    st.rejected_steps = 0;
    st.evaluations = r.rhs_evaluations;
    st.print_evaluations = print_evaluations;
    st.step_evaluations = r.rhs_evaluations - print_evaluations;
    st.events = static_cast<long>(r.events.size());
}

std::string rk4_unstable_message(const RiserMode& mode, double dt, double amplification,
                                 double accumulated) {
    const double w = mode.omega();
    const double stable = rk4_largest_stable_step(mode);
    std::ostringstream o;
    o.precision(3);
    o << "fixed-step RK4 at DT = " << dt
      << " s is unstable for the riser: its mode (K = " << mode.stiffness << " N/m, effective mass "
      << 1. / mode.inverse_mass << " kg, omega = " << w << " rad/s) has omega*DT = " << w * dt
      << " (RK4's limit is 2.83), |R| = " << amplification << " per step, an amplification of "
      << accumulated << " accumulated over the taut steps. Use DT <= " << 0.9 * stable
      << " s to be stable, DT <= " << 0.628 / w
      << " s (ten steps per period) to resolve the mode, or the adaptive integrator (dopri5)";
    return o.str();
}

}  // namespace

RunResult run_fixed_step(const Model& m, int run_number, const IntegratorSettings& settings,
                         const RunOutputs& outputs) {
    RunResult result;
    result.run_number = run_number;
    RowSink sink(m, result, outputs);
    result.geometry = initial_geometry_report(m);
    sink.begin();
    RunDiagnostics diag(result, m);
    Sequence seq(m);

    const RunControl& rc = m.input.run;
    const std::vector<Stop> corners = known_stops(m);
    std::size_t next_corner = 0;
    using Rk4Stability = IntegratorSettings::Rk4Stability;
    const Rk4Stability stability = settings.rk4_stability;
    bool instability_warned = false;
    if (stability != Rk4Stability::off) {
        // Before the run: the stiffest riser mode the case can reach.
        const RiserMode worst = stiffest_riser_mode(m);
        const double stable = rk4_largest_stable_step(worst);
        const double dt_max = std::max(rc.step1, rc.step2);
        if (dt_max > stable) {
            std::ostringstream o;
            o.precision(3);
            o << "DT = " << dt_max << " s is beyond RK4's stability limit " << stable
              << " s for the stiffest riser mode this case can reach (K = " << worst.stiffness
              << " N/m from the largest KKS with the stiffest bridle, against M and MP + min MMA "
                 "= "
              << 1. / (worst.inverse_mass - 1. / m.input.forebody.mass)
              << " kg: omega = " << worst.omega()
              << " rad/s); the riser's amplification is checked at every step (rk4-unstable)";
            result.diagnostics.push_back(
                {Diagnostic::Severity::warning, rc.start_time, 0, "rk4-stability-bound", o.str()});
        }
    }
    AmplificationMonitor monitor(settings.amplification_limit);

    State s = initial_state(m);
    double t = rc.start_time;
    // Inflation by stages: its events at step resolution, applied at each
    // accepted state (the drag area is continuous through them, so the
    // step's first stage, evaluated before, is the same on either side).
    OpeningEvents opening(m);
    opening.start(t, s, result.events, false);
    seq.set_opening(opening.state());
    double dt = rc.step1;
    int every = rc.print_every1;
    // The pure sequence counts steps within each step size, so its times
    // are exact multiples; the listing accumulates T by DT/2 as it did.
    double phase_start = t;
    long phase_steps = 0;
    bool first = true;
    int since_print = 0;
    Evaluation e{};
    State last_good = s;
    double last_good_time = t;
    bool faulted = false;
    std::string fault;
    const char* fault_code = "";
    double fault_time = 0;
    bool final_block = false;
    // What the previous accepted state showed, for the events.
    bool have_previous = false;
    TetherMode was{};
    ReactionControlState was_rcs{};
    std::string bound;
    const long budget = evaluation_budget(settings);

    // Every evaluation is checked; those at an accepted state (the first of
    // each step, and the final block) also feed the peaks and the observer,
    // so that costs no extra evaluation.
    auto check = [&](double ts, const State& st, const Evaluation& ev, bool at_accepted_state) {
        if (at_accepted_state) {
            if (ev.tether.tension > result.peak_tension) {
                result.peak_tension = ev.tether.tension;
                result.peak_tension_time = ts;
            }
            sink.step(ts, st, ev);
            // Events at step resolution: what this state shows that the last did not.
            const TetherMode mode = tether_mode(ev);
            const ReactionControlState& rcs = seq.reaction_control();
            if (have_previous) {
                tether_events(was, mode, ts, false, result.events);
                if (auto ev_rc =
                        reaction_control_event(ts, was_rcs, rcs, m.input.reaction_control, false))
                    result.events.push_back(*ev_rc);
            }
            opening.apply_due(ts, st, ev, true, result.events, false);
            have_previous = true;
            was = mode;
            was_rcs = rcs;
        }
        if (may_need_diagnostic(ev)) diag.check(ts, ev);
        if (faulted) return;
        if (ev.singular) {
            faulted = true;
            fault_code = "singular-matrix";
            fault = "the forebody's mass matrix is singular";
        } else if (const char* q = first_non_finite(ev)) {
            faulted = true;
            fault_code = "non-finite";
            fault = std::string(q) + " is not finite";
        } else if (at_accepted_state && beyond_bounds(pack(st), ev) &&
                   !(bound = out_of_bounds(st, ev)).empty()) {
            faulted = true;
            fault_code = "state-out-of-bounds";
            fault = out_of_bounds_message(bound);
        } else if (at_accepted_state && !final_block && stability != Rk4Stability::off &&
                   !riser_slack(ev)) {
            // A slack riser neither grows nor damps the mode (AmplificationMonitor).
            const RiserMode mode = riser_mode(m, ev);
            if (monitor.add(mode, true, dt)) {
                const std::string what = rk4_unstable_message(
                    mode, dt, monitor.last_amplification(), monitor.accumulated());
                if (stability == Rk4Stability::stop) {
                    faulted = true;
                    fault_code = "rk4-unstable";
                    fault = what;
                } else if (!instability_warned) {
                    instability_warned = true;
                    result.diagnostics.push_back({Diagnostic::Severity::warning, ts, result.rows,
                                                  "rk4-unstable",
                                                  "at T = " + fmt(ts) + " s: " + what +
                                                      "; the results from here on are not reliable",
                                                  true});
                }
            }
        }
        if (faulted) fault_time = ts;
    };

    auto observe = [&](double ts, bool final) {
        seq.observe(ts, s, e);
        check(ts, s, e, final);
        sink.row(ts, s, e, final);
    };

    for (;;) {
        if (stop_requested(settings)) {
            result.end_reason = EndReason::interrupted;
            result.diagnostics.push_back({Diagnostic::Severity::warning, t, result.rows,
                                          "interrupted",
                                          "the run was stopped by request at T = " + fmt(t) +
                                              " s; what was computed up to there is kept"});
            break;
        }
        const bool released = opening.released();
        const bool ending =
            released || end_altitude_switching(rc, s.forebody.z) > 0 || t > rc.end_time;
        seq.begin_step(t, s);
        bool print = first;
        if (!first && ++since_print >= every) {
            since_print = 0;
            print = true;
        }
        if (print) observe(t, false);
        first = false;
        if (faulted) break;
        if (ending) {
            result.end_reason = released ? EndReason::released
                                : end_altitude_switching(rc, s.forebody.z) > 0
                                    ? EndReason::end_altitude
                                    : EndReason::end_time;
            final_block = true;
            observe(t, true);
            result.events.push_back(end_event(result.end_reason, t, rc, false));
            break;
        }
        last_good = s;
        last_good_time = t;
        seq.step(t, dt, s, check);
        ++result.steps;
        if (!m.options.lagged_bridle_iteration) t = phase_start + dt * ++phase_steps;
        // Table corners the step went over, at step resolution (TDTC has
        // its own event below, with the switch it makes).
        for (; next_corner < corners.size() && corners[next_corner].time <= t; ++next_corner) {
            const Stop& c = corners[next_corner];
            if (c.kind != EventKind::step_switch)
                result.events.push_back({t, c.kind, c.description, false});
        }
        if (!faulted && !finite(s)) {
            faulted = true;
            fault_code = "non-finite";
            fault = "the state is no longer finite";
            fault_time = t;
        }
        if (!faulted && seq.evaluations() >= budget) {
            faulted = true;
            fault_code = "evaluation-budget";
            fault = budget_message(budget);
            fault_time = t;
        }
        if (faulted) break;
        if (t > rc.step_switch_time && dt != rc.step2) {
            dt = rc.step2;
            every = rc.print_every2;
            phase_start = t;
            phase_steps = 0;
            result.events.push_back(
                {t, EventKind::step_switch,
                 "T > TDTC = " + fmt(rc.step_switch_time) + " s: DT = DT2 = " + fmt(rc.step2) +
                     " s, a block every DTP2 = " + std::to_string(rc.print_every2) + " steps",
                 false});
        } else if (t > rc.step_switch_time) {
            every = rc.print_every2;
        }
    }
    if (faulted) {
        result.end_reason = EndReason::numerical_failure;
        result.final_block = -1;
        std::ostringstream o;
        if (std::string(fault_code) == "rk4-unstable") {
            o << "numerical failure at T = " << fault_time << " s: " << fault
              << ". The run stops here; state at T = " << fault_time
              << " s: " << format_state(last_good) << '.';
        } else {
            o << "numerical failure at T = " << fault_time << " s: " << fault
              << "; last finite state, at T = " << last_good_time
              << " s: " << format_state(last_good)
              << ". The run stops here; a smaller step (DT1, DT2) may help.";
        }
        diag.fatal(fault_time, fault_code, o.str());
    }
    diag.finish();
    result.rhs_evaluations = seq.evaluations();
    set_fixed_stats(result, seq.print_evaluations());
    if (result.steps > 0) {
        result.stats.smallest_step = std::min(rc.step1, dt);
        result.stats.largest_step = std::max(rc.step1, dt);
    }
    return result;
}

}  // namespace paraload::run_internal
