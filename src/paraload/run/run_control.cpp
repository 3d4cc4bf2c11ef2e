#include "paraload/run/run_control.hpp"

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

#include <boost/math/tools/minima.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>

#include "paraload/dynamics/initial_state.hpp"
#include "paraload/integrate/dopri5_stepper.hpp"
#include "paraload/integrate/event_location.hpp"
#include "paraload/integrate/legacy_rk4_1973.hpp"
#include "paraload/integrate/rk4_stability.hpp"
#include "paraload/integrate/state_vector.hpp"
#include "paraload/run/print_record_builder.hpp"

namespace paraload {
namespace {

std::string format_state(const State& s) {
    std::ostringstream o;
    o.precision(9);
    o << "X=" << s.forebody.x << " Z=" << s.forebody.z << " THE=" << s.forebody.pitch
      << " XD=" << s.forebody.x_rate << " ZD=" << s.forebody.z_rate
      << " THED=" << s.forebody.pitch_rate << " XP=" << s.decelerator.x << " ZP=" << s.decelerator.z
      << " THEP=" << s.decelerator.pitch << " XPD=" << s.decelerator.x_rate
      << " ZPD=" << s.decelerator.z_rate << " THEPD=" << s.decelerator.pitch_rate;
    return o.str();
}

bool finite(const State& s) {
    for (double v : pack(s))
        if (!std::isfinite(v)) return false;
    return true;
}

// The first non-finite quantity of an evaluation, or nullptr.
const char* non_finite(const Evaluation& e) {
    const Acceleration& a = e.acceleration;
    const std::pair<const char*, double> q[] = {
        {"TENS", e.tether.tension},      {"DAMP", e.tether.damping_force},
        {"LT", e.tether.riser.LT},       {"XDD", a.forebody.x},
        {"ZDD", a.forebody.z},           {"THEDD", a.forebody.pitch},
        {"XPDD", a.decelerator.x},       {"ZPDD", a.decelerator.z},
        {"THEPDD", a.decelerator.pitch},
    };
    for (const auto& [name, v] : q)
        if (!std::isfinite(v)) return name;
    return nullptr;
}

struct TableRange {
    unsigned flag;
    const char* code;
    const char* what;
};
constexpr std::array<TableRange, 7> kTables{{
    {kForebodyMach, "table-range-forebody-mach", "forebody Mach number outside AAM"},
    {kForebodyAlpha, "table-range-forebody-alpha", "forebody |alpha| outside AALP"},
    {kDeceleratorMach, "table-range-decelerator-mach", "decelerator Mach number outside AAMP"},
    {kDeceleratorAlpha, "table-range-decelerator-alpha", "decelerator |alpha| outside AALPP"},
    {kInflationTime, "table-range-inflation-time", "time outside the inflation table TTI"},
    {kGustTime, "table-range-gust-time", "time outside the gust table TTG"},
    {kTensionTable, "table-range-tension", "riser tension outside the spring table TTENS"},
}};

// Collects the diagnostics of one run; each kind of warning is reported
// in full the first few times, then counted.
class Diagnostics {
  public:
    explicit Diagnostics(RunResult& r, const Model& m) : result_(r), model_(m) {}

    void check(double t, const Evaluation& e) {
        const double deg = model_.k.degrees_per_radian;
        for (const TableRange& tr : kTables) {
            if (!(e.out_of_range & tr.flag) || (reported_ranges_ & tr.flag)) continue;
            reported_ranges_ |= tr.flag;
            std::ostringstream o;
            o.precision(6);
            o << tr.what << " (";
            switch (tr.flag) {
                case kForebodyMach:
                    o << "AM = " << e.forebody.mach;
                    break;
                case kForebodyAlpha:
                    o << "ALPHA = " << e.forebody.alpha * deg << " deg";
                    break;
                case kDeceleratorMach:
                    o << "AMP = " << e.decelerator.mach;
                    break;
                case kDeceleratorAlpha:
                    o << "ALPHAP = " << e.decelerator.alpha * deg << " deg";
                    break;
                case kTensionTable:
                    o << "TENS = " << e.tether.tension << " N";
                    break;
                default:
                    o << "T = " << t << " s";
                    break;
            }
            o << "); the table's end value is held from here on (first at T = " << t << " s)";
            add(Diagnostic::Severity::warning, t, tr.code, o.str());
        }
        if (!e.tether.converged) {
            ++not_converged_;
            last_not_converged_ = t;
            if (not_converged_ <= kDetailed) {
                std::ostringstream o;
                o.precision(6);
                o << "bridle iteration did not converge in " << e.tether.passes
                  << " passes at T = " << t << " s (PHI = " << e.tether.riser.PHI * deg
                  << " deg, TENS = " << e.tether.tension << " N)";
                add(Diagnostic::Severity::warning, t, "bridle-not-converged", o.str());
            }
        }
    }

    void fatal(double t, const char* code, const std::string& message) {
        add(Diagnostic::Severity::fatal, t, code, message);
    }

    void finish() {
        if (not_converged_ > kDetailed) {
            add(Diagnostic::Severity::warning, last_not_converged_, "bridle-not-converged-count",
                "bridle iteration did not converge at " + std::to_string(not_converged_) +
                    " calls in all (the first " + std::to_string(kDetailed) + " listed)");
        }
    }

