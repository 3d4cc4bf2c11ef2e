// The adaptive integrator (dopri5 with located events) on the sample deck
// under the manual's equations, and on variants of it:
//  - orders, on the smooth start of the sample (the first 0.5 s: no slack
//    riser or bridle leg, no table corner): fixed-step RK4 (4),
//    Dormand-Prince at fixed steps (5), and under error control the error
//    against the tolerance and the work;
//  - events: times located against a fine RK4 bisection reference (a bridle
//    leg going slack, the riser going slack and taut), the reaction
//    control's switches, table corners, printed rows at exact times, the
//    run ending exactly at TTT and at Z = HHH;
//  - a stiff riser that fixed-step RK4 at the deck's DT cannot run (it
//    stops, naming the instability) and dopri5 runs, against RK4 at a tiny DT.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <string>

#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>

#include "adaptive_run_cases.hpp"
#include "paraload/dynamics/initial_state.hpp"
#include "paraload/dynamics/model.hpp"
#include "paraload/integrate/state_vector.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/run/run_control.hpp"

namespace paraload::test {
namespace {

// The sample with the forebody pitching at 60 deg/s at the start: bridle
// leg LH2 goes slack at T = 0.028 s.
Case pitching_case() {
    Case c = sample_deck_case();
    c.initial.pitch_rate = 60. * std::numbers::pi / 180.;
    c.run.end_time = 0.5;
    return c;
}

// The pure right-hand side with the reaction control off (the sample's
// TOR = 0), for references integrated outside run_case.
void pure_rhs(const Model& m, const StateVector& x, StateVector& dxdt, double t, Evaluation& e) {
    evaluate(m, t, unpack(x), ReactionControlState{}, e);
    dxdt = derivative(unpack(x), e.acceleration);
}

// The first time after the start at which indicator(evaluation) changes,
// from classical RK4 at step dt and then a bisection on the size of one
// RK4 step from the last state before the change (to 1e-14 s).
double rk4_bisection_reference(const Model& m, double dt, double until,
                               const std::function<int(const Evaluation&)>& indicator) {
    boost::numeric::odeint::runge_kutta4<StateVector> rk4;
    Evaluation e{};
    auto system = [&](const StateVector& x, StateVector& dxdt, double t) {
        pure_rhs(m, x, dxdt, t, e);
    };
    auto side = [&](double t, const StateVector& x) {
        StateVector d{};
        pure_rhs(m, x, d, t, e);
        return indicator(e);
    };
    const double t0 = m.input.run.start_time;
    StateVector x = pack(initial_state(m));
    const int start = side(t0, x);
    for (long n = 0; t0 + n * dt < until; ++n) {
        const double t = t0 + n * dt;
        StateVector y = x;
        rk4.do_step(system, y, t, dt);
        if (side(t + dt, y) != start) {
            double lo = 0., hi = dt;
            while (hi - lo > 1e-14) {
                const double mid = 0.5 * (lo + hi);
                StateVector z = x;
                rk4.do_step(system, z, t, mid);
                (side(t + mid, z) != start ? hi : lo) = mid;
            }
            return t + hi;
        }
        x = y;
    }
    return -1.;
}

}  // namespace
}  // namespace paraload::test

