// The rank-one Newton step of the converged bridle solve, and what it does
// to the solve: the same fixed point as the plain iteration, in fewer passes.
#include "paraload/tether/stretch_newton_step.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "paraload/dynamics/equations_of_motion.hpp"
#include "paraload/dynamics/initial_state.hpp"
#include "paraload/dynamics/model.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/run/run_control.hpp"

namespace paraload {
namespace {

TEST(StretchNewtonStep, SolvesTheRankOneLinearMapInOneStep) {
    // G(u) = K (d - q . u) h with h_i = q_i / KH_i: the step from any u
    // lands on the fixed point u* = K d h / (1 + K q . h).
    const double k = 5.5e5, d = 3.2, q1 = 0.8, q2 = 0.35, kh1 = 1.46e6, kh2 = 5.84e6;
    const Eigen::Vector2d h(q1 / kh1, q2 / kh2);
    auto g = [&](const Eigen::Vector2d& u) { return (k * (d - q1 * u.x() - q2 * u.y())) * h; };
    const Eigen::Vector2d fixed = (k * d / (1. + k * (q1 * h.x() + q2 * h.y()))) * h;
    for (const Eigen::Vector2d& u : {Eigen::Vector2d(0., 0.), Eigen::Vector2d(1.3, -0.2)}) {
        const Eigen::Vector2d next = u + stretch_newton_step(g(u) - u, k, q1, q2, kh1, kh2);
        EXPECT_NEAR(next.x(), fixed.x(), 1e-14);
        EXPECT_NEAR(next.y(), fixed.y(), 1e-14);
    }
    // The plain image from zero is off by the factor 1 + K q . h.
    EXPECT_GT(g(Eigen::Vector2d::Zero()).x(), 1.2 * fixed.x());
}

Model sample_manual() {
    return build_model(read_deck_file(PARALOAD_TEST_DATA "/validation/data/sample.deck").runs.at(0),
                       ModelOptions::manual());
}

Attitudes attitudes_of(const State& s) {
    return {std::sin(s.forebody.pitch), std::cos(s.forebody.pitch), std::sin(s.decelerator.pitch),
            std::cos(s.decelerator.pitch)};
}

// The sample's states at its first steps and around the peak (T = 2.1 s).
std::vector<State> sample_states(const Model& m) {
    std::vector<State> states;
    StepObserver observer;
    observer.on_step = [&](double t, const State& s, const Evaluation&) {
        if (t < 0.1 || (t > 1.9 && t < 2.3) || std::fmod(t, 1.) < 1e-9) states.push_back(s);
    };
    Case c = m.input;
    c.run.end_time = 5.;
    run_case(build_model(c, m.options), 1, &observer);
    return states;
}

TEST(ConvergedBridleNewtonStart, SameFixedPointAsThePlainIterationInFewerPasses) {
    const Model m = sample_manual();
    IterationPolicy plain = IterationPolicy::converged();
    plain.newton_start = false;
    const std::vector<State> states = sample_states(m);
    ASSERT_GT(states.size(), 10u);
    int passes_newton = 0, passes_plain = 0;
    for (const State& s : states) {
        TetherMemory a = m.reference, b = m.reference;
        const TetherSolution n =
            solve_tether(m.tether, s, attitudes_of(s), a, IterationPolicy::converged(), nullptr);
        const TetherSolution p = solve_tether(m.tether, s, attitudes_of(s), b, plain, nullptr);
        ASSERT_TRUE(n.converged);
        ASSERT_TRUE(p.converged);
        EXPECT_EQ(n.configuration, p.configuration);
        // Both within the 1e-9 m of the stretch's fixed point: the confluence
        // point within 2e-9 m, the riser's length too, and the tension within
        // K times that.
        EXPECT_NEAR(n.ends.ABAR, p.ends.ABAR, 2e-9);
        EXPECT_NEAR(n.ends.BBAR, p.ends.BBAR, 2e-9);
        EXPECT_NEAR(n.riser.LT, p.riser.LT, 2e-9);
        EXPECT_NEAR(n.tension, p.tension, 2e-9 * n.stiffness);
        EXPECT_NEAR(pull_off_angle(n), pull_off_angle(p), 1e-9);
        EXPECT_LE(n.passes, p.passes);
        passes_newton += n.passes;
        passes_plain += p.passes;
    }
    // 3 to 5 passes against 4 to 6.
    EXPECT_LE(passes_newton, passes_plain - static_cast<int>(states.size()) * 3 / 4);
}

TEST(ConvergedBridleNewtonStart, PassesAtTheBenchmarksStates) {
    const Model m = sample_manual();
    const State start = initial_state(m);
    TetherMemory a = m.reference;
    EXPECT_EQ(
        solve_tether(m.tether, start, attitudes_of(start), a, IterationPolicy::converged(), nullptr)
            .passes,
        3);
    const std::vector<State> states = sample_states(m);
    int most = 0;
    for (const State& s : states) {
        TetherMemory b = m.reference;
        most = std::max(most, solve_tether(m.tether, s, attitudes_of(s), b,
                                           IterationPolicy::converged(), nullptr)
                                  .passes);
    }
    EXPECT_LE(most, 5);
}

}  // namespace
}  // namespace paraload