    long not_converged() const { return not_converged_; }

  private:
    static constexpr long kDetailed = 20;
    void add(Diagnostic::Severity s, double t, const char* code, std::string message) {
        result_.diagnostics.push_back(
            {s, t, static_cast<int>(result_.blocks.size()), code, std::move(message)});
    }
    RunResult& result_;
    const Model& model_;
    unsigned reported_ranges_ = 0;
    long not_converged_ = 0;
    double last_not_converged_ = 0;  // time of the last failed iteration
};

// The two call sequences behind one interface.
class Sequence {
  public:
    explicit Sequence(const Model& m)
        : m_(m), listing_(m.options.lagged_bridle_iteration), memory_(initial_call_memory(m)) {}

    // The printed step's evaluation (label 101).
    void observe(double t, State& s, Evaluation& e) {
        ++evaluations_;
        if (listing_)
            evaluate_listing_call(m_, t, s, memory_, e);
        else
            evaluate(m_, t, s, rcs_, e);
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
                evaluate_listing_call(m_, ts, st, memory_, scratch_);
                check(ts, st, scratch_, stage++ == 0);
                return scratch_.acceleration;
            });
            return;
        }
        StateVector x = pack(s);
        auto system = [&](const StateVector& xv, StateVector& dxdt, double ts) {
            ++evaluations_;
            const State st = unpack(xv);
            evaluate(m_, ts, st, rcs_, scratch_);
            check(ts, st, scratch_, stage++ == 0);
            dxdt = derivative(st, scratch_.acceleration);
        };
        stepper_.do_step(system, x, t, dt);
        s = unpack(x);
    }

    long evaluations() const { return evaluations_; }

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
    Evaluation scratch_{};
    boost::numeric::odeint::runge_kutta4<StateVector> stepper_;
    long evaluations_ = 0;
};

// ---- events shared by both integrators ------------------------------------

double riser_stretch(const Evaluation& e) {
    return e.tether.riser.LT - e.tether.unstretched_length;
}
bool riser_slack(const Evaluation& e) {
    return riser_stretch(e) < 0.;
}

const char* configuration_text(BridleConfiguration c) {
    switch (c) {
        case BridleConfiguration::both_legs:
            return "both bridle legs taut (the riser pulls from the confluence point)";
        case BridleConfiguration::at_attach_point2:
            return "bridle leg LH1 slack (PHI > PHI2): the riser and leg LH2 pull from attach "
                   "point 2";
        case BridleConfiguration::at_attach_point1:
            return "bridle leg LH2 slack (PHI < -PHI1): the riser and leg LH1 pull from attach "
                   "point 1";
    }
    return "";
}

std::string fmt(double v, int precision = 6) {
    std::ostringstream o;
    o.precision(precision);
    o << v;
    return o.str();
}

Event riser_event(double t, bool slack, bool located) {
    return {t, slack ? EventKind::riser_slack : EventKind::riser_taut,
            slack ? "riser slack (LT < LT0): no tension" : "riser taut (LT >= LT0)", located};
}

Event bridle_event(double t, BridleConfiguration to, bool located) {
    return {t, EventKind::bridle_configuration, configuration_text(to), located};
}

// The event a change of the reaction control's state is, if any.
std::optional<Event> reaction_control_event(double t, const ReactionControlState& from,
                                            const ReactionControlState& to,
                                            const ReactionControl& p, bool located) {
    using Phase = ReactionControlState::Phase;
    if (from.phase == to.phase) {
        if (to.phase == Phase::ramp && (from.torque > 0.) != (to.torque > 0.))
            return Event{t, EventKind::reaction_control_reverse,
                         "reaction control: THED changed sign during the ramp, the torque "
                         "follows (now " +
                             fmt(to.torque) + " N m)",
                         located};
        return std::nullopt;
    }
    const double deg = 180. / 3.14159265358979323846;
    switch (to.phase) {
        case Phase::full:
            return Event{t, EventKind::reaction_control_on,
                         "reaction control on: full torque " + fmt(to.torque) +
                             " N m against THED (|THED| >= " +
                             fmt(from.phase == Phase::off ? p.rate_on * deg : p.rate_off * deg) +
                             " deg/s)",
                         located};
        case Phase::ramp:
            return Event{t, EventKind::reaction_control_ramp,
                         "reaction control ramps down: |THED| <= THEDL = " + fmt(p.rate_off * deg) +
                             " deg/s, torque to zero over DTVC = " + fmt(p.valve_close_time) + " s",
                         located};
        case Phase::off:
            return Event{t, EventKind::reaction_control_off, "reaction control off", located};
    }
    return std::nullopt;
}

// Interior corners of a piecewise-linear table whose end values are held:
// the breakpoints where any column's slope changes, strictly inside (lo, hi).
std::vector<std::pair<double, int>> table_corners(const std::vector<double>& x,
                                                  const std::vector<const std::vector<double>*>& ys,
                                                  double lo, double hi) {
    std::vector<std::pair<double, int>> out;
    const std::size_t n = x.size();
    if (n < 2) return out;
    auto slope = [&](const std::vector<double>& y, std::size_t seg) {
        // segment `seg` runs from x[seg-1] to x[seg]; 0 and n are the held ends
        if (seg == 0 || seg >= n) return 0.;
        return (y[seg] - y[seg - 1]) / (x[seg] - x[seg - 1]);
    };
    for (std::size_t i = 0; i < n; ++i) {
        if (!(x[i] > lo && x[i] < hi)) continue;
        bool corner = false;
        for (const auto* y : ys)
            if (y->size() == n && slope(*y, i) != slope(*y, i + 1)) corner = true;
        if (corner) out.emplace_back(x[i], static_cast<int>(i) + 1);
    }
    return out;
}

