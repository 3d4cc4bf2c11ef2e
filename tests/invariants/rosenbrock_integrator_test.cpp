// The Rosenbrock-W integrator (ros34pw2, integrate/ros34pw2_stepper.hpp) in
// the adaptive run, on the sample deck under the manual's equations:
//  - its order (3) at fixed steps on the smooth start of the sample, with a
//    Jacobian formed every step and with one Jacobian for the whole run (a
//    W-method keeps its order with an approximate Jacobian);
//  - events located to the tolerance, against dopri5's times;
//  - the stiff riser that RK4 at the deck's DT cannot run;
//  - the full descent against the evaluation target of docs/numerics.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "adaptive_run_cases.hpp"
#include "paraload/dynamics/model.hpp"
#include "paraload/integrate/ros34pw2_stepper.hpp"
#include "paraload/integrate/state_vector.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/run/run_control.hpp"

namespace paraload::test {
namespace {

// ---- order ----------------------------------------------------------------

constexpr double kWindow = 0.5;  // [s]: the smooth start of the sample

// Fixed steps h through the adaptive machinery (tolerances so loose that
// every step is accepted), to the end of the window.
State fixed_steps(double h, long jacobian_age, RunResult& r) {
    Case c = sample_deck_case();
    c.run.end_time = kWindow;
    IntegratorSettings s = IntegratorSettings::ros34pw2(1e3, 1e3, h);
    s.initial_step = h;
    s.jacobian_age = jacobian_age;
    const StateAt at = run_and_take(manual_model(c), s, kWindow, &r);
    EXPECT_NEAR(at.time, kWindow, 1e-12);
    EXPECT_EQ(r.stats.rejected_steps, 0);
    return at.state;
}

// The order from three runs at h, h/2, h/4 (h = 0.0125 s: 40, 80 and 160
// steps): log2 of the ratio of successive differences. Design order 3; 0.3
// is the margin the dopri5 and RK4 order tests use. Measured: 3.06 with a
// fresh Jacobian, 2.95 with one; from h = 0.05 s the same runs give 2.79
// and 2.70, still pre-asymptotic (the riser's omega h = 0.76 there).
void expect_third_order(long jacobian_age, const char* what) {
    constexpr double h = 0.0125;
    RunResult a, b, c;
    const State xa = fixed_steps(h, jacobian_age, a);
    const State xb = fixed_steps(h / 2, jacobian_age, b);
    const State xc = fixed_steps(h / 4, jacobian_age, c);
    const double d1 = state_difference(xa, xb), d2 = state_difference(xb, xc);
    const double order = std::log2(d1 / d2);
    std::printf("ros34pw2, fixed h, %s: |y(h)-y(h/2)| = %.3e, |y(h/2)-y(h/4)| = %.3e, order %.3f\n",
                what, d1, d2, order);
    EXPECT_NEAR(order, 3., 0.3) << what;
    EXPECT_GT(d2, 1e-12) << what;  // truncation, not rounding
    // 40 steps of 4 evaluations (3 stages and the new point), plus the first.
    EXPECT_EQ(a.stats.step_evaluations, 4 * 40 + 1);
    EXPECT_EQ(a.stats.evaluations, a.stats.step_evaluations + a.stats.jacobian_evaluations);
    EXPECT_EQ(a.stats.jacobian_evaluations % 12, 0);
}

TEST(RosenbrockOrder, IsThirdOrderWithAFreshJacobianEveryStep) {
    expect_third_order(1, "Jacobian every step");
}

// A W-method: the order does not depend on the matrix standing for the
// Jacobian, here the one formed at T = 0 and kept for the whole window.
TEST(RosenbrockOrder, StaysThirdOrderWithOneJacobianForTheWholeRun) {
    expect_third_order(1000000, "one Jacobian");
    RunResult r;
    fixed_steps(0.0125, 1000000, r);
    EXPECT_EQ(r.stats.jacobian_evaluations, 12);
}

// ---- faults ---------------------------------------------------------------

// A right-hand side that returns NaN: the step is refused (infinite error
// norm), never accepted, and nothing throws.
TEST(RosenbrockFaults, ANonFiniteRightHandSideIsARejectedStep) {
    Ros34pw2Stepper stepper(1e-6, 1e-6);
    auto nan_system = [](const StateVector&, StateVector& dxdt, double) {
        dxdt.fill(std::numeric_limits<double>::quiet_NaN());
    };
    StateVector x{}, dxdt{}, x1{}, d1{};
    dxdt.fill(1.);
    EXPECT_FALSE(stepper.try_step(nan_system, x, dxdt, 0., 0.1, x1, d1) <= 1.);
    // A zero Jacobian and h so large that W = I/(gamma h) - J rounds to
    // zero: singular, refused.
    auto zero_system = [](const StateVector&, StateVector& dxdt, double) { dxdt.fill(0.); };
    Ros34pw2Stepper other(1e-6, 1e-6);
    EXPECT_FALSE(other.try_step(zero_system, x, dxdt, 0., HUGE_VAL, x1, d1) <= 1.);
}

// ---- events ---------------------------------------------------------------

// The bridle leg LH2 going slack (forebody pitching at 60 deg/s) and the
// stiff case's riser going slack and taut: ros34pw2 locates them where
// dopri5 does, to the accuracy of its tolerance.
TEST(RosenbrockEvents, BridleAndRiserEventsAtDopri5sTimes) {
    Case pitching = sample_deck_case();
    pitching.initial.pitch_rate = 60. * std::numbers::pi / 180.;
    pitching.run.end_time = 0.5;
    struct Check {
        const char* name;
        Model model;
        EventKind kind;
    };
    Case stiff = stiff_case();
    stiff.run.end_time = 0.05;  // past both riser events
    const Check checks[] = {
        {"bridle leg slack", manual_model(pitching), EventKind::bridle_configuration},
        {"riser slack", manual_model(stiff), EventKind::riser_slack},
        {"riser taut", manual_model(stiff), EventKind::riser_taut},
    };
    for (const Check& c : checks) {
        const RunResult ref = run_case(c.model, 1, IntegratorSettings::dopri5(1e-10, 1e-10));
        const Event* e_ref = first_event(ref, c.kind);
        ASSERT_TRUE(e_ref) << c.name;
        for (double tol : {1e-6, 1e-8, 1e-10}) {
            const RunResult r = run_case(c.model, 1, IntegratorSettings::ros34pw2(tol, tol));
            ASSERT_EQ(r.end_reason, EndReason::end_time) << c.name;
            const Event* e = first_event(r, c.kind);
            ASSERT_TRUE(e) << c.name << " " << tol;
            EXPECT_TRUE(e->located);
            std::printf("%s: ros34pw2 tol %.0e at %.12f s, dopri5 1e-10 at %.12f s (%.2e s)\n",
                        c.name, tol, e->time, e_ref->time, e->time - e_ref->time);
            EXPECT_EQ(e->description, e_ref->description);
            // The event is bracketed to 1e-9 s on ros34pw2's own solution;
            // against dopri5's time it carries ros34pw2's global error,
            // divided by the switching function's rate. A third-order
            // method's global error at a tolerance is larger than dopri5's:
            // about 10 tol in the state on the stiff case (RosenbrockStiff),
            // measured here 0.06-0.08 tol (bridle), 3.6-4.1 tol (riser
            // slack), 2.4-7.4 tol (taut). The bound is 20 tol.
            EXPECT_NEAR(e->time, e_ref->time, 20. * tol) << c.name;
        }
    }
}

TEST(RosenbrockEvents, PrintedRowsTableCornersAndTheGroundLikeDopri5) {
    Case c = sample_deck_case();
    c.run.print_every1 = c.run.print_every2 = 2;  // every 0.05 s, as in the deck
    const RunResult r = run_case(manual_model(c), 1, IntegratorSettings::ros34pw2(1e-6, 1e-6));
    ASSERT_EQ(r.end_reason, EndReason::end_time);
    ASSERT_EQ(r.blocks.size(), 282u);
    for (std::size_t i = 0; i + 1 < r.blocks.size(); ++i)
        EXPECT_NEAR(r.blocks[i].time, 0.05 * static_cast<double>(i), 1e-12) << i;
    std::vector<double> corners;
    for (const Event& e : r.events)
        if (e.kind == EventKind::inflation_breakpoint) corners.push_back(e.time);
    EXPECT_EQ(corners, (std::vector<double>{2., 10.}));
    const IntegratorStats& st = r.stats;
    EXPECT_EQ(st.method, IntegrationMethod::ros34pw2);
    EXPECT_EQ(st.evaluations, r.rhs_evaluations);
    EXPECT_EQ(st.evaluations, st.step_evaluations + st.event_evaluations + st.peak_evaluations +
                                  st.print_evaluations + st.jacobian_evaluations);
    EXPECT_GT(st.jacobian_evaluations, 0);
    EXPECT_EQ(st.jacobian_evaluations % 12, 0);
    for (const Diagnostic& d : r.diagnostics) ADD_FAILURE() << d.code << ": " << d.message;

    // Z = HHH ends the run there (to 1e-6 m, as under dopri5).
    Case low = sample_deck_case();
    low.run.end_altitude = 6000.;
    RunResult g;
    double last_z = 0;
    StepObserver observer;
    observer.on_step = [&](double, const State& s, const Evaluation&) { last_z = s.forebody.z; };
    g = run_case(manual_model(low), 1, IntegratorSettings::ros34pw2(1e-8, 1e-8), &observer);
    ASSERT_EQ(g.end_reason, EndReason::end_altitude);
    EXPECT_NEAR(last_z, 6000., 1e-6);
}

TEST(RosenbrockEvents, TheListingSequenceIsRefused) {
    const Model m = build_model(sample_deck_case(), ModelOptions::listing_1973());
    EXPECT_THROW(run_case(m, 1, IntegratorSettings::ros34pw2(1e-6, 1e-6)), std::invalid_argument);
    EXPECT_TRUE(
        integrator_problem(IntegratorSettings::ros34pw2(1e-6, 1e-6), ModelOptions::listing_1973()));
    EXPECT_FALSE(
        integrator_problem(IntegratorSettings::ros34pw2(1e-6, 1e-6), ModelOptions::manual()));
    EXPECT_EQ(parse_method("ros34pw2"), IntegrationMethod::ros34pw2);
    EXPECT_EQ(method_name(IntegrationMethod::ros34pw2), "ros34pw2");
}

// ---- a stiff riser --------------------------------------------------------

// RK4 at the deck's DT stops on it (adaptive_integrator_test.cpp);
// ros34pw2 runs it and agrees with RK4 at DT = 1e-4 (omega DT = 0.02; RK4
// there agrees with dopri5 at 1e-8 to 2e-9). The riser's mode is an
// undamped oscillation (omega = 201 rad/s) that must be resolved, so an
// L-stable method gains nothing over dopri5 here (dopri5: 2944 evaluations
// at 1e-8): the point is that it runs correctly.
TEST(RosenbrockStiff, RunsTheStiffRiserAndAgreesWithRk4AtATinyStep) {
    Case c = stiff_case();
    c.run.step1 = c.run.step2 = 1e-4;
    RunResult fine;
    const StateAt reference = run_and_take(manual_model(c), IntegratorSettings::rk4(), 2., &fine);
    ASSERT_NEAR(reference.time, 2., 1e-9);
    for (double tol : {1e-6, 1e-7, 1e-8}) {
        RunResult r;
        const StateAt at = run_and_take(manual_model(stiff_case()),
                                        IntegratorSettings::ros34pw2(tol, tol), 2., &r);
        ASSERT_EQ(r.end_reason, EndReason::end_time);
        ASSERT_DOUBLE_EQ(at.time, 2.);
        for (const Diagnostic& d : r.diagnostics) ADD_FAILURE() << d.code << ": " << d.message;
        const double d = state_difference(at.state, reference.state);
        const double dt = at.evaluation.tether.tension - reference.evaluation.tether.tension;
        std::printf(
            "stiff case at T = 2 s: ros34pw2 (%.0e) %ld evaluations (%ld Jacobian, %ld "
            "rejected), RK4 (DT = 1e-4) %ld; state differs by %.2e, tension by %.3e N of %.1f N\n",
            tol, r.rhs_evaluations, r.stats.jacobian_evaluations, r.stats.rejected_steps,
            fine.rhs_evaluations, d, dt, reference.evaluation.tether.tension);
        // The global error follows the tolerance: measured 7.6, 10.2 and
        // 10.7 tol (a third-order method accumulates about ten local errors'
        // worth on this case); the bound is 20 tol.
        EXPECT_LT(d, 20. * tol);
        // The tension relative to the tolerance: measured 1.2, 0.3 and 0.6 tol.
        EXPECT_LT(std::fabs(dt), 3. * tol * reference.evaluation.tether.tension);
        EXPECT_LT(r.rhs_evaluations, fine.rhs_evaluations / 5);
    }
}

// ---- the evaluation target ------------------------------------------------

// The full descent (TTT = 400 s, HHH = 0, ground at 122.527 s): at the
// recommended loose tolerance 1e-4 ros34pw2 keeps the peak tension within
// 0.1 % and the ground contact within 0.05 % of converged (dopri5 at 1e-10,
// which agrees with RK4 at DT = 0.0005 s to 1e-12) with at least 5 times
// fewer evaluations than RK4 at the deck's DT = 0.025 s, and fewer than RK4
// at DT = 0.09 s, the largest stable DT (0.1 s stops, rk4-unstable).
TEST(RosenbrockTarget, FullDescentMeetsTheEvaluationTarget) {
    Case c = sample_deck_case();
    c.run.end_time = 400.;
    c.run.end_altitude = 0.;
    const Model m = manual_model(c);
    const RunResult ref = run_case(m, 1, IntegratorSettings::dopri5(1e-10, 1e-10));
    ASSERT_EQ(ref.end_reason, EndReason::end_altitude);
    const double ground_ref = ref.blocks.back().time;

    const RunResult r = run_case(m, 1, IntegratorSettings::ros34pw2(1e-4, 1e-4));
    ASSERT_EQ(r.end_reason, EndReason::end_altitude);
    for (const Diagnostic& d : r.diagnostics) ADD_FAILURE() << d.code << ": " << d.message;
    const double peak_error = std::fabs(r.peak_tension / ref.peak_tension - 1.);
    const double ground_error = std::fabs(r.blocks.back().time / ground_ref - 1.);

    Case deck_step = c;
    deck_step.run.step1 = deck_step.run.step2 = 0.025;
    const RunResult rk4 = run_case(manual_model(deck_step), 1);
    Case largest = c;
    largest.run.step1 = largest.run.step2 = 0.09;
    const RunResult rk4_largest = run_case(manual_model(largest), 1);
    ASSERT_EQ(rk4_largest.end_reason, EndReason::end_altitude);
    std::printf(
        "descent: ros34pw2 1e-4 %ld evaluations (%ld Jacobian, %ld steps, %ld rejected), peak "
        "error %.2e, ground error %.2e; RK4 at 0.025 s %ld (%.1f times more), at 0.09 s %ld\n",
        r.rhs_evaluations, r.stats.jacobian_evaluations, r.steps, r.stats.rejected_steps,
        peak_error, ground_error, rk4.rhs_evaluations,
        static_cast<double>(rk4.rhs_evaluations) / static_cast<double>(r.rhs_evaluations),
        rk4_largest.rhs_evaluations);
    EXPECT_LT(peak_error, 1e-3);
    EXPECT_LT(ground_error, 5e-4);
    EXPECT_LE(5 * r.rhs_evaluations, rk4.rhs_evaluations);
    EXPECT_LT(r.rhs_evaluations, rk4_largest.rhs_evaluations);
}

}  // namespace
}  // namespace paraload::test
