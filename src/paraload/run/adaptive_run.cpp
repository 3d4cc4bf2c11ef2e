#include "paraload/run/adaptive_run.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

#include <boost/math/tools/minima.hpp>

#include "paraload/dynamics/initial_state.hpp"
#include "paraload/integrate/dopri5_stepper.hpp"
#include "paraload/integrate/event_location.hpp"
#include "paraload/integrate/ros34pw2_stepper.hpp"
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

// The run with either adaptive stepper (Dopri5Stepper, Ros34pw2Stepper):
// both give try_step, state_at, segment, keep_step/previous_segment,
// after_accept/after_reject/restart, norm and kOrder; the rest of the run is
// the same code.
template <typename Stepper>
class AdaptiveRun {
  public:
    AdaptiveRun(const Model& m, const IntegratorSettings& s, const RunOutputs& outputs,
                RunResult& result)
        : m_(m),
          set_(s),
          result_(result),
          sink_(m, result, outputs),
          diag_(result, m),
          rc_(m.input.run),
          rcs_params_(m.input.reaction_control),
          stepper_(make_stepper(s)),
          prints_(m.input.run),
          stops_(known_stops(m)),
          opening_(m) {
        rcs_active_ = m.options.reaction_control && rcs_params_.max_torque != 0.;
    }

    AdaptiveRun(const AdaptiveRun&) = delete;
    AdaptiveRun& operator=(const AdaptiveRun&) = delete;

    void run();

  private:
    static Stepper make_stepper(const IntegratorSettings& s) {
        if constexpr (std::is_same_v<Stepper, Ros34pw2Stepper>)
            return Stepper(s.rtol, s.atol, s.jacobian_age);
        else
            return Stepper(s.rtol, s.atol);
    }

    // A printed row, to the recorders (and the kept blocks).
    void add_block(double t, const StateVector& x, const Evaluation& e, bool final = false) {
        sink_.row(t, unpack(x), e, final);
    }

    // One evaluation of the right-hand side with the current phase.
    void eval(double t, const StateVector& x, Evaluation& e, long& counter) {
        ++counter;
        evaluate(m_, t, unpack(x), rcs_, e, opening_.state());
    }
    static const char* fault_of(const Evaluation& e) {
        if (e.singular) return "the forebody's mass matrix is singular";
        return first_non_finite(e);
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
        bridle,
        opening  // a state trigger of the opening (Detection::event)
    };
    struct Detection {
        Found what = Found::none;
        double before = 0, after = 0;
        int event = -1;  // Found::opening: the armed event's index
    };

    Detection detect(double t0, const StateVector& x0, const Evaluation& e0, double t1,
                     const StateVector& x1, const Evaluation& e1);
    void consider(Detection& best, Found what, const SignChange& c) {
        if (best.what == Found::none || c.before < best.before)
            best = {what, c.before, c.after, -1};
    }

