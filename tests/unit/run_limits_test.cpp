// What ends a run besides its end conditions (run/run_limits.hpp), under
// both drivers: a stop request, the evaluation budget, a state beyond the
// physical bounds; and the RK4 instability warning marked unreliable.
#include <gtest/gtest.h>

#include <atomic>
#include <string>

#include "paraload/dynamics/model.hpp"
#include "paraload/integrate/integrator_settings.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/run/run_control.hpp"
#include "paraload/run/run_limits.hpp"

namespace paraload {
namespace {

const std::string kSample = std::string(PARALOAD_TEST_DATA) + "/validation/data/sample.deck";

Case sample_case() {
    return read_deck_file(kSample).runs.front();
}

const Diagnostic* find(const RunResult& r, const std::string& code) {
    for (const Diagnostic& d : r.diagnostics)
        if (d.code == code) return &d;
    return nullptr;
}

class RunLimits : public ::testing::TestWithParam<IntegrationMethod> {
  protected:
    IntegratorSettings settings() const {
        switch (GetParam()) {
            case IntegrationMethod::rk4:
                return IntegratorSettings::rk4();
            case IntegrationMethod::dopri5:
                return IntegratorSettings::dopri5(1e-6, 1e-6);
            case IntegrationMethod::ros34pw2:
                return IntegratorSettings::ros34pw2(1e-6, 1e-6);
        }
        return {};
    }
    Model model() const { return build_model(sample_case(), ModelOptions::manual()); }
};

TEST_P(RunLimits, StopRequestEndsTheRunAtItsNextStep) {
    const Model m = model();
    std::atomic<bool> stop{false};
    IntegratorSettings s = settings();
    s.stop_request = &stop;
    double last = 0;
    StepObserver observer{[&](double t, const State&, const Evaluation&) {
        last = t;
        if (t >= 1.) stop = true;
    }};
    const RunResult r = run_case(m, 1, s, &observer);
    EXPECT_EQ(r.end_reason, EndReason::interrupted);
    EXPECT_GE(last, 1.);
    EXPECT_LT(last, 1.5);
    // Everything up to the stop is kept: the rows to 1 s (every 0.05 s).
    ASSERT_FALSE(r.blocks.empty());
    EXPECT_GE(r.blocks.back().time, 0.95);
    const Diagnostic* d = find(r, "interrupted");
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(d->severity, Diagnostic::Severity::warning);
}

TEST_P(RunLimits, EvaluationBudgetIsANumericalFailureNamingTheTime) {
    const Model m = model();
    IntegratorSettings s = settings();
    s.max_evaluations = 400;
    const RunResult r = run_case(m, 1, s);
    EXPECT_EQ(r.end_reason, EndReason::numerical_failure);
    const Diagnostic* d = find(r, "evaluation-budget");
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(d->severity, Diagnostic::Severity::fatal);
    EXPECT_NE(d->message.find("numerical failure at T = "), std::string::npos) << d->message;
    EXPECT_NE(d->message.find("400"), std::string::npos) << d->message;
    // At most one step's evaluations past the budget.
    EXPECT_LE(r.rhs_evaluations, 400 + 40);
}

TEST_P(RunLimits, DefaultBudgetLetsTheSampleRun) {
    const RunResult r = run_case(model(), 1, settings());
    EXPECT_EQ(r.end_reason, EndReason::end_time);
    EXPECT_EQ(find(r, "evaluation-budget"), nullptr);
}

INSTANTIATE_TEST_SUITE_P(Drivers, RunLimits,
                         ::testing::Values(IntegrationMethod::rk4, IntegrationMethod::dopri5,
                                           IntegrationMethod::ros34pw2));

TEST(RunLimitsBounds, NamesTheFirstQuantityPastTheBounds) {
    State s{};
    Evaluation e{};
    EXPECT_EQ(run_internal::out_of_bounds(s, e), "");
    s.forebody.z = -1.5e15;
    EXPECT_EQ(run_internal::out_of_bounds(s, e).rfind("Z = ", 0), 0u);
    s.forebody.z = 6096;
    e.tether.tension = 1e35;
    EXPECT_EQ(run_internal::out_of_bounds(s, e).rfind("TENS = ", 0), 0u);
}

// RK4 at DT = 0.15 s on the sample: past its stability limit, kept going
// under `warn`, the riser's mode grows until a state leaves the bounds.
TEST(RunLimitsBounds, DivergingRk4StopsAtTheBoundsAndItsWarningIsUnreliable) {
    Case c = sample_case();
    c.run.step1 = 0.15;
    const Model m = build_model(c, ModelOptions::listing_1973());
    const RunResult r =
        run_case(m, 1, IntegratorSettings::rk4(IntegratorSettings::Rk4Stability::warn));
    const Diagnostic* warning = find(r, "rk4-unstable");
    ASSERT_NE(warning, nullptr);
    EXPECT_TRUE(warning->unreliable);
    EXPECT_EQ(r.end_reason, EndReason::numerical_failure);
    const Diagnostic* fatal = find(r, "state-out-of-bounds");
    ASSERT_NE(fatal, nullptr) << r.diagnostics.back().message;
    for (const PrintRecord& b : r.blocks) EXPECT_GT(b.altitude, -1e9);
}

}  // namespace
}  // namespace paraload
