// The model's state with states of another component appended: the model's
// 12-state layout, and the sample deck (manual equations) integrated as a
// 14-component state, the model's 12 and a decoupled oscillator y'' = -y of
// two more, against the 12-state run.
//
// At the same steps the model's part comes out bit for bit the same under
// dopri5, classical RK4 and ros34pw2, fixed or dynamic size: every stage
// is per component, and ros34pw2's W matrix is block diagonal (the
// differenced Jacobian's cross terms are exact zeros), so its LU and solves
// do the 12-state operations on the model's rows. Under step-size control
// the steps themselves differ: the error norm is the RMS over all the
// components, so the extra states take part in choosing the step, as their
// own accuracy needs; there the model's part agrees to the tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "adaptive_run_cases.hpp"
#include "paraload/dynamics/equations_of_motion.hpp"
#include "paraload/dynamics/initial_state.hpp"
#include "paraload/integrate/classical_rk4.hpp"
#include "paraload/integrate/dopri5_stepper.hpp"
#include "paraload/integrate/ros34pw2_stepper.hpp"
#include "paraload/integrate/state_vector.hpp"

namespace paraload::test {
namespace {

TEST(ModelStateLayout, NamesPacksOrderAndKinds) {
    const StateLayout& l = model_state_layout();
    ASSERT_EQ(l.size(), StateVector{}.size());
    State s;
    s.forebody = {1, 2, 3, 4, 5, 6};
    s.decelerator = {7, 8, 9, 10, 11, 12};
    const StateVector v = pack(s);
    const auto at = [&](const char* name) { return v[l.find(name).value()]; };
    EXPECT_EQ(at("forebody.x"), s.forebody.x);
    EXPECT_EQ(at("forebody.z"), s.forebody.z);
    EXPECT_EQ(at("forebody.pitch"), s.forebody.pitch);
    EXPECT_EQ(at("forebody.pitch_rate"), s.forebody.pitch_rate);
    EXPECT_EQ(at("decelerator.z"), s.decelerator.z);
    EXPECT_EQ(at("decelerator.x_rate"), s.decelerator.x_rate);
    EXPECT_EQ(at("decelerator.pitch_rate"), s.decelerator.pitch_rate);
    for (std::size_t i = 0; i < l.size(); ++i) {
        // the coordinates (an arbitrary origin) against atol alone
        const bool rate = l[i].name.find("_rate") != std::string::npos;
        EXPECT_EQ(l[i].kind, rate ? StateKind::rate : StateKind::position) << l[i].name;
        EXPECT_EQ(l[i].scale, 1.) << l[i].name;
    }
}

StateLayout extended_layout() {
    StateLayout extra;
    extra.append("y", StateKind::position);
    extra.append("y_rate", StateKind::rate);
    StateLayout l = model_state_layout();
    EXPECT_EQ(l.append(extra, "extra."), 12u);
    return l;
}

// The model's right-hand side on the first 12 components, y'' = -y on the
// last two.
struct Model12 {
    const Model& m;
    void operator()(const StateVector& x, StateVector& dxdt, double t) const {
        Evaluation e{};
        evaluate(m, t, unpack(x), ReactionControlState{}, e);
        dxdt = derivative(unpack(x), e.acceleration);
    }
};
template <typename S>
struct Model14 {
    const Model& m;
    void operator()(const S& x, S& dxdt, double t) const {
        StateVector x12{}, d12{};
        std::copy_n(x.begin(), 12, x12.begin());
        Model12{m}(x12, d12, t);
        std::copy_n(d12.begin(), 12, dxdt.begin());
        dxdt[12] = x[13];
        dxdt[13] = -x[12];
    }
};

template <typename S>
S extend(const StateVector& x) {
    S y = StateTraits<S>::zeros(14);
    std::copy_n(x.begin(), 12, y.begin());
    y[12] = 1.;
    return y;
}

template <typename S>
bool model_part_identical(const StateVector& x12, const S& x14) {
    for (std::size_t i = 0; i < 12; ++i)
        if (x12[i] != x14[i]) return false;
    return true;
}

constexpr double kStep = 0.005;  // [s]
constexpr int kSteps = 60;       // past the riser's first peak of the sample

// The same fixed steps with an adaptive stepper's try_step, 12 against 14.
template <typename Basic, typename Stepper12, typename... Age>
void expect_fixed_steps_identical(const Model& m, Age... age) {
    using S = typename Basic::State;
    Stepper12 a(1e3, 1e3, age...);
    Basic b(1e3, 1e3, extended_layout(), age...);
    Model12 f12{m};
    Model14<S> f14{m};
    StateVector x = pack(initial_state(m)), dx{}, x1{}, d1{};
    S y = extend<S>(x), dy = StateTraits<S>::zeros(14), y1{}, e1{};
    const double t0 = m.input.run.start_time;
    f12(x, dx, t0);
    f14(y, dy, t0);
    for (int i = 0; i < kSteps; ++i) {
        const double t = t0 + i * kStep;
        a.try_step(f12, x, dx, t, kStep, x1, d1);
        b.try_step(f14, y, dy, t, kStep, y1, e1);
        x = x1, dx = d1, y = y1, dy = e1;
        ASSERT_TRUE(model_part_identical(x, y)) << "step " << i;
        ASSERT_TRUE(model_part_identical(dx, dy)) << "step " << i;
    }
    EXPECT_NEAR(y[12], std::cos(kSteps * kStep), 1e-6);
}

TEST(ExtendedState, FixedStepsGiveTheModelsPartBitForBit) {
    const Model m = manual_model(sample_deck_case());
    expect_fixed_steps_identical<BasicDopri5Stepper<std::array<double, 14>>, Dopri5Stepper>(m);
    expect_fixed_steps_identical<BasicDopri5Stepper<std::vector<double>>, Dopri5Stepper>(m);
    expect_fixed_steps_identical<BasicRos34pw2Stepper<std::array<double, 14>>, Ros34pw2Stepper>(m,
                                                                                                4L);
    expect_fixed_steps_identical<BasicRos34pw2Stepper<std::vector<double>>, Ros34pw2Stepper>(m, 4L);
}

template <typename S>
void expect_rk4_identical(const Model& m) {
    Rk4Stepper a;
    BasicRk4Stepper<S> b;
    Model12 f12{m};
    Model14<S> f14{m};
    StateVector x = pack(initial_state(m));
    S y = extend<S>(x);
    const double t0 = m.input.run.start_time;
    for (int i = 0; i < kSteps; ++i) {
        a.do_step(f12, x, t0 + i * kStep, kStep);
        b.do_step(f14, y, t0 + i * kStep, kStep);
        ASSERT_TRUE(model_part_identical(x, y)) << "step " << i;
    }
}

TEST(ExtendedState, ClassicalRk4GivesTheModelsPartBitForBit) {
    const Model m = manual_model(sample_deck_case());
    expect_rk4_identical<std::array<double, 14>>(m);
    expect_rk4_identical<std::vector<double>>(m);
}

// Under step-size control: the model's part to the tolerance, not the bits.
TEST(ExtendedState, AdaptiveStepsAgreeToTheTolerance) {
    const Model m = manual_model(sample_deck_case());
    using S = std::array<double, 14>;
    constexpr double kTol = 1e-9, kEnd = 0.3;
    auto run = [&](auto& stepper, auto& f, auto x) {
        auto dx = x, x1 = x, d1 = x;
        double t = m.input.run.start_time, h = 1e-4;
        f(x, dx, t);
        while (t < kEnd) {
            h = std::min(h, kEnd - t);
            const double err = stepper.try_step(f, x, dx, t, h, x1, d1);
            if (err <= 1.) {
                t = kEnd - (t + h) < 1e-12 ? kEnd : t + h;
                x = x1, dx = d1;
                h = stepper.after_accept(h, err);
            } else {
                h = stepper.after_reject(h, err);
            }
        }
        return x;
    };
    Dopri5Stepper a(kTol, kTol);
    BasicDopri5Stepper<S> b(kTol, kTol, extended_layout());
    Model12 f12{m};
    Model14<S> f14{m};
    const StateVector x0 = pack(initial_state(m));
    const StateVector x = run(a, f12, x0);
    const S y = run(b, f14, extend<S>(x0));
    EXPECT_FALSE(model_part_identical(x, y));  // other steps (see the top)
    for (std::size_t i = 0; i < 12; ++i)
        EXPECT_NEAR(x[i], y[i], 1e-6 * std::max(1., std::fabs(x[i]))) << i;
}

}  // namespace
}  // namespace paraload::test
