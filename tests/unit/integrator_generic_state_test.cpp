// The integrators on states of other sizes than the model's, against closed
// forms: a chain of N unit masses between fixed walls joined by unit
// springs, x'' = -K x (K tridiagonal 2, -1), for N = 1, 3, 20, held in a
// fixed-size std::array<double, 2N> and in a std::vector<double>. Its modes
// are known: K = V diag(w_m^2) V^T with V_jm = sqrt(2/(N+1)) sin(j m pi/(N+1))
// and w_m = 2 sin(m pi / (2 (N+1))), so from rest x(t) = V cos(w t) V^T x0.
// Checked: the order of dopri5, ros34pw2 and classical RK4 at fixed steps,
// adaptive runs meeting their tolerance, dense output, event location on
// the dense output, and the error norm with a layout of the state's own.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "paraload/integrate/classical_rk4.hpp"
#include "paraload/integrate/dopri5_stepper.hpp"
#include "paraload/integrate/event_location.hpp"
#include "paraload/integrate/ros34pw2_stepper.hpp"
#include "paraload/integrate/tolerance_norm.hpp"
#include "paraload/math/state_layout.hpp"

namespace paraload {
namespace {

// The chain's positions x_0..x_{N-1}, then their rates.
StateLayout chain_layout(std::size_t n) {
    StateLayout l;
    for (std::size_t j = 0; j < n; ++j) l.append("x" + std::to_string(j), StateKind::position);
    for (std::size_t j = 0; j < n; ++j) l.append("v" + std::to_string(j), StateKind::rate);
    return l;
}

template <typename S>
struct Chain {
    std::size_t n;
    long calls = 0;
    void operator()(const S& x, S& dxdt, double) {
        ++calls;
        for (std::size_t j = 0; j < n; ++j) {
            const double left = j > 0 ? x[j - 1] : 0., right = j + 1 < n ? x[j + 1] : 0.;
            dxdt[j] = x[n + j];
            dxdt[n + j] = left - 2. * x[j] + right;
        }
    }
};

double mode_shape(std::size_t n, std::size_t j, std::size_t m) {  // V_jm, j and m from 0
    const double pi = std::numbers::pi;
    return std::sqrt(2. / static_cast<double>(n + 1)) *
           std::sin(static_cast<double>((j + 1) * (m + 1)) * pi / static_cast<double>(n + 1));
}
double mode_frequency(std::size_t n, std::size_t m) {
    return 2. * std::sin(static_cast<double>(m + 1) * std::numbers::pi /
                         (2. * static_cast<double>(n + 1)));
}

// The start: x_j = 1 + j / n (every mode excited), at rest.
template <typename S>
S chain_start(std::size_t n) {
    S x = StateTraits<S>::zeros(2 * n);
    for (std::size_t j = 0; j < n; ++j) x[j] = 1. + static_cast<double>(j) / static_cast<double>(n);
    return x;
}

template <typename S>
S chain_exact(std::size_t n, const S& x0, double t) {
    S x = StateTraits<S>::zeros(2 * n);
    for (std::size_t m = 0; m < n; ++m) {
        double a = 0;  // the mode's amplitude, V^T x0
        for (std::size_t j = 0; j < n; ++j) a += mode_shape(n, j, m) * x0[j];
        const double w = mode_frequency(n, m);
        for (std::size_t j = 0; j < n; ++j) {
            x[j] += mode_shape(n, j, m) * a * std::cos(w * t);
            x[n + j] -= mode_shape(n, j, m) * a * w * std::sin(w * t);
        }
    }
    return x;
}

template <typename S>
double max_difference(const S& a, const S& b) {
    double d = 0;
    for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::fabs(a[i] - b[i]));
    return d;
}

constexpr double kEnd = 2.;  // [s]: about half a period of the chain's fastest mode

// The error at kEnd after fixed steps of size h, with an adaptive stepper's
// try_step (tolerances so loose that nothing is rejected).
template <typename Stepper>
double fixed_step_error(std::size_t n, double h) {
    using S = typename Stepper::State;
    Stepper stepper(1e3, 1e3, chain_layout(n));
    Chain<S> f{n};
    S x = chain_start<S>(n), dxdt = StateTraits<S>::zeros(2 * n), x1{}, d1{};
    const S x0 = x;
    f(x, dxdt, 0.);
    const long steps = std::lround(kEnd / h);
    for (long i = 0; i < steps; ++i) {
        EXPECT_LE(stepper.try_step(f, x, dxdt, static_cast<double>(i) * h, h, x1, d1), 1.);
        x = x1;
        dxdt = d1;
    }
    return max_difference(x, chain_exact(n, x0, kEnd));
}

template <typename S>
double rk4_error(std::size_t n, double h) {
    BasicRk4Stepper<S> stepper;
    Chain<S> f{n};
    S x = chain_start<S>(n);
    const S x0 = x;
    const long steps = std::lround(kEnd / h);
    for (long i = 0; i < steps; ++i) stepper.do_step(std::ref(f), x, static_cast<double>(i) * h, h);
    return max_difference(x, chain_exact(n, x0, kEnd));
}

// log2 of successive error ratios at h, h/2, h/4; the last, the asymptotic
// one, within 0.3 of the design order (the margin of the model's order tests).
template <typename Error>
void expect_order(Error error, double h, double order, const char* what, std::size_t n) {
    const double e1 = error(h), e2 = error(h / 2), e3 = error(h / 4);
    const double p1 = std::log2(e1 / e2), p2 = std::log2(e2 / e3);
    std::printf("%s, N = %zu: errors %.3e %.3e %.3e, orders %.2f %.2f\n", what, n, e1, e2, e3, p1,
                p2);
    EXPECT_NEAR(p2, order, 0.3) << what << " N = " << n;
    EXPECT_GT(e3, 1e-13) << what << " N = " << n;  // truncation, not rounding
}

template <typename S>
void check_orders(std::size_t n) {
    expect_order([n](double h) { return fixed_step_error<BasicDopri5Stepper<S>>(n, h); }, 0.2, 5.,
                 "dopri5", n);
    expect_order([n](double h) { return fixed_step_error<BasicRos34pw2Stepper<S>>(n, h); }, 0.1, 3.,
                 "ros34pw2", n);
    expect_order([n](double h) { return rk4_error<S>(n, h); }, 0.1, 4., "rk4", n);
}

TEST(IntegratorGenericState, OrdersOnFixedSizeStates) {
    check_orders<std::array<double, 2>>(1);
    check_orders<std::array<double, 6>>(3);
    check_orders<std::array<double, 40>>(20);
}

TEST(IntegratorGenericState, OrdersOnDynamicSizeStates) {
    for (std::size_t n : {1, 3, 20}) check_orders<std::vector<double>>(n);
}

// An adaptive run to kEnd with the steppers' own controllers; the global
// error stays within a small multiple of the tolerance.
template <typename Stepper>
void expect_adaptive_run_within_tolerance(std::size_t n, double tol) {
    using S = typename Stepper::State;
    Stepper stepper(tol, tol, chain_layout(n));
    Chain<S> f{n};
    S x = chain_start<S>(n), dxdt = StateTraits<S>::zeros(2 * n), x1{}, d1{};
    const S x0 = x;
    f(x, dxdt, 0.);
    double t = 0., h = 1e-3;
    long accepted = 0;
    while (t < kEnd && accepted < 100000) {
        h = std::min(h, kEnd - t);
        const double err = stepper.try_step(f, x, dxdt, t, h, x1, d1);
        if (err <= 1.) {
            t = t + h == kEnd || kEnd - (t + h) < 1e-14 ? kEnd : t + h;
            x = x1;
            dxdt = d1;
            ++accepted;
            h = stepper.after_accept(h, err);
        } else {
            h = stepper.after_reject(h, err);
        }
    }
    EXPECT_EQ(t, kEnd);
    EXPECT_LT(max_difference(x, chain_exact(n, x0, kEnd)), 100. * tol) << "N = " << n;
    EXPECT_GT(accepted, 3);
}

template <typename S>
void check_adaptive(std::size_t n) {
    expect_adaptive_run_within_tolerance<BasicDopri5Stepper<S>>(n, 1e-8);
    expect_adaptive_run_within_tolerance<BasicRos34pw2Stepper<S>>(n, 1e-6);
}

TEST(IntegratorGenericState, AdaptiveRunsMeetTheirTolerance) {
    check_adaptive<std::array<double, 2>>(1);
    check_adaptive<std::array<double, 6>>(3);
    check_adaptive<std::array<double, 40>>(20);
    for (std::size_t n : {1, 3, 20}) check_adaptive<std::vector<double>>(n);
}

// One step of h: the dense output is exact at both ends, accurate inside
// (the method's interpolant order), and the stored Segment is the same
// polynomial.
template <typename Stepper>
void expect_dense_output(std::size_t n, double h, double inside) {
    using S = typename Stepper::State;
    Stepper stepper(1e-6, 1e-6, chain_layout(n));
    Chain<S> f{n};
    S x = chain_start<S>(n), dxdt = StateTraits<S>::zeros(2 * n), x1{}, d1{};
    f(x, dxdt, 0.);
    stepper.try_step(f, x, dxdt, 0., h, x1, d1);
    EXPECT_EQ(max_difference(stepper.state_at(0.), x), 0.);
    EXPECT_EQ(max_difference(stepper.state_at(h), x1), 0.);
    const auto segment = stepper.segment();
    double worst = 0, worst_segment = 0;
    for (int i = 1; i < 10; ++i) {
        const double t = h * i / 10.;
        worst = std::max(worst, max_difference(stepper.state_at(t), chain_exact(n, x, t)));
        worst_segment = std::max(worst_segment, max_difference(segment.at(t), stepper.state_at(t)));
    }
    EXPECT_LT(worst, inside) << "N = " << n;
    EXPECT_LT(worst_segment, 1e-14) << "N = " << n;
}

template <typename S>
void check_dense_output(std::size_t n) {
    // dopri5's continuous extension is 4th order: ~ (w h)^5 / 100 locally;
    // ros34pw2's cubic Hermite interpolant ~ (w h)^4 / 384 (w <= 2 rad/s).
    expect_dense_output<BasicDopri5Stepper<S>>(n, 0.05, 1e-8);
    expect_dense_output<BasicRos34pw2Stepper<S>>(n, 0.05, 1e-6);
}

TEST(IntegratorGenericState, DenseOutput) {
    check_dense_output<std::array<double, 2>>(1);
    check_dense_output<std::array<double, 6>>(3);
    check_dense_output<std::array<double, 40>>(20);
    for (std::size_t n : {1, 3, 20}) check_dense_output<std::vector<double>>(n);
}

// The chain started in its slowest mode moves as cos(w_1 t) times the mode:
// every position crosses zero first at pi / (2 w_1). Steps of 0.02 s to
// past the crossing, then the crossing located on the dense output.
template <typename Stepper>
void expect_event_located(std::size_t n, double accuracy) {
    using S = typename Stepper::State;
    Stepper stepper(1e-10, 1e-10, chain_layout(n));
    Chain<S> f{n};
    S x = StateTraits<S>::zeros(2 * n), dxdt = x, x1{}, d1{};
    for (std::size_t j = 0; j < n; ++j) x[j] = mode_shape(n, j, 0);
    f(x, dxdt, 0.);
    const std::size_t watched = n / 2;  // a middle mass
    auto g = [&](const S& s) { return s[watched]; };
    const double crossing = std::numbers::pi / (2. * mode_frequency(n, 0));
    double t = 0.;
    const double h = 0.02;
    for (int i = 0; i < 1000; ++i) {
        stepper.try_step(f, x, dxdt, t, h, x1, d1);
        if (g(x1) <= 0.) break;
        x = x1;
        dxdt = d1;
        t += h;
    }
    ASSERT_LE(g(x1), 0.);
    const SignChange c = locate_state_sign_change([&](double tau) { return stepper.state_at(tau); },
                                                  g, t, t + h, g(x), g(x1), 1e-12);
    EXPECT_LE(c.after - c.before, 1e-12);
    EXPECT_GT(g(stepper.state_at(c.before)), 0.);
    EXPECT_NEAR(c.before, crossing, accuracy) << "N = " << n;
    std::printf("N = %zu: crossing off by %.2e s\n", n, c.before - crossing);
}

template <typename S>
void check_events(std::size_t n) {
    // The dense output's error at h = 0.02 s over the speed there: dopri5's
    // quartic ~ 1e-12 s, ros34pw2's cubic Hermite ~ 1e-8 s (N = 1).
    expect_event_located<BasicDopri5Stepper<S>>(n, 2e-11);
    expect_event_located<BasicRos34pw2Stepper<S>>(n, 1e-7);
}

TEST(IntegratorGenericState, EventLocatedOnTheDenseOutput) {
    check_events<std::array<double, 2>>(1);
    check_events<std::array<double, 6>>(3);
    check_events<std::array<double, 40>>(20);
    for (std::size_t n : {1, 3, 20}) check_events<std::vector<double>>(n);
}

// ---- layout and norm ------------------------------------------------------

TEST(StateLayoutTest, AppendsBlocksAndRefusesBadComponents) {
    StateLayout l = chain_layout(2);
    StateLayout canopy;
    canopy.append("area", StateKind::position, 10.);
    canopy.append("area_rate", StateKind::rate, 100.);
    const std::size_t offset = l.append(canopy, "canopy.");
    EXPECT_EQ(offset, 4u);
    ASSERT_EQ(l.size(), 6u);
    EXPECT_EQ(l[5].name, "canopy.area_rate");
    EXPECT_EQ(l[5].kind, StateKind::rate);
    EXPECT_EQ(l[4].scale, 10.);
    EXPECT_EQ(l.find("canopy.area"), 4u);
    EXPECT_FALSE(l.find("area"));
    EXPECT_THROW(l.append("x0", StateKind::rate), std::invalid_argument);
    EXPECT_THROW(l.append("y", StateKind::rate, 0.), std::invalid_argument);
    EXPECT_THROW(l.append("y", StateKind::rate, -1.), std::invalid_argument);
    EXPECT_THROW(l.append("y", StateKind::rate, HUGE_VAL), std::invalid_argument);
    EXPECT_THROW(l.append(canopy, "canopy."), std::invalid_argument);
    // Appending a layout to itself doubles it under a prefix.
    const std::size_t again = l.append(l, "copy.");
    EXPECT_EQ(again, 6u);
    EXPECT_EQ(l.size(), 12u);
    EXPECT_EQ(l[11].name, "copy.canopy.area_rate");
}

// The norm follows the layout: positions against atol * scale alone, rates
// against atol * scale + rtol max(|a|, |b|); the RMS over the components.
template <typename S>
void check_custom_norm() {
    StateLayout l;
    l.append("angle", StateKind::position);
    l.append("area", StateKind::position, 50.);
    l.append("area_rate", StateKind::rate, 0.5);
    const BasicToleranceNorm<S> norm(1e-3, 1e-6, l);
    EXPECT_EQ(norm.size(), 3u);
    EXPECT_DOUBLE_EQ(norm.scale(0, 1e6, -1e6), 1e-6);
    EXPECT_DOUBLE_EQ(norm.scale(1, 1e6, 1e6), 5e-5);
    EXPECT_DOUBLE_EQ(norm.scale(2, -4., 2.), 0.5e-6 + 4e-3);
    S v = StateTraits<S>::zeros(3), x = v, y = v;
    v[0] = 1e-6;    // one tolerance
    v[1] = 1e-4;    // two
    v[2] = 8.0e-3;  // two: the scale is 0.5e-6 + 1e-3 * 4, x[2] = -4
    v[2] = 2. * (0.5e-6 + 4e-3);
    x[2] = -4.;
    y[2] = 1.;
    EXPECT_NEAR(norm(v, x, y), std::sqrt((1. + 4. + 4.) / 3.), 1e-12);
}

TEST(ToleranceNormTest, FollowsACustomLayout) {
    check_custom_norm<std::array<double, 3>>();
    check_custom_norm<std::vector<double>>();
}

TEST(ToleranceNormTest, RefusesAFixedSizeThatIsNotTheLayouts) {
    EXPECT_THROW((BasicToleranceNorm<std::array<double, 4>>(1e-6, 1e-6, chain_layout(1))),
                 std::invalid_argument);
    EXPECT_THROW((BasicDopri5Stepper<std::array<double, 4>>(1e-6, 1e-6, chain_layout(3))),
                 std::invalid_argument);
    EXPECT_THROW((BasicRos34pw2Stepper<std::array<double, 2>>(1e-6, 1e-6, chain_layout(3))),
                 std::invalid_argument);
}

// A component's scale is the unit its absolute tolerance counts in: a state
// measured in kilometres instead of metres, with scale 1e-3, takes the same
// steps (to rounding) as the one in metres.
TEST(ToleranceNormTest, AScaledComponentStepsAsTheUnscaledOne) {
    using S = std::array<double, 2>;
    StateLayout metres, kilometres;
    metres.append("x", StateKind::position);
    metres.append("v", StateKind::position);
    kilometres.append("x", StateKind::position, 1e-3);
    kilometres.append("v", StateKind::position, 1e-3);
    BasicDopri5Stepper<S> a(0., 1e-6, metres), b(0., 1e-6, kilometres);
    Chain<S> f{1};
    S xa{1., 0.}, xb{1e-3, 0.}, da{}, db{}, xa1{}, da1{}, xb1{}, db1{};
    f(xa, da, 0.);
    f(xb, db, 0.);
    for (double h : {0.5, 0.1, 0.02})
        EXPECT_NEAR(a.try_step(f, xa, da, 0., h, xa1, da1), b.try_step(f, xb, db, 0., h, xb1, db1),
                    1e-9);
}

}  // namespace
}  // namespace paraload