void set_fixed_stats(RunResult& r) {
    IntegratorStats& st = r.stats;
    st.method = IntegrationMethod::rk4;
    st.accepted_steps = r.steps;
    st.rejected_steps = 0;
    st.evaluations = r.rhs_evaluations;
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

// ---- fixed-step RK4 (both call sequences) ---------------------------------

RunResult run_fixed_step(const Model& m, int run_number, const IntegratorSettings& settings,
                         const StepObserver* observer) {
    RunResult result;
    result.run_number = run_number;
    result.geometry = initial_geometry_report(m);
    Diagnostics diag(result, m);
    Sequence seq(m);

    const RunControl& rc = m.input.run;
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
    bool was_slack = false;
    BridleConfiguration was_configuration = BridleConfiguration::both_legs;
    ReactionControlState was_rcs{};

    // Every evaluation is checked; those at an accepted state (the first of
    // each step, and the final block) also feed the peaks and the observer,
    // so that costs no extra evaluation.
    auto check = [&](double ts, const State& st, const Evaluation& ev, bool at_accepted_state) {
        if (at_accepted_state) {
            if (ev.tether.tension > result.peak_tension) {
                result.peak_tension = ev.tether.tension;
                result.peak_tension_time = ts;
            }
            if (observer && observer->on_step) observer->on_step(ts, st, ev);
            // Events at step resolution: what this state shows that the last did not.
            const bool slack = riser_slack(ev);
            const ReactionControlState& rcs = seq.reaction_control();
            if (have_previous) {
                if (slack != was_slack) result.events.push_back(riser_event(ts, slack, false));
                if (ev.tether.configuration != was_configuration)
                    result.events.push_back(bridle_event(ts, ev.tether.configuration, false));
                if (auto ev_rc =
                        reaction_control_event(ts, was_rcs, rcs, m.input.reaction_control, false))
                    result.events.push_back(*ev_rc);
            }
            have_previous = true;
            was_slack = slack;
            was_configuration = ev.tether.configuration;
            was_rcs = rcs;
        }
        diag.check(ts, ev);
        if (faulted) return;
        if (ev.singular) {
            faulted = true;
            fault_code = "singular-matrix";
            fault = "the forebody's mass matrix is singular";
        } else if (const char* q = non_finite(ev)) {
            faulted = true;
            fault_code = "non-finite";
            fault = std::string(q) + " is not finite";
        } else if (at_accepted_state && !final_block && stability != Rk4Stability::off) {
            const RiserMode mode = riser_mode(m, ev);
            if (monitor.add(mode, !riser_slack(ev), dt)) {
                const std::string what = rk4_unstable_message(
                    mode, dt, monitor.last_amplification(), monitor.accumulated());
                if (stability == Rk4Stability::stop) {
                    faulted = true;
                    fault_code = "rk4-unstable";
                    fault = what;
                } else if (!instability_warned) {
                    instability_warned = true;
                    result.diagnostics.push_back(
                        {Diagnostic::Severity::warning, ts, static_cast<int>(result.blocks.size()),
                         "rk4-unstable",
                         "at T = " + fmt(ts) + " s: " + what +
                             "; the results from here on are not reliable"});
                }
            }
        }
        if (faulted) fault_time = ts;
    };

    auto observe = [&](double ts, bool final) {
        seq.observe(ts, s, e);
        check(ts, s, e, final);
        result.blocks.push_back(build_print_record(m, ts, s, e));
    };

    for (;;) {
        const bool ending = s.forebody.z < rc.end_altitude || t > rc.end_time;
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
            result.end_reason =
                s.forebody.z < rc.end_altitude ? EndReason::end_altitude : EndReason::end_time;
            result.final_block = static_cast<int>(result.blocks.size());
            final_block = true;
            observe(t, true);
            if (result.end_reason == EndReason::end_altitude)
                result.events.push_back({t, EventKind::end_altitude,
                                         "Z < HHH = " + fmt(rc.end_altitude) + " m", false});
            else
                result.events.push_back(
                    {t, EventKind::end_time, "T > TTT = " + fmt(rc.end_time) + " s", false});
            break;
        }
        last_good = s;
        last_good_time = t;
        seq.step(t, dt, s, check);
        ++result.steps;
        if (!m.options.lagged_bridle_iteration) t = phase_start + dt * ++phase_steps;
        if (!faulted && !finite(s)) {
            faulted = true;
            fault_code = "non-finite";
            fault = "the state is no longer finite";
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
    set_fixed_stats(result);
    if (result.steps > 0) {
        result.stats.smallest_step = std::min(rc.step1, dt);
        result.stats.largest_step = std::max(rc.step1, dt);
    }
    return result;
}

// ---- dopri5 with located events (pure sequence) ---------------------------

// A known time the adaptive run steps to exactly.
struct Stop {
    double time;
    EventKind kind;
    std::string description;
};

std::vector<Stop> known_stops(const Model& m) {
    const Case& c = m.input;
    const RunControl& rc = c.run;
    std::vector<Stop> out;
    const InflationSchedule& inf = c.decelerator.inflation;
    for (const auto& [time, index] :
         table_corners(inf.time, {&inf.area, &inf.added_mass, &inf.pitch_inertia}, rc.start_time,
                       rc.end_time))
        out.push_back(
            {time, EventKind::inflation_breakpoint,
             "inflation table corner TTI(" + std::to_string(index) + ") = " + fmt(time) + " s"});
    for (const auto& [time, index] :
         table_corners(c.gust.x, {&c.gust.y}, rc.start_time, rc.end_time))
        out.push_back(
            {time, EventKind::gust_breakpoint,
             "gust table corner TTG(" + std::to_string(index) + ") = " + fmt(time) + " s"});
    if (rc.step_switch_time > rc.start_time && rc.step_switch_time < rc.end_time)
        out.push_back({rc.step_switch_time, EventKind::step_switch,
                       "T = TDTC = " + fmt(rc.step_switch_time) + " s: a block every DTP2*DT2 = " +
                           fmt(rc.print_every2 * rc.step2) + " s from here on"});
    std::stable_sort(out.begin(), out.end(),
                     [](const Stop& a, const Stop& b) { return a.time < b.time; });
    return out;
}

// Printed rows at T0 + k DTP1 DT1 up to TDTC, then every DTP2 DT2 from the
// last of those (times as products, so they do not drift).
class PrintSchedule {
  public:
    PrintSchedule(const RunControl& rc)
        : base_(rc.start_time),
          period_(rc.print_every1 * rc.step1),
          switch_(rc.step_switch_time),
          period2_(rc.print_every2 * rc.step2) {}
    double next() {
        if (k_ > 0 && !(period_ > 0.)) return HUGE_VAL;  // no schedule (DTP or DT zero)
        double t = base_ + static_cast<double>(k_) * period_;
        if (!switched_ && t > switch_ + 1e-9 * period_) {
            base_ = base_ + static_cast<double>(k_ - 1) * period_;
            period_ = period2_;
            k_ = 1;
            switched_ = true;
            if (!(period_ > 0.)) return HUGE_VAL;
            t = base_ + period_;
        }
        return t;
    }
    void advance() { ++k_; }
    double tolerance() const {
        const double p = std::min(period_, period2_);
        return p > 0. && std::isfinite(p) ? 1e-9 * p : 0.;
    }

  private:
    double base_, period_, switch_, period2_;
    long k_ = 0;
    bool switched_ = false;
};

class AdaptiveRun {
  public:
    AdaptiveRun(const Model& m, const IntegratorSettings& s, const StepObserver* observer,
                RunResult& result)
        : m_(m),
          set_(s),
          observer_(observer),
          result_(result),
          diag_(result, m),
          rc_(m.input.run),
          rcs_params_(m.input.reaction_control),
          stepper_(s.rtol, s.atol),
          prints_(m.input.run),
          stops_(known_stops(m)) {
        rcs_active_ = m.options.reaction_control && rcs_params_.max_torque != 0.;
    }

    void run();

  private:
    using Phase = ReactionControlState::Phase;

    // One evaluation of the right-hand side with the current phase.
    void eval(double t, const StateVector& x, Evaluation& e, long& counter) {
        ++counter;
        evaluate(m_, t, unpack(x), rcs_, e);
    }
    static const char* fault_of(const Evaluation& e) {
        if (e.singular) return "the forebody's mass matrix is singular";
        if (const char* q = non_finite(e)) return q;
        return nullptr;
    }

    // What a step can find inside it: switching functions of the state
    // alone (the ground, the reaction control's thresholds), located on the
    // dense output without evaluations; the riser's stretch and the bridle
    // configuration, located with evaluations at dense-output states.
    enum class Found {
        none,
        altitude,
        rcs_on,
        rcs_ramp,
        rcs_full_again,
        rcs_reverse,
        riser,
        bridle
    };
    struct Detection {
        Found what = Found::none;
        double before = 0, after = 0;
    };

    Detection detect(double t0, const StateVector& x0, const Evaluation& e0, double t1,
                     const StateVector& x1, const Evaluation& e1);
    void consider(Detection& best, Found what, const SignChange& c) {
        if (best.what == Found::none || c.before < best.before) best = {what, c.before, c.after};
    }

    void accept(double t1, const StateVector& x1, const Evaluation& e1, const StateVector& d1);
    void observe_state();
    void print_due();
    bool record_tether_events(const Evaluation& from, const Evaluation& to, double t);
    void hop(double after);
    static constexpr int kMaxAttempts = 8;
    void refine_peak();
    void update_peak(double t, double tension) {
        if (tension > result_.peak_tension) {
            result_.peak_tension = tension;
            result_.peak_tension_time = t;
        }
    }
    // Applies a state event found at the current time.
    void apply_state_event(Found what);
    void restart();
    double next_stop() const;
    void finish(EndReason why);
    void fail(double t, const char* code, const std::string& what);

    const Model& m_;
    const IntegratorSettings& set_;
    const StepObserver* observer_;
    RunResult& result_;
    Diagnostics diag_;
    const RunControl& rc_;
    const ReactionControl& rcs_params_;
    Dopri5Stepper stepper_;
    PrintSchedule prints_;
    std::vector<Stop> stops_;
    std::size_t next_stop_index_ = 0;
    bool rcs_active_ = false;
    ReactionControlState rcs_{};

    // The current, accepted state.
    double t_ = 0;
    StateVector x_{}, dxdt_{};
    Evaluation e_{};
    double h_ = 0;
    bool ended_ = false;
    // Stage evaluations of the step being tried that need reporting.
    std::vector<std::pair<double, Evaluation>> flagged_;
    const char* stage_fault_ = nullptr;
    Evaluation stage_{};
    // The last accepted states with their steps' dense output, for the peak.
    struct PeakSample {
        double t;
        double tension;
        Dopri5Stepper::Segment segment;  // the step that ended at t
    };
    std::vector<PeakSample> samples_;
    // A located event the next step ends at.
    struct Target {
        bool active = false;
        Found what = Found::none;
        double time = 0;   // where the step ends (before the event for riser and bridle)
        double after = 0;  // the first time on the other side
        int attempts = 0;
    } target_;
};

double AdaptiveRun::next_stop() const {
    double stop = rc_.end_time;
    if (next_stop_index_ < stops_.size()) stop = std::min(stop, stops_[next_stop_index_].time);
    if (rcs_active_ && rcs_.phase == Phase::ramp)
        stop = std::min(stop, rcs_.held_until + rcs_params_.valve_close_time);
    if (target_.active) stop = std::min(stop, target_.time);
    return stop;
}

AdaptiveRun::Detection AdaptiveRun::detect(double t0, const StateVector& x0, const Evaluation& e0,
                                           double t1, const StateVector& x1, const Evaluation& e1) {
    Detection best;
    const double tol = set_.event_time_tolerance;
    IntegratorStats& st = result_.stats;
    auto state_fn = [&](auto&& g, Found what, bool triggered_before, bool triggered_after) {
        if (triggered_before || !triggered_after) return;
        // g < 0 before the event, >= 0 on the triggered side.
        const double ga = std::min(g(x0), -1e-300);
        const double gb = g(x1);
        consider(best, what,
                 locate_sign_change([&](double t) { return g(stepper_.state_at(t)); }, t0, t1, ga,
                                    gb, tol));
    };
    // Z = HHH
    {
        auto g = [&](const StateVector& x) { return rc_.end_altitude - x[1]; };
        state_fn(g, Found::altitude, x0[1] < rc_.end_altitude, x1[1] < rc_.end_altitude);
    }
    if (rcs_active_) {
        const double on = rcs_params_.rate_on, off = rcs_params_.rate_off;
        auto rate = [](const StateVector& x) { return x[8]; };
        if (rcs_.phase == Phase::off) {
            auto g = [&](const StateVector& x) { return std::fabs(rate(x)) - on; };
            state_fn(g, Found::rcs_on, g(x0) >= 0., g(x1) >= 0.);
        } else if (rcs_.phase == Phase::full) {
            auto g = [&](const StateVector& x) { return off - std::fabs(rate(x)); };
            state_fn(g, Found::rcs_ramp, g(x0) >= 0., g(x1) >= 0.);
        } else {
            auto g = [&](const StateVector& x) { return std::fabs(rate(x)) - off; };
            state_fn(g, Found::rcs_full_again, g(x0) > 0., g(x1) > 0.);
            // the torque follows the sign of THED
            const double sign = rcs_.torque > 0. ? -1. : 1.;  // the rate's sign it opposes
            auto r = [&](const StateVector& x) { return -sign * rate(x); };
            state_fn(r, Found::rcs_reverse, r(x0) > 0., r(x1) > 0.);
        }
    }
    // The riser and the bridle: from evaluations on the dense output.
    Evaluation probe{};
    auto probe_at = [&](double t) -> const Evaluation& {
        eval(t, stepper_.state_at(t), probe, st.event_evaluations);
        diag_.check(t, probe);
        return probe;
    };
    if (riser_slack(e0) != riser_slack(e1)) {
        const double sign = riser_slack(e0) ? -1. : 1.;
        auto g = [&](double t) {
            const Evaluation& e = probe_at(t);
            return fault_of(e) ? sign * 1e-300 : riser_stretch(e);
        };
        const double ga = riser_stretch(e0) == 0. ? sign * 1e-300 : riser_stretch(e0);
        consider(best, Found::riser, locate_sign_change(g, t0, t1, ga, riser_stretch(e1), tol));
    }
    if (e0.tether.configuration != e1.tether.configuration) {
        const BridleConfiguration from = e0.tether.configuration;
        const BridleConfiguration to = e1.tether.configuration;
        // The boundary is the pull angle at -SIG1 (leg LH2 going slack) or
        // SIG2 (leg LH1): that angle's distance gives the magnitude, the
        // configuration the side.
        const bool side2 = from == BridleConfiguration::at_attach_point2 ||
                           to == BridleConfiguration::at_attach_point2;
        const bool side1 = from == BridleConfiguration::at_attach_point1 ||
                           to == BridleConfiguration::at_attach_point1;
        auto distance = [&](const Evaluation& e) {
            const TetherSolution& w = e.tether;
            if (side1 && side2) return 1.;
            return side2 ? std::fabs(w.sector2 - w.riser.PHI) : std::fabs(w.riser.PHI + w.sector1);
        };
        auto g = [&](double t) {
            const Evaluation& e = probe_at(t);
            const double d = std::max(distance(e), 1e-300);
            if (fault_of(e)) return 1e-300;
            return e.tether.configuration == from ? d : -d;
        };
        consider(best, Found::bridle,
                 locate_sign_change(g, t0, t1, std::max(distance(e0), 1e-300),
                                    -std::max(distance(e1), 1e-300), tol));
    }
    return best;
}

void AdaptiveRun::observe_state() {
    update_peak(t_, e_.tether.tension);
    if (observer_ && observer_->on_step) observer_->on_step(t_, unpack(x_), e_);
}

// Rows due at the current time (within the schedule's rounding), from the
// current evaluation; rows inside a step are written by accept().
void AdaptiveRun::print_due() {
    while (prints_.next() <= t_ + prints_.tolerance()) {
        result_.blocks.push_back(build_print_record(m_, t_, unpack(x_), e_));
        prints_.advance();
    }
}

// A maximum of the tension that may beat the peak: when the tension at the
// last three accepted states (no event between them) peaks at the middle
// one, the maximum lies within the two steps around it; Brent's method on
// their stored dense output finds it, if a parabola through the three
// says it may exceed the peak so far.
void AdaptiveRun::refine_peak() {
    if (!set_.locate_peak_tension || samples_.size() < 3) return;
    const PeakSample& a = samples_[samples_.size() - 3];
    const PeakSample& b = samples_[samples_.size() - 2];
    const PeakSample& c = samples_[samples_.size() - 1];
    if (!(b.tension >= a.tension && b.tension >= c.tension && b.tension > 0.)) return;
    // The parabola through the three samples, at its vertex.
    const double h1 = b.t - a.t, h2 = c.t - b.t;
    const double d1 = (b.tension - a.tension) / h1, d2 = (c.tension - b.tension) / h2;
    const double curvature = (d2 - d1) / (h1 + h2);  // half the second derivative
    double estimate = b.tension;
    if (curvature < 0.) {
        const double slope_b = d1 + curvature * h1;  // at b
        estimate = b.tension - slope_b * slope_b / (4. * curvature);
    }
    if (estimate < result_.peak_tension * (1. - 1e-3)) return;
    IntegratorStats& st = result_.stats;
    Evaluation probe{};
    auto negative_tension = [&](double t) {
        const StateVector x = t <= b.t ? b.segment.at(t) : c.segment.at(t);
        eval(t, x, probe, st.peak_evaluations);
        diag_.check(t, probe);
        return fault_of(probe) ? 0. : -probe.tether.tension;
    };
    std::uintmax_t iterations = 60;
    const auto r =
        boost::math::tools::brent_find_minima(negative_tension, a.t, c.t, 26, iterations);
    update_peak(r.first, -r.second);
}

void AdaptiveRun::restart() {
    samples_.clear();
    eval(t_, x_, e_, result_.stats.step_evaluations);
    diag_.check(t_, e_);
    dxdt_ = derivative(unpack(x_), e_.acceleration);
    stepper_.restart();
}

void AdaptiveRun::apply_state_event(Found what) {
    const ReactionControlState before = rcs_;
    const double rate = x_[8];
    const double tor = rcs_params_.max_torque;
    switch (what) {
        case Found::rcs_on:
        case Found::rcs_full_again:
            rcs_.phase = Phase::full;
            rcs_.torque = rate > 0. ? -tor : tor;
            rcs_.held_until = t_;
            break;
        case Found::rcs_ramp:
            rcs_.held_until = t_;
            if (rcs_params_.valve_close_time > 0.) {
                rcs_.phase = Phase::ramp;
                rcs_.torque = rate > 0. ? -tor : tor;
            } else {
                rcs_.phase = Phase::off;
                rcs_.torque = 0.;
            }
            break;
        case Found::rcs_reverse:
            rcs_.torque = -rcs_.torque;
            break;
        default:
            return;
    }
    if (auto ev = reaction_control_event(t_, before, rcs_, rcs_params_, true))
        result_.events.push_back(*ev);
    restart();
}

// The riser and bridle events between two evaluations, at time t.
bool AdaptiveRun::record_tether_events(const Evaluation& from, const Evaluation& to, double t) {
    bool changed = false;
    if (riser_slack(from) != riser_slack(to)) {
        result_.events.push_back(riser_event(t, riser_slack(to), true));
        changed = true;
    }
    if (from.tether.configuration != to.tether.configuration) {
        result_.events.push_back(bridle_event(t, to.tether.configuration, true));
        changed = true;
    }
    return changed;
}

// From the accepted state just before a located riser or bridle event,
// across the bracket (at most the event tolerance) with an Euler step to
// its first time on the far side; the integration restarts there.
void AdaptiveRun::hop(double after) {
    const Evaluation before = e_;
    if (after > t_) {
        StateVector xb = x_;
        for (std::size_t i = 0; i < xb.size(); ++i) xb[i] += (after - t_) * dxdt_[i];
        Evaluation eb{};
        eval(after, xb, eb, result_.stats.event_evaluations);
        diag_.check(after, eb);
        if (fault_of(eb)) return;
        t_ = after;
        x_ = xb;
        e_ = eb;
        dxdt_ = derivative(unpack(x_), e_.acceleration);
        observe_state();
    }
    samples_.clear();
    if (record_tether_events(before, e_, t_)) stepper_.restart();
}

void AdaptiveRun::fail(double t, const char* code, const std::string& what) {
    std::ostringstream o;
    o << "numerical failure at T = " << t << " s: " << what
      << "; last accepted state, at T = " << t_ << " s: " << format_state(unpack(x_))
      << ". The run stops here.";
    diag_.fatal(t, code, o.str());
    result_.end_reason = EndReason::numerical_failure;
    result_.final_block = -1;
    ended_ = true;
}

void AdaptiveRun::finish(EndReason why) {
    print_due();
    result_.end_reason = why;
    if (why == EndReason::end_altitude)
        result_.events.push_back(
            {t_, EventKind::end_altitude, "Z = HHH = " + fmt(rc_.end_altitude) + " m", true});
    else
        result_.events.push_back(
            {t_, EventKind::end_time, "T = TTT = " + fmt(rc_.end_time) + " s", true});
    result_.final_block = static_cast<int>(result_.blocks.size());
    result_.blocks.push_back(build_print_record(m_, t_, unpack(x_), e_));
    ended_ = true;
}

// Makes (t1, x1) the current state after an accepted step: the rows inside
// the step from its dense output, the warnings its stages raised, the peak.
void AdaptiveRun::accept(double t1, const StateVector& x1, const Evaluation& e1,
                         const StateVector& d1) {
    IntegratorStats& st = result_.stats;
    const double h = t1 - t_;
    ++st.accepted_steps;
    ++result_.steps;
    st.smallest_step = st.accepted_steps == 1 ? h : std::min(st.smallest_step, h);
    st.largest_step = std::max(st.largest_step, h);
    for (double tp = prints_.next(); tp < t1 - prints_.tolerance(); tp = prints_.next()) {
        const StateVector xp = stepper_.state_at(tp);
        Evaluation ep{};
        eval(tp, xp, ep, st.print_evaluations);
        diag_.check(tp, ep);
        update_peak(tp, ep.tether.tension);
        result_.blocks.push_back(build_print_record(m_, tp, unpack(xp), ep));
        prints_.advance();
    }
    for (const auto& [ts, ev] : flagged_) diag_.check(ts, ev);
    const bool same_piece =
        !riser_slack(e_) && !riser_slack(e1) && e_.tether.configuration == e1.tether.configuration;
    if (!same_piece) samples_.clear();
    if (samples_.empty()) samples_.push_back({t_, e_.tether.tension, {}});
    t_ = t1;
    x_ = x1;
    e_ = e1;
    dxdt_ = d1;
    if (same_piece && set_.locate_peak_tension) {
        samples_.push_back({t_, e_.tether.tension, stepper_.segment()});
        if (samples_.size() > 3) samples_.erase(samples_.begin());
        refine_peak();
    }
    observe_state();
}

void AdaptiveRun::run() {
    IntegratorStats& st = result_.stats;
    st.method = IntegrationMethod::dopri5;
    result_.geometry = initial_geometry_report(m_);
    t_ = rc_.start_time;
    x_ = pack(initial_state(m_));
    if (rcs_active_) {
        rcs_ = update_reaction_control({}, x_[8], t_, rcs_params_, false);
        if (auto ev = reaction_control_event(t_, {}, rcs_, rcs_params_, true))
            result_.events.push_back(*ev);
    }
    eval(t_, x_, e_, st.step_evaluations);
    diag_.check(t_, e_);
    dxdt_ = derivative(unpack(x_), e_.acceleration);
    observe_state();
    print_due();
    if (const char* f = fault_of(e_)) {
        fail(t_, e_.singular ? "singular-matrix" : "non-finite", f);
    } else if (x_[1] < rc_.end_altitude || t_ >= rc_.end_time) {
        finish(x_[1] < rc_.end_altitude ? EndReason::end_altitude : EndReason::end_time);
    }
    while (next_stop_index_ < stops_.size() && stops_[next_stop_index_].time <= t_)
        ++next_stop_index_;

    // The first step: Hairer's estimate (one evaluation).
    const double max_step = set_.max_step > 0. ? set_.max_step : HUGE_VAL;
    if (set_.initial_step > 0.) {
        h_ = std::min(set_.initial_step, max_step);
    } else if (!ended_) {
        const StateVector f0 = dxdt_;
        const double d0 = stepper_.norm(x_, x_, x_), d1 = stepper_.norm(f0, x_, x_);
        double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
        h0 = std::min(h0, max_step);
        StateVector x1{};
        for (std::size_t i = 0; i < x1.size(); ++i) x1[i] = x_[i] + h0 * f0[i];
        Evaluation e1{};
        eval(t_ + h0, x1, e1, st.step_evaluations);
        const StateVector f1 = derivative(unpack(x1), e1.acceleration);
        StateVector df{};
        for (std::size_t i = 0; i < df.size(); ++i) df[i] = f1[i] - f0[i];
        const double d2 = stepper_.norm(df, x_, x_) / h0;
        const double dm = std::max(d1, d2);
        const double h1 = !std::isfinite(dm) ? 1e-6
                          : dm <= 1e-15      ? std::max(1e-6, h0 * 1e-3)
                                             : std::pow(0.01 / dm, 0.2);
        h_ = std::min({100. * h0, h1, max_step});
    }

    auto system = [&](const StateVector& xv, StateVector& dxdt, double ts) {
        eval(ts, xv, stage_, st.step_evaluations);
        if (!stage_fault_) stage_fault_ = fault_of(stage_);
        if (stage_.out_of_range || !stage_.tether.converged) flagged_.emplace_back(ts, stage_);
        dxdt = derivative(unpack(xv), stage_.acceleration);
    };

    const double tol = set_.event_time_tolerance;
    StateVector x1{}, d1{};
    while (!ended_) {
        if (st.accepted_steps + st.rejected_steps >= set_.max_steps) {
            fail(t_, "too-many-steps",
                 "more than " + std::to_string(set_.max_steps) + " steps; tolerances too tight?");
            break;
        }
        const double stop = next_stop();
        double h = std::min(h_, max_step);
        bool landing = false;
        if (t_ + 1.01 * h >= stop) {
            h = stop - t_;
            landing = true;
        }
        if (!(h >= set_.min_step) && !(landing && h > 0.)) {
            fail(t_, "step-size-underflow",
                 "the step size fell below " + fmt(set_.min_step) + " s" +
                     (stage_fault_ ? std::string(" (") + stage_fault_ + ")" : std::string()));
            break;
        }
        flagged_.clear();
        stage_fault_ = nullptr;
        const double err = stepper_.try_step(system, x_, dxdt_, t_, h, x1, d1);
        if (stage_fault_ || !(err <= 1.)) {
            ++st.rejected_steps;
            h_ = stepper_.after_reject(h, stage_fault_ ? HUGE_VAL : err);
            continue;
        }
        const double t1 = landing ? stop : t_ + h;
        const Evaluation e1 = stage_;
        // Events inside the step?
        const Detection d = detect(t_, x_, e_, t1, x1, e1);
        const bool tether_event = d.what == Found::riser || d.what == Found::bridle;
        if (d.what != Found::none && t1 - d.before > tol &&
            (!target_.active || target_.attempts < kMaxAttempts)) {
            // Step again, to end where the event is: just before it for the
            // riser and the bridle (the right-hand side picks the side from
            // the state, so every stage stays on this side), at its first
            // time on the far side for the switches the run makes itself
            // (reaction control, the ground).
            const int attempts = target_.active ? target_.attempts + 1 : 1;
            if (tether_event && d.before - t_ <= tol) {
                target_ = {};
                hop(d.after);
            } else {
                target_ = {true, d.what, tether_event ? d.before : d.after, d.after, attempts};
            }
            h_ = h;  // the step was accurate; it only went too far
            continue;
        }
        h_ = stepper_.after_accept(h, err);
        const bool on_target = landing && target_.active && stop == target_.time;
        const Target reached = target_;
        if (on_target || d.what != Found::none) target_ = {};
        const Evaluation e0 = e_;
        accept(t1, x1, e1, d1);
        const Found what = d.what != Found::none ? d.what : on_target ? reached.what : Found::none;
        if (what == Found::riser || what == Found::bridle) {
            if (d.what != Found::none) {
                // The step ends at the event (within tolerance), or gave up
                // stepping to it: this evaluation is already on the far side.
                if (record_tether_events(e0, e_, std::min(t_, d.after))) stepper_.restart();
            } else {
                hop(reached.after);
            }
        } else if (what == Found::altitude) {
            finish(EndReason::end_altitude);
            break;
        } else if (what != Found::none) {
            apply_state_event(what);
        }
        // Known stops reached.
        while (next_stop_index_ < stops_.size() && stops_[next_stop_index_].time <= t_) {
            const Stop& s = stops_[next_stop_index_++];
            result_.events.push_back({s.time, s.kind, s.description, true});
        }
        if (rcs_active_ && rcs_.phase == Phase::ramp &&
            t_ >= rcs_.held_until + rcs_params_.valve_close_time) {
            const ReactionControlState before = rcs_;
            rcs_.phase = Phase::off;
            rcs_.torque = 0.;
            if (auto ev = reaction_control_event(t_, before, rcs_, rcs_params_, true))
                result_.events.push_back(*ev);
            restart();
        }
        print_due();
        if (t_ >= rc_.end_time) {
            finish(EndReason::end_time);
        } else if (x_[1] < rc_.end_altitude) {
            finish(EndReason::end_altitude);
        }
    }
    diag_.finish();
    st.events = static_cast<long>(result_.events.size());
    st.evaluations =
        st.step_evaluations + st.event_evaluations + st.peak_evaluations + st.print_evaluations;
    result_.rhs_evaluations = st.evaluations;
}

}  // namespace

RunResult run_case(const Model& m, int run_number, const StepObserver* observer) {
    return run_case(m, run_number, IntegratorSettings::rk4(), observer);
}

RunResult run_case(const Model& m, int run_number, const IntegratorSettings& settings,
                   const StepObserver* observer) {
    if (auto problem = integrator_problem(settings, m.options))
        throw std::invalid_argument(*problem);
    const auto start = std::chrono::steady_clock::now();
    RunResult result;
    if (settings.method == IntegrationMethod::rk4) {
        result = run_fixed_step(m, run_number, settings, observer);
    } else {
        result.run_number = run_number;
        AdaptiveRun run(m, settings, observer, result);
        run.run();
    }
    result.stats.wall_time =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

}  // namespace paraload