    void accept(double t1, const StateVector& x1, const Evaluation& e1, const StateVector& d1);
    void observe_state();
    void print_due();
    bool record_tether_events(const TetherMode& from, const TetherMode& to, double t);
    void hop(double after);
    bool end_at_near_side(const Detection& d);
    static constexpr int kMaxAttempts = 8;
    void refine_peak();
    void update_peak(double t, double tension) {
        if (tension > result_.peak_tension) {
            result_.peak_tension = tension;
            result_.peak_tension_time = t;
        }
    }
    // Applies a state event found at the current time.
    void apply_state_event(Found what, int event);
    void switch_reaction_control(ReactionControlSwitch w);
    // Whether `w` would take back, at the instant it was made, the switch
    // made at the current time: the state then lies within the location's
    // rounding of the threshold on either side, and switching back at once
    // would chatter without advancing. Such a switch is watched again after
    // a dwell of kDwellTolerances event tolerances.
    bool switches_back(ReactionControlSwitch w) const {
        return switched_at_ == t_ &&
               reaction_control_after(rcs_, w, x_[8], t_, rcs_params_).phase == left_phase_;
    }
    static constexpr double kDwellTolerances = 1000;
    double switched_at_ = -HUGE_VAL;
    ReactionControlState::Phase left_phase_ = ReactionControlState::Phase::off;
    bool dwell_needed_ = false;
    static Found found_of(ReactionControlSwitch w) {
        switch (w) {
            case ReactionControlSwitch::on:
                return Found::rcs_on;
            case ReactionControlSwitch::ramp:
                return Found::rcs_ramp;
            case ReactionControlSwitch::full_again:
                return Found::rcs_full_again;
            case ReactionControlSwitch::reverse:
                return Found::rcs_reverse;
        }
        return Found::none;
    }
    static ReactionControlSwitch switch_of(Found f) {
        return f == Found::rcs_on           ? ReactionControlSwitch::on
               : f == Found::rcs_ramp       ? ReactionControlSwitch::ramp
               : f == Found::rcs_full_again ? ReactionControlSwitch::full_again
                                            : ReactionControlSwitch::reverse;
    }
    void restart();
    double next_stop() const;
    bool past_ground(const StateVector& x) const { return end_altitude_switching(rc_, x[1]) > 0; }
    long evaluations_so_far() const {
        const IntegratorStats& st = result_.stats;
        return st.step_evaluations + st.event_evaluations + st.peak_evaluations +
               st.print_evaluations + st.jacobian_evaluations;
    }
    void finish(EndReason why);
    void fail(double t, const char* code, const std::string& what);

    const Model& m_;
    const IntegratorSettings& set_;
    RunResult& result_;
    RowSink sink_;
    RunDiagnostics diag_;
    const RunControl& rc_;
    const ReactionControl& rcs_params_;
    Stepper stepper_;
    PrintSchedule prints_;
    std::vector<Stop> stops_;
    std::size_t next_stop_index_ = 0;
    bool rcs_active_ = false;
    ReactionControlState rcs_{};
    OpeningEvents opening_;

    // The current, accepted state.
    double t_ = 0;
    StateVector x_{}, dxdt_{};
    // The current evaluation and the buffer the step's stages go to,
    // swapped when a step is accepted: its last stage is the evaluation at
    // its end, which becomes the current one without a copy.
    std::array<Evaluation, 2> evaluations_{};
    Evaluation* current_ = &evaluations_[0];
    Evaluation* stage_ = &evaluations_[1];
    Evaluation& e() { return *current_; }
    const Evaluation& e() const { return *current_; }
    double h_ = 0;
    bool ended_ = false;
    // Stage evaluations of the step being tried that need reporting.
    std::vector<std::pair<double, Evaluation>> flagged_;
    const char* stage_fault_ = nullptr;
    // The last three accepted states with no event between them, for the
    // peak; the steps that ended at the last two are the stepper's current
    // and previous segments.
    struct PeakSample {
        double t;
        double tension;
    };
    std::array<PeakSample, 3> samples_{};
    std::size_t sample_count_ = 0;
    void add_sample(double t, double tension) {
        if (sample_count_ == samples_.size()) {
            samples_[0] = samples_[1];
            samples_[1] = samples_[2];
            --sample_count_;
        }
        samples_[sample_count_++] = {t, tension};
    }
    // A located event the next step ends at.
    struct Target {
        bool active = false;
        Found what = Found::none;
        double time = 0;   // where the step ends (before the event for riser and bridle)
        double after = 0;  // the first time on the other side
        int attempts = 0;
        int event = -1;  // Found::opening: the armed event's index
    } target_;
};

template <typename Stepper>
double AdaptiveRun<Stepper>::next_stop() const {
    double stop = rc_.end_time;
    if (next_stop_index_ < stops_.size()) stop = std::min(stop, stops_[next_stop_index_].time);
    if (rcs_active_) stop = std::min(stop, reaction_control_off_time(rcs_, rcs_params_));
    if (target_.active) stop = std::min(stop, target_.time);
    // Without an opening there are no opening events (the calls skipped
    // here and below make a State for nothing).
    if (opening_.active()) stop = std::min(stop, opening_.next_time());
    return stop;
}