namespace paraload::test {
namespace {

constexpr double kWindow = 0.5;  // [s]: the smooth start of the sample

Model window_model(double step) {
    Case c = sample_deck_case();
    c.run.end_time = kWindow;
    c.run.step1 = c.run.step2 = step;
    return manual_model(c);
}

struct Measured {
    State state;
    double tension;
    long evaluations;
    long rejected;
};

Measured rk4_at(double step) {
    RunResult r;
    const StateAt s = run_and_take(window_model(step), IntegratorSettings::rk4(), kWindow, &r);
    EXPECT_NEAR(s.time, kWindow, 1e-9);
    return {s.state, s.evaluation.tether.tension, r.rhs_evaluations, 0};
}

Measured dopri5_at(const IntegratorSettings& s) {
    RunResult r;
    const StateAt at = run_and_take(window_model(0.025), s, kWindow, &r);
    EXPECT_NEAR(at.time, kWindow, 1e-12);
    EXPECT_EQ(r.end_reason, EndReason::end_time);
    return {at.state, at.evaluation.tether.tension, r.rhs_evaluations, r.stats.rejected_steps};
}

// Fixed steps h through the adaptive machinery: tolerances so loose that
// every step is accepted, so the step is max_step throughout.
Measured dopri5_fixed(double h) {
    IntegratorSettings s = IntegratorSettings::dopri5(1e3, 1e3, h);
    s.initial_step = h;
    const Measured m = dopri5_at(s);
    EXPECT_EQ(m.rejected, 0);
    return m;
}

TEST(AdaptiveOrder, Rk4IsFourthOrderOnTheSmoothSample) {
    const Measured a = rk4_at(0.005), b = rk4_at(0.0025), c = rk4_at(0.00125);
    const double d1 = state_difference(a.state, b.state), d2 = state_difference(b.state, c.state);
    const double order = std::log2(d1 / d2);
    std::printf("rk4: |y(h)-y(h/2)| = %.3e, |y(h/2)-y(h/4)| = %.3e, order %.3f\n", d1, d2, order);
    EXPECT_NEAR(order, 4., 0.3);
    EXPECT_GT(d2, 1e-12);  // truncation, not rounding
}

TEST(AdaptiveOrder, Dopri5IsFifthOrderInTheStep) {
    const Measured a = dopri5_fixed(0.05), b = dopri5_fixed(0.025), c = dopri5_fixed(0.0125);
    const double d1 = state_difference(a.state, b.state), d2 = state_difference(b.state, c.state);
    const double order = std::log2(d1 / d2);
    std::printf("dopri5, fixed h: |y(h)-y(h/2)| = %.3e, |y(h/2)-y(h/4)| = %.3e, order %.3f\n", d1,
                d2, order);
    // 10 steps and their halvings: evaluations 6 per step plus the first
    EXPECT_EQ(a.evaluations, 6 * 10 + 1);
    EXPECT_NEAR(order, 5., 0.3);
    EXPECT_GT(d2, 1e-12);
}

// Under error control the global error follows the tolerance (about
// proportionally) and, against the work, falls as the fifth power of the
// evaluations: the method's order seen through its controller.
TEST(AdaptiveOrder, Dopri5ErrorFollowsTheToleranceAtFifthOrderCost) {
    const Measured ref = dopri5_at(IntegratorSettings::dopri5(1e-13, 1e-13));
    const double tols[] = {1e-5, 1e-7, 1e-9};
    double err[3], evals[3];
    for (int i = 0; i < 3; ++i) {
        const Measured m = dopri5_at(IntegratorSettings::dopri5(tols[i], tols[i]));
        err[i] = state_difference(m.state, ref.state);
        evals[i] = static_cast<double>(m.evaluations);
        std::printf("dopri5 tol %.0e: error %.3e with %ld evaluations (%ld rejected steps)\n",
                    tols[i], err[i], m.evaluations, m.rejected);
        EXPECT_LT(err[i], 100. * tols[i]);
    }
    const double per_decade = std::log10(err[0] / err[2]) / std::log10(tols[0] / tols[2]);
    const double work_order = -std::log(err[0] / err[2]) / std::log(evals[0] / evals[2]);
    std::printf("error per decade of tolerance %.3f; error ~ evaluations^-%.2f\n", per_decade,
                work_order);
    EXPECT_GT(per_decade, 0.7);
    EXPECT_LT(per_decade, 1.3);
    EXPECT_GT(work_order, 4.);
    EXPECT_LT(work_order, 6.5);
}

}  // namespace
}  // namespace paraload::test

