#include "paraload/run/run_control.hpp"

#include <array>
#include <cmath>
#include <sstream>
#include <utility>

#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>

#include "paraload/dynamics/initial_state.hpp"
#include "paraload/integrate/legacy_rk4_1973.hpp"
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
            add(Diagnostic::Severity::warning, last_time_, "bridle-not-converged-count",
                "bridle iteration did not converge at " + std::to_string(not_converged_) +
                    " calls in all (the first " + std::to_string(kDetailed) + " listed)");
        }
    }

    long not_converged() const { return not_converged_; }

  private:
    static constexpr long kDetailed = 20;
    void add(Diagnostic::Severity s, double t, const char* code, std::string message) {
        last_time_ = t;
        result_.diagnostics.push_back(
            {s, t, static_cast<int>(result_.blocks.size()), code, std::move(message)});
    }
    RunResult& result_;
    const Model& model_;
    unsigned reported_ranges_ = 0;
    long not_converged_ = 0;
    double last_time_ = 0;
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

  private:
    const Model& m_;
    bool listing_;
    CallMemory memory_;
    ReactionControlState rcs_{};
    Evaluation scratch_{};
    boost::numeric::odeint::runge_kutta4<StateVector> stepper_;
    long evaluations_ = 0;
};

}  // namespace

RunResult run_case(const Model& m, int run_number, const StepObserver* observer) {
    RunResult result;
    result.run_number = run_number;
    result.geometry = initial_geometry_report(m);
    Diagnostics diag(result, m);
    Sequence seq(m);

    const RunControl& rc = m.input.run;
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
            observe(t, true);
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
        } else if (t > rc.step_switch_time) {
            every = rc.print_every2;
        }
    }
    if (faulted) {
        result.end_reason = EndReason::numerical_failure;
        result.final_block = -1;
        std::ostringstream o;
        o << "numerical failure at T = " << fault_time << " s: " << fault
          << "; last finite state, at T = " << last_good_time << " s: " << format_state(last_good)
          << ". The run stops here; a smaller step (DT1, DT2) may help.";
        diag.fatal(fault_time, fault_code, o.str());
    }
    diag.finish();
    result.rhs_evaluations = seq.evaluations();
    return result;
}

}  // namespace paraload
