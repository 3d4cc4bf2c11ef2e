// The reaction control under the adaptive integrators on a mid-run gust
// (data/gust_reaction_control.toml): the pitch rate rides the THEDL
// threshold from about 6 s, the torque switching between full and its
// ramp many times a second, and a switch's state can land a hair on either
// side of the threshold it was stepped to. dopri5 and ros34pw2 must follow
// fixed-step RK4 at a small DT: a missed switch (the torque kept at full
// while the rate goes through zero) drove the rate to +1 deg/s here, and
// to +30 deg/s on other cases, instead of staying near -2 deg/s.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "paraload/dynamics/model.hpp"
#include "paraload/integrate/integrator_settings.hpp"
#include "paraload/io/case/case_file.hpp"
#include "paraload/run/run_control.hpp"

namespace paraload {
namespace {

const std::string kCase =
    std::string(PARALOAD_TEST_DATA) + "/validation/data/gust_reaction_control.toml";
constexpr double kDeg = 180. / 3.14159265358979323846;

struct Band {
    double low = 1e300, high = -1e300;
};

// The pitch rate's range [deg/s] over the accepted states from 3 s on.
Band pitch_rate_band(const Model& m, const IntegratorSettings& s, RunResult* out = nullptr) {
    Band b;
    StepObserver observer{[&](double t, const State& x, const Evaluation&) {
        if (t < 3.) return;
        b.low = std::min(b.low, x.forebody.pitch_rate * kDeg);
        b.high = std::max(b.high, x.forebody.pitch_rate * kDeg);
    }};
    RunResult r = run_case(m, 1, s, &observer);
    EXPECT_NE(r.end_reason, EndReason::numerical_failure)
        << (r.diagnostics.empty() ? "" : r.diagnostics.back().message);
    if (out) *out = std::move(r);
    return b;
}

class ReactionControlGust : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        CaseFile f = read_case_file(kCase);
        ASSERT_EQ(f.runs.size(), 1u);
        run_ = new CaseRun(f.runs.front());
        model_ = new Model(build_model(run_->input, run_->options));
        // RK4 at DT = 0.5 ms: 50 steps over the ramp's DTVC.
        Case fine = run_->input;
        fine.run.step1 = fine.run.step2 = 5e-4;
        fine_model_ = new Model(build_model(fine, run_->options));
        reference_ = pitch_rate_band(*fine_model_, IntegratorSettings::rk4());
    }
    static void TearDownTestSuite() {
        delete fine_model_;
        delete model_;
        delete run_;
    }
    static CaseRun* run_;
    static Model* model_;
    static Model* fine_model_;
    static Band reference_;
};
CaseRun* ReactionControlGust::run_ = nullptr;
Model* ReactionControlGust::model_ = nullptr;
Model* ReactionControlGust::fine_model_ = nullptr;
Band ReactionControlGust::reference_{};

// The adaptive runs' pitch rate within the RK4 run's band, widened by
// 0.15 deg/s for the fixed step's once-a-step switching (RK4 at 0.5 ms
// lies up to 0.08 deg/s beside dopri5 at its default tolerance here).
void expect_within(const Band& got, const Band& ref) {
    constexpr double kSlack = 0.15;
    EXPECT_GE(got.low, ref.low - kSlack);
    EXPECT_LE(got.high, ref.high + kSlack);
}

TEST_F(ReactionControlGust, ReferenceRidesTheThreshold) {
    // The case does what it is for: the rate reaches THEDL and stays near it.
    EXPECT_LT(reference_.low, -2.5);
    EXPECT_LT(reference_.high, 0.5);
}

TEST_F(ReactionControlGust, Dopri5FollowsRk4) {
    RunResult r;
    expect_within(pitch_rate_band(*model_, IntegratorSettings::dopri5(1e-6, 1e-6), &r), reference_);
    // Every switch located: the ramp and full torque alternate while the
    // rate rides the threshold.
    long ramps = 0;
    for (const Event& e : r.events) ramps += e.kind == EventKind::reaction_control_ramp;
    EXPECT_GT(ramps, 20);
}

TEST_F(ReactionControlGust, Ros34pw2FollowsRk4) {
    expect_within(pitch_rate_band(*model_, IntegratorSettings::ros34pw2(1e-6, 1e-6)), reference_);
}

}  // namespace
}  // namespace paraload
