// The pieces of the adaptive integrator on problems with known solutions:
// Dormand-Prince steps (order, dense output, error control), the sign-change
// search, RK4's stability on the riser mode, and the settings.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "paraload/integrate/dopri5_stepper.hpp"
#include "paraload/integrate/event_location.hpp"
#include "paraload/integrate/integrator_settings.hpp"
#include "paraload/integrate/rk4_stability.hpp"
#include "paraload/integrate/ros34pw2_stepper.hpp"

namespace paraload {
namespace {

// x'' = -w^2 x in components 0 and 6 of the state (a position and its
// rate, as the packed state has them); the rest stays at rest.
constexpr double kOmega = 3.;
struct Oscillator {
    long calls = 0;
    void operator()(const StateVector& x, StateVector& dxdt, double) {
        ++calls;
        dxdt = {};
        dxdt[0] = x[6];
        dxdt[6] = -kOmega * kOmega * x[0];
    }
};
StateVector exact(double t) {
    StateVector x{};
    x[0] = std::cos(kOmega * t);
    x[6] = -kOmega * std::sin(kOmega * t);
    return x;
}

double error_at_one(double h) {
    Dopri5Stepper stepper(1., 1.);
    Oscillator f;
    StateVector x = exact(0), dxdt{}, x1{}, d1{};
    f(x, dxdt, 0.);
    const int n = static_cast<int>(std::lround(1. / h));
    for (int i = 0; i < n; ++i) {
        stepper.try_step(f, x, dxdt, i * h, h, x1, d1);
        x = x1;
        dxdt = d1;
    }
    return std::hypot(x[0] - exact(1.)[0], (x[6] - exact(1.)[6]) / kOmega);
}

TEST(IntegratorDopri5, FixedStepsAreFifthOrder) {
    const double e1 = error_at_one(1. / 20), e2 = error_at_one(1. / 40), e3 = error_at_one(1. / 80);
    const double p1 = std::log2(e1 / e2), p2 = std::log2(e2 / e3);
    std::printf("dopri5 fixed steps: errors %.3e %.3e %.3e, orders %.2f %.2f\n", e1, e2, e3, p1,
                p2);
    EXPECT_NEAR(p2, 5., 0.3);
    EXPECT_NEAR(p1, 5., 0.5);
}

TEST(IntegratorDopri5, SixEvaluationsPerStepAndTheLastAtTheNewState) {
    Dopri5Stepper stepper(1e-6, 1e-6);
    Oscillator f;
    StateVector x = exact(0), dxdt{}, x1{}, d1{};
    f(x, dxdt, 0.);
    f.calls = 0;
    stepper.try_step(f, x, dxdt, 0., 0.1, x1, d1);
    EXPECT_EQ(f.calls, 6);
    StateVector d_check{};
    f(x1, d_check, 0.1);
    for (std::size_t i = 0; i < d1.size(); ++i) EXPECT_DOUBLE_EQ(d1[i], d_check[i]);
}

TEST(IntegratorDopri5, DenseOutputIsExactAtTheEndsAndAccurateInside) {
    Dopri5Stepper stepper(1e-6, 1e-6);
    Oscillator f;
    StateVector x = exact(0), dxdt{}, x1{}, d1{};
    f(x, dxdt, 0.);
    const double h = 0.05;
    stepper.try_step(f, x, dxdt, 0., h, x1, d1);
    EXPECT_EQ(stepper.state_at(0.)[0], x[0]);
    EXPECT_EQ(stepper.state_at(h)[0], x1[0]);
    const Dopri5Stepper::Segment seg = stepper.segment();
    double worst = 0, worst_seg = 0;
    for (int i = 1; i < 10; ++i) {
        const double t = h * i / 10.;
        worst = std::max(worst, std::fabs(stepper.state_at(t)[0] - exact(t)[0]));
        worst_seg = std::max(worst_seg, std::fabs(seg.at(t)[0] - stepper.state_at(t)[0]));
    }
    // 4th-order continuous extension: local error ~ (w h)^5 / 100
    EXPECT_LT(worst, 1e-7);
    // The stored segment is the same polynomial.
    EXPECT_LT(worst_seg, 1e-14);
}

// The step kept before the last one stays readable while later steps are
// tried (rejected or not): previous_segment() is, to the bit, what
// segment() gave right after that step was tried.
template <typename Stepper>
void previous_segment_survives_later_tries() {
    Stepper stepper(1e-6, 1e-6);
    Oscillator f;
    StateVector x = exact(0), dxdt{}, x1{}, d1{};
    f(x, dxdt, 0.);
    stepper.try_step(f, x, dxdt, 0., 0.05, x1, d1);
    stepper.keep_step();
    const typename Stepper::Segment first = stepper.segment();
    x = x1;
    dxdt = d1;
    stepper.try_step(f, x, dxdt, 0.05, 0.5, x1, d1);  // tried, not kept
    stepper.try_step(f, x, dxdt, 0.05, 0.04, x1, d1);
    const typename Stepper::Segment second = stepper.segment();
    stepper.keep_step();
    for (const double t : {0.01, 0.025, 0.049}) {
        EXPECT_EQ(stepper.previous_segment().at(t), first.at(t)) << "t = " << t;
        EXPECT_NE(stepper.previous_segment().at(t), second.at(t)) << "t = " << t;
    }
    for (const double t : {0.06, 0.08})
        EXPECT_EQ(stepper.segment().at(t), second.at(t)) << "t = " << t;
}

TEST(IntegratorDopri5, PreviousSegmentSurvivesLaterTries) {
    previous_segment_survives_later_tries<Dopri5Stepper>();
}

TEST(IntegratorRos34pw2, PreviousSegmentSurvivesLaterTries) {
    previous_segment_survives_later_tries<Ros34pw2Stepper>();
}

TEST(IntegratorDopri5, RejectsAStepTooLargeAndShrinksIt) {
    Dopri5Stepper stepper(1e-8, 1e-8);
    Oscillator f;
    StateVector x = exact(0), dxdt{}, x1{}, d1{};
    f(x, dxdt, 0.);
    const double err = stepper.try_step(f, x, dxdt, 0., 0.5, x1, d1);
    EXPECT_GT(err, 1.);
    const double next = stepper.after_reject(0.5, err);
    EXPECT_LT(next, 0.5);
    EXPECT_GE(next, 0.1);  // at most a factor 5 at once
    EXPECT_DOUBLE_EQ(stepper.after_reject(0.5, HUGE_VAL), 0.125);
}

// Positions get the absolute tolerance only; rates a relative part as well.
TEST(IntegratorDopri5, ErrorScaleOfPositionsIsAbsolute) {
    Dopri5Stepper stepper(1e-3, 1e-6);
    EXPECT_DOUBLE_EQ(stepper.scale(1, 6096., 6096.), 1e-6);  // Z
    EXPECT_DOUBLE_EQ(stepper.scale(7, -180., -181.), 1e-6 + 1e-3 * 181.);
}

TEST(IntegratorEventLocation, BracketsARootWithinTheTolerance) {
    long calls = 0;
    auto g = [&](double t) {
        ++calls;
        return std::cos(t);
    };
    const SignChange c = locate_sign_change(g, 1., 2., std::cos(1.), std::cos(2.), 1e-12);
    EXPECT_LE(c.after - c.before, 1e-12);
    EXPECT_GT(std::cos(c.before), 0.);
    EXPECT_LE(std::cos(c.after), 0.);
    EXPECT_NEAR(c.before, std::numbers::pi / 2, 1e-12);
    EXPECT_LT(calls, 15);  // superlinear on a smooth function
}

TEST(IntegratorEventLocation, ConvergesOnAJump) {
    auto g = [](double t) { return t < 0.3 ? 1. : -1.; };
    const SignChange c = locate_sign_change(g, 0., 1., 1., -1., 1e-10);
    EXPECT_LE(c.before, 0.3);
    EXPECT_GE(c.after, 0.3);
    EXPECT_LE(c.after - c.before, 1e-10);
    EXPECT_LT(c.calls, 80);  // no worse than bisection (34) plus TOMS 748's probes
}

TEST(IntegratorEventLocation, AZeroCountsAsTheFarSide) {
    auto g = [](double t) { return t < 0.5 ? 0.5 - t : 0.; };
    const SignChange c = locate_sign_change(g, 0., 1., 0.5, 0., 1e-12);
    EXPECT_DOUBLE_EQ(c.before, 0.);  // g(b) == 0: b is the first time on the far side
    EXPECT_DOUBLE_EQ(c.after, 1.);
}

TEST(IntegratorRk4Stability, ImaginaryAxisLimitIsTwoRootTwo) {
    EXPECT_NEAR(rk4_amplification({0., 2. * std::numbers::sqrt2}), 1., 1e-12);
    EXPECT_LT(rk4_amplification({0., 2.8}), 1.);
    EXPECT_GT(rk4_amplification({0., 2.9}), 1.);
    // An undamped mode: the largest stable step is 2 sqrt 2 / omega.
    const RiserMode mode{4e6, 0., 1. / 400.};  // omega = 100 rad/s
    EXPECT_NEAR(mode.omega(), 100., 1e-12);
    EXPECT_NEAR(rk4_largest_stable_step(mode), 2. * std::numbers::sqrt2 / 100., 1e-9);
    // Light damping moves the eigenvalues off the axis, into the region's
    // bulge: stable a little beyond 2 sqrt 2 / omega.
    const RiserMode damped{4e6, 8e3, 1. / 400.};  // zeta = 0.1
    EXPECT_GT(rk4_mode_amplification(mode, 0.029), 1.);
    EXPECT_LT(rk4_mode_amplification(damped, 0.029), 1.);
    EXPECT_GT(rk4_largest_stable_step(damped), 0.0295);
}

TEST(IntegratorRk4Stability, MonitorAccumulatesOverTautStepsOnly) {
    AmplificationMonitor monitor(10.);
    const RiserMode mode{4e6, 0., 1. / 400.};
    EXPECT_FALSE(monitor.add(mode, true, 0.01));  // stable: |R| < 1, A stays 1
    EXPECT_DOUBLE_EQ(monitor.accumulated(), 1.);
    EXPECT_FALSE(monitor.add(mode, true, 0.03));   // |R| = 1.3
    EXPECT_FALSE(monitor.add(mode, false, 0.05));  // slack: no riser mode
    bool stopped = false;
    for (int i = 0; i < 20 && !stopped; ++i) stopped = monitor.add(mode, true, 0.03);
    EXPECT_TRUE(stopped);
    EXPECT_GT(monitor.accumulated(), 10.);
}

// While A = 1 a clearly damped mode leaves it at 1 without forming |R|;
// asked for, |R| is the same number as rk4_mode_amplification()'s, and
// a limit below 1 still stops at the first taut state.
TEST(IntegratorRk4Stability, MonitorDefersRButNotItsValue) {
    const RiserMode damped{4e6, 8e3, 1. / 400.};  // zeta = 0.1, omega = 100 rad/s
    AmplificationMonitor monitor(10.);
    EXPECT_FALSE(monitor.add(damped, true, 0.005));
    EXPECT_EQ(monitor.accumulated(), 1.);
    EXPECT_EQ(monitor.last_amplification(), rk4_mode_amplification(damped, 0.005));
    EXPECT_LT(monitor.last_amplification(), 1.);
    const RiserMode overdamped{4e6, 4e5, 1. / 400.};  // real eigenvalues
    EXPECT_FALSE(monitor.add(overdamped, true, 0.001));
    EXPECT_EQ(monitor.last_amplification(), rk4_mode_amplification(overdamped, 0.001));
    AmplificationMonitor strict(0.5);
    EXPECT_TRUE(strict.add(damped, true, 0.005));
    EXPECT_EQ(strict.last_amplification(), rk4_mode_amplification(damped, 0.005));
}

TEST(IntegratorSettingsTest, DefaultsAndProblems) {
    EXPECT_EQ(default_integrator(ModelOptions::listing_1973()).method, IntegrationMethod::rk4);
    const IntegratorSettings manual = default_integrator(ModelOptions::manual());
    EXPECT_EQ(manual.method, IntegrationMethod::dopri5);
    EXPECT_FALSE(integrator_problem(manual, ModelOptions::manual()));
    // The 1973 call sequence keeps state between calls: rk4 only.
    EXPECT_TRUE(integrator_problem(manual, ModelOptions::listing_1973()));
    EXPECT_FALSE(integrator_problem(IntegratorSettings::rk4(), ModelOptions::listing_1973()));
    EXPECT_TRUE(integrator_problem(IntegratorSettings::dopri5(1e-6, 0.), ModelOptions::manual()));
    EXPECT_EQ(parse_method("dopri5"), IntegrationMethod::dopri5);
    EXPECT_EQ(parse_method("rk4"), IntegrationMethod::rk4);
    EXPECT_FALSE(parse_method("euler"));
    EXPECT_EQ(method_name(IntegrationMethod::dopri5), "dopri5");
}

}  // namespace
}  // namespace paraload