template <typename Stepper>
auto AdaptiveRun<Stepper>::detect(double t0, const StateVector& x0, const Evaluation& e0, double t1,
                                  const StateVector& x1, const Evaluation& e1) -> Detection {
    Detection best;
    const double tol = set_.event_time_tolerance;
    IntegratorStats& st = result_.stats;
    // g < 0 before the event, >= 0 on the triggered side. A step that starts
    // on the triggered side (a step ended at a located switch lies within
    // the event tolerance of it, on either side) and stays there has the
    // switch at its start (before = after = t0); one that starts there and
    // leaves had only the location's rounding, and the state is past the
    // threshold by itself.
    auto state_fn = [&](auto&& g, Found what, bool triggered_before, bool triggered_after) {
        if (!triggered_after) return;
        if (triggered_before) {
            consider(best, what, {t0, t0, 0});
            return;
        }
        const double ga = std::min(g(x0), -1e-300);
        const double gb = g(x1);
        consider(best, what,
                 locate_sign_change([&](double t) { return g(stepper_.state_at(t)); }, t0, t1, ga,
                                    gb, tol));
    };
    // Z = HHH
    {
        auto g = [&](const StateVector& x) { return end_altitude_switching(rc_, x[1]); };
        state_fn(g, Found::altitude, g(x0) > 0, g(x1) > 0);
    }
    if (rcs_active_) {
        // The reaction control's switches of its phase (control/reaction_control.hpp).
        const ReactionControlSwitches sw = reaction_control_switches(rcs_);
        for (int i = 0; i < sw.count; ++i) {
            const ReactionControlSwitch w = sw.list[i];
            auto g = [&](const StateVector& x) {
                return reaction_control_switching(rcs_, w, x[8], rcs_params_);
            };
            const bool due_before = reaction_control_due(rcs_, w, x0[8], rcs_params_);
            const bool due_after = reaction_control_due(rcs_, w, x1[8], rcs_params_);
            if (switches_back(w)) {
                // Within the location's rounding of the switch just made:
                // not taken back at the same instant (dwell()).
                if (due_before || !due_after) {
                    if (due_before && due_after) dwell_needed_ = true;
                    continue;
                }
                Detection located;
                std::swap(best, located);
                state_fn(g, found_of(w), false, true);
                std::swap(best, located);
                if (located.before - t0 <= tol) {
                    dwell_needed_ = true;
                    continue;
                }
                consider(best, located.what, {located.before, located.after, 0});
                continue;
            }
            state_fn(g, found_of(w), due_before, due_after);
        }
    }
    // The riser and the bridle: from evaluations on the dense output (the
    // probe made only when one is needed).
    std::optional<Evaluation> probe;
    auto probe_at = [&](double t) -> const Evaluation& {
        if (!probe) probe.emplace();
        eval(t, stepper_.state_at(t), *probe, st.event_evaluations);
        diag_.check(t, *probe);
        return *probe;
    };
    // The opening's state triggers (a disreef by altitude, q or load): they
    // fire on a rise through zero from below within the step.
    for (const int i : opening_.active() ? opening_.state_triggers() : std::vector<int>{}) {
        const double ga = opening_.switching(i, t0, unpack(x0), e0);
        const double gb = opening_.switching(i, t1, unpack(x1), e1);
        if (!(ga < 0. && gb >= 0.)) continue;
        auto g = [&](double t) {
            const StateVector x = stepper_.state_at(t);
            const Evaluation& e = probe_at(t);
            return fault_of(e) ? -1e-300 : opening_.switching(i, t, unpack(x), e);
        };
        const SignChange c = locate_sign_change(g, t0, t1, ga, gb, tol);
        if (best.what == Found::none || c.before < best.before)
            best = {Found::opening, c.before, c.after, i};
    }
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
        auto g = [&](double t) {
            const Evaluation& e = probe_at(t);
            return fault_of(e) ? 1e-300 : bridle_switching(e, from, to);
        };
        consider(best, Found::bridle,
                 locate_sign_change(g, t0, t1, bridle_switching(e0, from, to),
                                    bridle_switching(e1, from, to), tol));
    }
    return best;
}