namespace paraload::test {
namespace {

// ---- events ---------------------------------------------------------------

TEST(AdaptiveEvents, BridleLegSlackMatchesAFineRk4Bisection) {
    const Model m = manual_model(pitching_case());
    const double reference = rk4_bisection_reference(
        m, 2e-4, 0.1, [](const Evaluation& e) { return static_cast<int>(e.tether.configuration); });
    ASSERT_GT(reference, 0.02);
    ASSERT_LT(reference, 0.04);
    for (double tol : {1e-6, 1e-8, 1e-10}) {
        const RunResult r = run_case(m, 1, IntegratorSettings::dopri5(tol, tol));
        const Event* e = first_event(r, EventKind::bridle_configuration);
        ASSERT_TRUE(e) << tol;
        EXPECT_TRUE(e->located);
        std::printf("bridle leg LH2 slack: tol %.0e at %.12f s, reference %.12f s, error %.2e s\n",
                    tol, e->time, reference, e->time - reference);
        EXPECT_NE(e->description.find("LH2 slack"), std::string::npos) << e->description;
        EXPECT_NEAR(e->time, reference, tol < 1e-7 ? 1e-8 : 1e-6);
    }
}

TEST(AdaptiveEvents, RiserSlackAndTautMatchAFineRk4Bisection) {
    const Model m = manual_model(stiff_case());
    auto slack = [](const Evaluation& e) {
        return static_cast<int>(e.tether.riser.LT < e.tether.unstretched_length);
    };
    const double reference = rk4_bisection_reference(m, 5e-5, 0.05, slack);
    ASSERT_GT(reference, 0.01);
    for (double tol : {1e-6, 1e-8, 1e-10}) {
        const RunResult r = run_case(m, 1, IntegratorSettings::dopri5(tol, tol));
        const Event* s = first_event(r, EventKind::riser_slack);
        const Event* t = first_event(r, EventKind::riser_taut);
        ASSERT_TRUE(s && t) << tol;
        std::printf(
            "riser slack: tol %.0e at %.12f s, reference %.12f s, error %.2e s; taut at "
            "%.9f s\n",
            tol, s->time, reference, s->time - reference, t->time);
        EXPECT_NEAR(s->time, reference, tol < 1e-7 ? 1e-8 : 1e-6);
        EXPECT_GT(t->time, s->time + 0.005);
        EXPECT_LT(t->time, 0.025);
    }
}

// The states on both sides of a located event are observed; the integration
// restarts on the far side, so the observed slack indicator changes there.
TEST(AdaptiveEvents, ObserverSeesBothSidesOfTheRiserEvent) {
    const Model m = manual_model(stiff_case());
    std::vector<std::pair<double, bool>> seen;
    StepObserver observer;
    observer.on_step = [&](double t, const State&, const Evaluation& e) {
        seen.emplace_back(t, e.tether.riser.LT < e.tether.unstretched_length);
    };
    const RunResult r = run_case(m, 1, IntegratorSettings::dopri5(1e-9, 1e-9), &observer);
    const Event* s = first_event(r, EventKind::riser_slack);
    ASSERT_TRUE(s);
    bool found = false;
    for (std::size_t i = 1; i < seen.size(); ++i)
        if (!seen[i - 1].second && seen[i].second) {
            found = true;
            EXPECT_LE(seen[i].first - seen[i - 1].first, 1e-9);
            EXPECT_DOUBLE_EQ(seen[i].first, s->time);
        }
    EXPECT_TRUE(found);
}

// The same at many tolerances: the step to just before the event lands a
// rounding on either side of it depending on the tolerance, and the
// observer must see the two sides within the event tolerance every time.
TEST(AdaptiveEvents, ObserverSeesBothSidesOfTheRiserEventAtEveryTolerance) {
    const Model m = manual_model(stiff_case());
    int checked = 0;
    for (double tol : {1e-5, 3e-6, 1e-6, 3e-7, 1e-7, 3e-8, 1e-8, 3e-9, 1e-9, 3e-10, 1e-10}) {
        std::vector<std::pair<double, bool>> seen;
        StepObserver observer;
        observer.on_step = [&](double t, const State&, const Evaluation& e) {
            seen.emplace_back(t, e.tether.riser.LT < e.tether.unstretched_length);
        };
        const RunResult r = run_case(m, 1, IntegratorSettings::dopri5(tol, tol), &observer);
        for (std::size_t i = 1; i < seen.size(); ++i) {
            if (seen[i - 1].second == seen[i].second) continue;
            ++checked;
            EXPECT_LE(seen[i].first - seen[i - 1].first, 1e-9)
                << "tol " << tol << ": sides seen at " << seen[i - 1].first << " and "
                << seen[i].first;
        }
        EXPECT_NE(first_event(r, EventKind::riser_slack), nullptr) << tol;
    }
    EXPECT_GE(checked, 11);
}

TEST(AdaptiveEvents, PrintedRowsFallAtExactTimesAndTheRunEndsAtTtt) {
    Case c = sample_deck_case();
    c.run.print_every1 = c.run.print_every2 = 2;  // every 0.05 s, as in the deck
    const RunResult r = run_case(manual_model(c), 1, IntegratorSettings::dopri5(1e-6, 1e-6));
    ASSERT_EQ(r.end_reason, EndReason::end_time);
    // 0, 0.05, ..., 14.0 and the final block at 14.0
    ASSERT_EQ(r.blocks.size(), 282u);
    for (std::size_t i = 0; i + 1 < r.blocks.size(); ++i)
        EXPECT_NEAR(r.blocks[i].time, 0.05 * static_cast<double>(i), 1e-12) << i;
    EXPECT_EQ(r.final_block, 281);
    EXPECT_DOUBLE_EQ(r.blocks.back().time, 14.);
    // Steps end at the inflation table's corners TTI = 2 and 10 s, and at TTT.
    std::vector<double> corners;
    for (const Event& e : r.events)
        if (e.kind == EventKind::inflation_breakpoint) corners.push_back(e.time);
    EXPECT_EQ(corners, (std::vector<double>{2., 10.}));
    const Event* end = first_event(r, EventKind::end_time);
    ASSERT_TRUE(end);
    EXPECT_DOUBLE_EQ(end->time, 14.);
    // The work adds up.
    const IntegratorStats& st = r.stats;
    EXPECT_EQ(st.evaluations, r.rhs_evaluations);
    EXPECT_EQ(st.evaluations, st.step_evaluations + st.event_evaluations + st.peak_evaluations +
                                  st.print_evaluations);
    // Rows at step ends (2, 10 and 14 s at least) need no evaluation of their own.
    EXPECT_LE(st.print_evaluations, 281 - 3);
    EXPECT_GE(st.print_evaluations, 281 - 10);
    EXPECT_EQ(st.events, static_cast<long>(r.events.size()));
    EXPECT_EQ(st.accepted_steps, r.steps);
    EXPECT_GT(st.wall_time, 0.);
    for (const Diagnostic& d : r.diagnostics) ADD_FAILURE() << d.code << ": " << d.message;
}

TEST(AdaptiveEvents, TheRunEndsExactlyAtZEqualHhh) {
    Case c = sample_deck_case();
    c.run.end_altitude = 6000.;  // reached near T = 0.53 s
    RunResult r;
    double last_z = 0, last_t = 0;
    StepObserver observer;
    observer.on_step = [&](double t, const State& s, const Evaluation&) {
        last_t = t;
        last_z = s.forebody.z;
    };
    r = run_case(manual_model(c), 1, IntegratorSettings::dopri5(1e-8, 1e-8), &observer);
    ASSERT_EQ(r.end_reason, EndReason::end_altitude);
    const Event* e = first_event(r, EventKind::end_altitude);
    ASSERT_TRUE(e);
    EXPECT_DOUBLE_EQ(e->time, last_t);
    EXPECT_NEAR(last_z, 6000., 1e-6);  // Z' = -180 m/s: 1e-9 s is 2e-7 m
    EXPECT_NEAR(r.blocks.back().altitude, 6000., 1e-6);
    // RK4 stops at the first step below, up to one step later.
    const RunResult f = run_case(manual_model(c), 1);
    ASSERT_EQ(f.end_reason, EndReason::end_altitude);
    EXPECT_GT(f.blocks.back().time, e->time);
    EXPECT_LT(f.blocks.back().time, e->time + c.run.step1 + 1e-9);
}

// The reaction control's phase changes only at located events: on at the
// start (|THED| = 20 deg/s > THEDU = 9 deg/s), ramping where |THED| falls
// to THEDL = 8 deg/s, off DTVC later.
TEST(AdaptiveEvents, ReactionControlSwitchesAtLocatedTimes) {
    Case c = sample_deck_case();
    c.initial.pitch_rate = 20. * std::numbers::pi / 180.;
    c.reaction_control.max_torque = 5e6;
    c.reaction_control.valve_close_time = 0.2;
    c.run.end_time = 3.;
    const Model m = manual_model(c);
    std::vector<std::pair<double, double>> rates;
    StepObserver observer;
    observer.on_step = [&](double t, const State& s, const Evaluation&) {
        rates.emplace_back(t, s.forebody.pitch_rate);
    };
    const RunResult r = run_case(m, 1, IntegratorSettings::dopri5(1e-9, 1e-9), &observer);
    ASSERT_EQ(r.end_reason, EndReason::end_time);
    const Event* on = first_event(r, EventKind::reaction_control_on);
    const Event* ramp = first_event(r, EventKind::reaction_control_ramp);
    const Event* off = first_event(r, EventKind::reaction_control_off);
    ASSERT_TRUE(on && ramp && off);
    EXPECT_DOUBLE_EQ(on->time, 0.);
    EXPECT_GT(ramp->time, 0.2);
    EXPECT_DOUBLE_EQ(off->time, ramp->time + 0.2);
    // At the ramp's start |THED| = THEDL.
    const auto at = std::find_if(rates.begin(), rates.end(),
                                 [&](const auto& p) { return p.first == ramp->time; });
    ASSERT_NE(at, rates.end());
    EXPECT_NEAR(std::fabs(at->second), c.reaction_control.rate_off, 1e-9);
    // And against a tighter run, the switch time agrees to the tolerance.
    const RunResult tight = run_case(m, 1, IntegratorSettings::dopri5(1e-12, 1e-12));
    const Event* ramp2 = first_event(tight, EventKind::reaction_control_ramp);
    ASSERT_TRUE(ramp2);
    std::printf("reaction control ramps at %.12f s (tol 1e-9), %.12f s (tol 1e-12)\n", ramp->time,
                ramp2->time);
    EXPECT_NEAR(ramp->time, ramp2->time, 1e-8);
}

TEST(AdaptiveEvents, TheListingSequenceRunsWithRk4Only) {
    const Model m = build_model(sample_deck_case(), ModelOptions::listing_1973());
    EXPECT_THROW(run_case(m, 1, IntegratorSettings::dopri5(1e-6, 1e-6)), std::invalid_argument);
}

// ---- a stiff riser --------------------------------------------------------

TEST(AdaptiveStiff, Rk4AtTheDeckStepStopsAndSaysWhy) {
    const Case c = stiff_case();
    ASSERT_DOUBLE_EQ(c.run.step1, 0.025);
    const RunResult r = run_case(manual_model(c), 1);
    EXPECT_EQ(r.end_reason, EndReason::numerical_failure);
    const Diagnostic* fatal = nullptr;
    const Diagnostic* bound = nullptr;
    for (const Diagnostic& d : r.diagnostics) {
        if (d.severity == Diagnostic::Severity::fatal) fatal = &d;
        if (d.code == "rk4-stability-bound") bound = &d;
    }
    ASSERT_TRUE(fatal && bound);
    EXPECT_EQ(fatal->code, "rk4-unstable");
    EXPECT_DOUBLE_EQ(fatal->time, 0.);
    EXPECT_NE(fatal->message.find("omega*DT = 5.03"), std::string::npos) << fatal->message;
    EXPECT_NE(fatal->message.find("Use DT <= 0.0"), std::string::npos) << fatal->message;
    // Told to go on, it produces a wrong answer: the riser bounces slack and
    // taut, and the peak lands in the first second (2.0 MN at 0.65 s, where
    // the tension is 0.7 MN; it truly rises steadily to 1.98 MN at 2 s).
    const RunResult w = run_case(manual_model(c), 1,
                                 IntegratorSettings::rk4(IntegratorSettings::Rk4Stability::warn));
    EXPECT_EQ(w.end_reason, EndReason::end_time);
    EXPECT_LT(w.peak_tension_time, 1.);
    bool warned = false;
    for (const Diagnostic& d : w.diagnostics) warned = warned || d.code == "rk4-unstable";
    EXPECT_TRUE(warned);
}

TEST(AdaptiveStiff, Dopri5RunsItAndAgreesWithRk4AtATinyStep) {
    Case c = stiff_case();
    c.run.step1 = c.run.step2 = 1e-4;  // omega DT = 0.02
    RunResult fine;
    const StateAt reference = run_and_take(manual_model(c), IntegratorSettings::rk4(), 2., &fine);
    ASSERT_NEAR(reference.time, 2., 1e-9);
    for (const Diagnostic& d : fine.diagnostics) ADD_FAILURE() << d.code << ": " << d.message;
    RunResult r;
    const StateAt at =
        run_and_take(manual_model(stiff_case()), IntegratorSettings::dopri5(1e-8, 1e-8), 2., &r);
    ASSERT_EQ(r.end_reason, EndReason::end_time);
    ASSERT_DOUBLE_EQ(at.time, 2.);
    for (const Diagnostic& d : r.diagnostics) ADD_FAILURE() << d.code << ": " << d.message;
    const double d = state_difference(at.state, reference.state);
    const double dt = at.evaluation.tether.tension - reference.evaluation.tether.tension;
    std::printf(
        "stiff case at T = 2 s: dopri5 (1e-8) %ld evaluations, RK4 (DT = 1e-4) %ld; "
        "state differs by %.2e, tension by %.3e N of %.1f N\n",
        r.rhs_evaluations, fine.rhs_evaluations, d, dt, reference.evaluation.tether.tension);
    EXPECT_LT(d, 1e-7);
    EXPECT_LT(std::fabs(dt), 1e-6 * reference.evaluation.tether.tension);
    EXPECT_LT(r.rhs_evaluations, fine.rhs_evaluations / 10);
}

}  // namespace
}  // namespace paraload::test