template <typename Stepper>
void AdaptiveRun<Stepper>::observe_state() {
    update_peak(t_, e().tether.tension);
    sink_.step(t_, unpack(x_), e());
}

// Rows due at the current time (within the schedule's rounding), from the
// current evaluation; rows inside a step are written by accept().
template <typename Stepper>
void AdaptiveRun<Stepper>::print_due() {
    while (prints_.next() <= t_ + prints_.tolerance()) {
        add_block(t_, x_, e());
        prints_.advance();
    }
}

// A maximum of the tension that may beat the peak: when the tension at the
// last three accepted states (no event between them) peaks at the middle
// one, the maximum lies within the two steps around it; Brent's method on
// their stored dense output finds it, if a parabola through the three
// says it may exceed the peak so far.
template <typename Stepper>
void AdaptiveRun<Stepper>::refine_peak() {
    if (!set_.locate_peak_tension || sample_count_ < 3) return;
    const PeakSample& a = samples_[0];
    const PeakSample& b = samples_[1];
    const PeakSample& c = samples_[2];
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
    // The steps that ended at b and at c, kept in that order (accept()).
    const typename Stepper::Segment to_b = stepper_.previous_segment();
    const typename Stepper::Segment to_c = stepper_.segment();
    Evaluation probe{};
    auto negative_tension = [&](double t) {
        const StateVector x = t <= b.t ? to_b.at(t) : to_c.at(t);
        eval(t, x, probe, st.peak_evaluations);
        diag_.check(t, probe);
        return fault_of(probe) ? 0. : -probe.tether.tension;
    };
    std::uintmax_t iterations = 60;
    const auto r =
        boost::math::tools::brent_find_minima(negative_tension, a.t, c.t, 26, iterations);
    update_peak(r.first, -r.second);
}

template <typename Stepper>
void AdaptiveRun<Stepper>::restart() {
    sample_count_ = 0;
    eval(t_, x_, e(), result_.stats.step_evaluations);
    diag_.check(t_, e());
    dxdt_ = derivative(unpack(x_), e().acceleration);
    stepper_.restart();
}

template <typename Stepper>
void AdaptiveRun<Stepper>::apply_state_event(Found what, int event) {
    if (what == Found::opening) {
        opening_.fire(event, t_, unpack(x_), e(), result_.events, true);
        restart();
        return;
    }
    switch_reaction_control(switch_of(what));
}

template <typename Stepper>
void AdaptiveRun<Stepper>::switch_reaction_control(ReactionControlSwitch w) {
    const ReactionControlState before = rcs_;
    rcs_ = reaction_control_after(rcs_, w, x_[8], t_, rcs_params_);
    switched_at_ = t_;
    left_phase_ = before.phase;
    if (auto ev = reaction_control_event(t_, before, rcs_, rcs_params_, true))
        result_.events.push_back(*ev);
    restart();
}

// The riser and bridle events between two tether modes, at time t.
template <typename Stepper>
bool AdaptiveRun<Stepper>::record_tether_events(const TetherMode& from, const TetherMode& to,
                                                double t) {
    return tether_events(from, to, t, true, result_.events);
}

// From the accepted state just before a located riser or bridle event,
// across the bracket (at most the event tolerance) with an Euler step to
// its first time on the far side; the integration restarts there.
template <typename Stepper>
void AdaptiveRun<Stepper>::hop(double after) {
    const TetherMode before = tether_mode(e());
    if (after > t_) {
        StateVector xb = x_;
        for (std::size_t i = 0; i < xb.size(); ++i) xb[i] += (after - t_) * dxdt_[i];
        Evaluation eb{};
        eval(after, xb, eb, result_.stats.event_evaluations);
        diag_.check(after, eb);
        if (fault_of(eb)) return;
        t_ = after;
        x_ = xb;
        e() = eb;
        dxdt_ = derivative(unpack(x_), e().acceleration);
        observe_state();
    }
    sample_count_ = 0;
    if (record_tether_events(before, tether_mode(e()), t_)) stepper_.restart();
}

// A step whose end is already across a riser or bridle event located
// within the event tolerance of that end (a step to just before the event
// can land there: its end and the dense output the root was located on
// differ by the integrator's error): the step is accepted at the bracket's
// near side, on the same dense output, and hops across from there, so that
// the observer sees the two sides within the tolerance whatever the
// roundings. False (nothing done) when the near side is the step's start
// or its state is not on the near side after all.
template <typename Stepper>
bool AdaptiveRun<Stepper>::end_at_near_side(const Detection& d) {
    if (!(d.before > t_)) return false;
    const StateVector xb = stepper_.state_at(d.before);
    Evaluation eb{};
    eval(d.before, xb, eb, result_.stats.event_evaluations);
    if (fault_of(eb) || riser_slack(eb) != riser_slack(e()) ||
        eb.tether.configuration != e().tether.configuration)
        return false;
    accept(d.before, xb, eb, derivative(unpack(xb), eb.acceleration));
    hop(d.after);
    return true;
}

template <typename Stepper>
void AdaptiveRun<Stepper>::fail(double t, const char* code, const std::string& what) {
    std::ostringstream o;
    o << "numerical failure at T = " << t << " s: " << what
      << "; last accepted state, at T = " << t_ << " s: " << format_state(unpack(x_))
      << ". The run stops here.";
    diag_.fatal(t, code, o.str());
    result_.end_reason = EndReason::numerical_failure;
    result_.final_block = -1;
    ended_ = true;
}

template <typename Stepper>
void AdaptiveRun<Stepper>::finish(EndReason why) {
    print_due();
    result_.end_reason = why;
    result_.events.push_back(end_event(why, t_, rc_, true));
    add_block(t_, x_, e(), true);
    ended_ = true;
}

// Makes (t1, x1) the current state after an accepted step: the rows inside
// the step from its dense output, the warnings its stages raised, the peak.
template <typename Stepper>
void AdaptiveRun<Stepper>::accept(double t1, const StateVector& x1, const Evaluation& e1,
                                  const StateVector& d1) {
    IntegratorStats& st = result_.stats;
    const double h = t1 - t_;
    ++st.accepted_steps;
    ++result_.steps;
    st.smallest_step = st.accepted_steps == 1 ? h : std::min(st.smallest_step, h);
    st.largest_step = std::max(st.largest_step, h);
    // The rows inside the step. They do not feed the peak tension (located
    // on the dense output), so that a run's summary is the same whatever
    // it records.
    for (double tp = prints_.next(); tp < t1 - prints_.tolerance(); tp = prints_.next()) {
        if (sink_.wants_rows()) {
            const StateVector xp = stepper_.state_at(tp);
            Evaluation ep{};
            eval(tp, xp, ep, st.print_evaluations);
            diag_.check(tp, ep);
            add_block(tp, xp, ep);
        } else {
            sink_.skip_row();
        }
        prints_.advance();
    }
    // The chosen times inside the step, on its dense output.
    sink_.sample_inside(t1, [&](double ts) {
        const StateVector xs = stepper_.state_at(ts);
        Evaluation es{};
        eval(ts, xs, es, st.print_evaluations);
        diag_.check(ts, es);
        return std::pair<State, Evaluation>{unpack(xs), es};
    });
    for (const auto& [ts, ev] : flagged_) diag_.check(ts, ev);
    const bool same_piece = !riser_slack(e()) && !riser_slack(e1) &&
                            e().tether.configuration == e1.tether.configuration;
    if (!same_piece) sample_count_ = 0;
    if (sample_count_ == 0) add_sample(t_, e().tether.tension);
    stepper_.keep_step();
    t_ = t1;
    x_ = x1;
    if (&e1 == stage_)
        std::swap(current_, stage_);  // the step's last stage is the new current one
    else
        e() = e1;
    dxdt_ = d1;
    if (same_piece && set_.locate_peak_tension) {
        add_sample(t_, e().tether.tension);
        refine_peak();
    }
    observe_state();
}

template <typename Stepper>
void AdaptiveRun<Stepper>::run() {
    IntegratorStats& st = result_.stats;
    st.method = std::is_same_v<Stepper, Ros34pw2Stepper> ? IntegrationMethod::ros34pw2
                                                         : IntegrationMethod::dopri5;
    result_.geometry = initial_geometry_report(m_);
    sink_.begin();
    t_ = rc_.start_time;
    x_ = pack(initial_state(m_));
    opening_.start(t_, unpack(x_), result_.events, true);
    if (rcs_active_) {
        rcs_ = update_reaction_control({}, x_[8], t_, rcs_params_, false);
        if (auto ev = reaction_control_event(t_, {}, rcs_, rcs_params_, true))
            result_.events.push_back(*ev);
    }
    eval(t_, x_, e(), st.step_evaluations);
    diag_.check(t_, e());
    dxdt_ = derivative(unpack(x_), e().acceleration);
    observe_state();
    print_due();
    if (const char* f = fault_of(e())) {
        fail(t_, e().singular ? "singular-matrix" : "non-finite", f);
    } else if (past_ground(x_) || t_ >= rc_.end_time) {
        finish(past_ground(x_) ? EndReason::end_altitude : EndReason::end_time);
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
                                             : std::pow(0.01 / dm, 1. / Stepper::kOrder);
        h_ = std::min({100. * h0, h1, max_step});
    }

    // The stages (warnings and faults reported with the step) and, for
    // ros34pw2, the Jacobian's differenced evaluations (counted apart; the
    // perturbed states are not the solution's, so only their faults count).
    struct StageSystem {
        AdaptiveRun& run;
        void operator()(const StateVector& xv, StateVector& dxdt, double ts) {
            Evaluation& e = *run.stage_;
            run.eval(ts, xv, e, run.result_.stats.step_evaluations);
            if (!run.stage_fault_) run.stage_fault_ = fault_of(e);
            if (e.out_of_range || !e.tether.converged) run.flagged_.emplace_back(ts, e);
            dxdt = derivative(unpack(xv), e.acceleration);
        }
        void differenced(const StateVector& xv, StateVector& dxdt, double ts) {
            Evaluation e{};
            run.eval(ts, xv, e, run.result_.stats.jacobian_evaluations);
            if (!run.stage_fault_) run.stage_fault_ = fault_of(e);
            dxdt = derivative(unpack(xv), e.acceleration);
        }
    } system{*this};

    const double tol = set_.event_time_tolerance;
    StateVector x1{}, d1{};
    const long budget = evaluation_budget(set_);
    while (!ended_) {
        if (stop_requested(set_)) {
            result_.end_reason = EndReason::interrupted;
            result_.diagnostics.push_back({Diagnostic::Severity::warning, t_, result_.rows,
                                           "interrupted",
                                           "the run was stopped by request at T = " + fmt(t_) +
                                               " s; what was computed up to there is kept"});
            break;
        }
        if (evaluations_so_far() >= budget) {
            fail(t_, "evaluation-budget", budget_message(budget));
            break;
        }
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
        // The evaluation at the step's end, until accept() makes it the current one.
        const Evaluation& e1 = *stage_;
        // Events inside the step?
        dwell_needed_ = false;
        const Detection d = detect(t_, x_, e(), t1, x1, e1);
        const double dwell_end = t_ + kDwellTolerances * tol;
        if (dwell_needed_ && t1 > dwell_end && (d.what == Found::none || d.before > dwell_end)) {
            target_ = {true, Found::none, dwell_end, dwell_end, 1, -1};
            h_ = h;
            continue;
        }
        const bool tether_event = d.what == Found::riser || d.what == Found::bridle;
        if (d.what == Found::altitude && d.after == t_) {
            finish(EndReason::end_altitude);
            break;
        }
        if (d.what != Found::none && !tether_event && d.what != Found::altitude &&
            d.before - t_ <= tol) {
            // A switch due at the step's start, or within the event tolerance
            // of it: made there (a step to it would be too short for the
            // step-size control), and the step tried again.
            target_ = {};
            h_ = h;
            apply_state_event(d.what, d.event);
            continue;
        }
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
                target_ = {true,    d.what,   tether_event ? d.before : d.after,
                           d.after, attempts, d.event};
            }
            h_ = h;  // the step was accurate; it only went too far
            continue;
        }
        h_ = stepper_.after_accept(h, err);
        const bool on_target = landing && target_.active && stop == target_.time;
        const Target reached = target_;
        if (on_target || d.what != Found::none) target_ = {};
        if (tether_event && end_at_near_side(d)) continue;
        const TetherMode mode0 = tether_mode(e());
        accept(t1, x1, e1, d1);
        if (beyond_bounds(x_, e())) {
            if (const std::string bound = out_of_bounds(unpack(x_), e()); !bound.empty()) {
                fail(t_, "state-out-of-bounds", out_of_bounds_message(bound));
                break;
            }
        }
        const Found what = d.what != Found::none ? d.what : on_target ? reached.what : Found::none;
        if (what == Found::riser || what == Found::bridle) {
            if (d.what != Found::none) {
                // The step ends at the event (within tolerance), or gave up
                // stepping to it: this evaluation is already on the far side.
                if (record_tether_events(mode0, tether_mode(e()), std::min(t_, d.after)))
                    stepper_.restart();
            } else {
                hop(reached.after);
            }
        } else if (what == Found::altitude) {
            finish(EndReason::end_altitude);
            break;
        } else if (what != Found::none) {
            apply_state_event(what, d.what != Found::none ? d.event : reached.event);
        }
        // The opening's time events reached (cutters, the drag area's corners).
        if (opening_.active() &&
            opening_.apply_due(t_, unpack(x_), e(), false, result_.events, true))
            restart();
        // A released decelerator ends the run (a sequence's next phase
        // starts from here).
        if (opening_.released()) {
            finish(EndReason::released);
            break;
        }
        // Known stops reached.
        while (next_stop_index_ < stops_.size() && stops_[next_stop_index_].time <= t_) {
            const Stop& s = stops_[next_stop_index_++];
            result_.events.push_back({s.time, s.kind, s.description, true});
        }
        if (rcs_active_ && t_ >= reaction_control_off_time(rcs_, rcs_params_)) {
            const ReactionControlState before = rcs_;
            rcs_ = reaction_control_switched_off(rcs_);
            if (auto ev = reaction_control_event(t_, before, rcs_, rcs_params_, true))
                result_.events.push_back(*ev);
            restart();
        }
        print_due();
        if (t_ >= rc_.end_time) {
            finish(EndReason::end_time);
        } else if (past_ground(x_)) {
            finish(EndReason::end_altitude);
        }
    }
    diag_.finish();
    st.events = static_cast<long>(result_.events.size());
    st.evaluations = st.step_evaluations + st.event_evaluations + st.peak_evaluations +
                     st.print_evaluations + st.jacobian_evaluations;
    result_.rhs_evaluations = st.evaluations;
}

}  // namespace

void run_adaptive(const Model& m, const IntegratorSettings& settings, const RunOutputs& outputs,
                  RunResult& result) {
    if (settings.method == IntegrationMethod::ros34pw2) {
        AdaptiveRun<Ros34pw2Stepper> run(m, settings, outputs, result);
        run.run();
    } else {
        AdaptiveRun<Dopri5Stepper> run(m, settings, outputs, result);
        run.run();
    }
}

}  // namespace paraload::run_internal
