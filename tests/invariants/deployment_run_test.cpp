// The pack's deployment in the model (decelerator.opening.start =
// "pack_release", docs/inflation.md §5), on examples/deployed_main.toml:
// line stretch located where the payout reaches the riser and lines'
// length, the state there the 1973 start's geometry with the riser at its
// unstretched length, Newton's third law between the pack and the forebody
// while the line pays out, the snatch load against the two-mass closed form
// and its convergence as the tolerance shrinks.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "paraload/dynamics/deployment_phase.hpp"
#include "paraload/dynamics/model.hpp"
#include "paraload/input/input_error.hpp"
#include "paraload/io/case/case_file.hpp"
#include "paraload/run/run_control.hpp"
#include "paraload/run/run_summary.hpp"
#include "paraload/study/study_case.hpp"
#include "paraload/tether/riser_kinematics.hpp"
#include "text_file.hpp"

namespace paraload {
namespace {

using paraload::test::read_text;
using paraload::test::replaced;

std::string deployed_case(const std::string& end_time = "6 s") {
    const std::string text =
        read_text(std::string(PARALOAD_TEST_DATA) + "/../examples/deployed_main.toml");
    return replaced(text, "end_time = \"50 s\"", "end_time = \"" + end_time + "\"");
}

IntegratorSettings dopri5(double tol) {
    IntegratorSettings s;
    s.method = IntegrationMethod::dopri5;
    s.rtol = tol;
    s.atol = tol;
    return s;
}

struct Step {
    double t;
    State state;
    Evaluation e;
};

struct Outcome {
    Model model;
    RunResult result;
    RunSummary summary;
    std::vector<Step> steps;
};

Outcome run(const std::string& text, const IntegratorSettings& settings,
            void (*options)(ModelOptions&) = nullptr) {
    const CaseFile f = parse_case_toml(text, "deployed.toml");
    ModelOptions o = f.runs.front().options;
    if (options) options(o);
    Outcome r{build_model(f.runs.front().input, o), {}, {}, {}};
    SummaryRecorder summary(r.model);
    StepObserver obs;
    obs.on_step = [&](double t, const State& s, const Evaluation& e) {
        r.steps.push_back({t, s, e});
        summary.on_step(t, s, e);
    };
    r.result = run_case(r.model, 1, settings, &obs);
    r.summary = summary.finish(r.result, 0.);
    return r;
}

const Event* line_stretch(const RunResult& r) {
    for (const Event& e : r.events)
        if (e.description.starts_with("line stretch")) return &e;
    return nullptr;
}

double payout(const Model& m, const State& s) {
    const AttachPoint a = attach_kinematics(m, s.forebody).point;
    return std::hypot(s.decelerator.x - a.x, s.decelerator.z - a.z);
}

// The line's angle, pack to attach point.
double line_angle(const Model& m, const State& s) {
    const AttachPoint a = attach_kinematics(m, s.forebody).point;
    return std::atan2(a.z - s.decelerator.z, a.x - s.decelerator.x);
}

TEST(DeploymentRun, LineStretchIsLocatedWhereThePayoutReachesTheLines) {
    const Outcome r = run(deployed_case(), dopri5(1e-9));
    ASSERT_EQ(r.result.end_reason, EndReason::end_time);
    ASSERT_TRUE(r.model.deployment.has_value());
    const Event* ls = line_stretch(r.result);
    ASSERT_NE(ls, nullptr);
    EXPECT_TRUE(ls->located);
    // The last deploying state is the event's (the run restarts from it).
    const Step* at = nullptr;
    for (const Step& st : r.steps)
        if (st.e.deployment.active) at = &st;
    ASSERT_NE(at, nullptr);
    EXPECT_NEAR(at->t, ls->time, 1e-9);
    const double length = r.model.deployment->line_length;
    // Located to the event tolerance: the payout rate (~47 m/s) times 1e-9 s.
    EXPECT_NEAR(payout(r.model, at->state), length, 1e-6);
    // The pack has paid out every line: its mass is the canopy's.
    EXPECT_NEAR(at->e.deployment.pack_mass, r.model.input.decelerator.mass, 1e-6);
    // The decelerator's pitch has followed the line's direction (the
    // offset is the confluence point's angle off the axis).
    const State& s = at->state;
    EXPECT_NEAR(s.decelerator.pitch, line_angle(r.model, s) + r.model.deployment_pitch_offset,
                1e-7);
    // So the riser, from the unstretched bridle's confluence point, is at
    // its unstretched length: the 1973 start's geometry.
    const Attitudes att{std::sin(s.forebody.pitch), std::cos(s.forebody.pitch),
                        std::sin(s.decelerator.pitch), std::cos(s.decelerator.pitch)};
    const RiserKinematics k = riser_vector(s, att, r.model.reference.ends);
    EXPECT_NEAR(k.LT, r.model.input.riser.length, 1e-6);
    // The opening's first stage starts at line stretch (no extraction time).
    ASSERT_FALSE(r.summary.phases.empty());
    EXPECT_EQ(r.summary.phases.front().name, "deploying");
    ASSERT_GE(r.summary.phases.size(), 2u);
    EXPECT_EQ(r.summary.phases[1].name, "reefed stage 1");
    EXPECT_DOUBLE_EQ(r.summary.phases[1].start, ls->time);
}

TEST(DeploymentRun, ThePackAndTheForebodyExchangeOnlyTheLinesPull) {
    // Without the lines' mass the line's pull is internal: the two bodies'
    // momentum changes only by their weights and air forces, at every state
    // of the deployment (a sign or lever error in the pull breaks it).
    const std::string text =
        replaced(deployed_case("2 s"), "line_mass_per_length = \"0.02 slug/ft\"",
                 "line_mass_per_length = \"0 kg/m\"");
    const Outcome r = run(text, dopri5(1e-8));
    const Forebody& fb = r.model.input.forebody;
    ASSERT_EQ(fb.cg_axial, 0.);
    ASSERT_EQ(fb.cg_lateral, 0.);
    const Deployment& d = *r.model.deployment;
    int checked = 0;
    for (const Step& s : r.steps) {
        if (!s.e.deployment.active) continue;
        const Evaluation& e = s.e;
        const double mf = fb.mass, mp = e.deployment.pack_mass;
        // The pack's drag, from its airspeed.
        const double vx = s.state.decelerator.x_rate - e.gust, vz = s.state.decelerator.z_rate;
        const double rho =
            r.model.options.decelerator_density_local ? e.decel_air.density : e.air.density;
        const double q = 0.5 * rho * std::hypot(vx, vz);
        const double drag = q * (d.pack_drag_area + d.pilot_drag_area);
        const double fx = e.forebody_forces.x - drag * vx;
        const double fz = e.forebody_forces.z - drag * vz - mf * e.gravity - mp * e.decel_gravity;
        const double px = mf * e.acceleration.forebody.x + mp * e.acceleration.decelerator.x;
        const double pz = mf * e.acceleration.forebody.z + mp * e.acceleration.decelerator.z;
        const double scale = mf * e.gravity;
        EXPECT_NEAR(px, fx, 1e-9 * scale) << "t = " << s.t;
        EXPECT_NEAR(pz, fz, 1e-9 * scale) << "t = " << s.t;
        // And the pull is there: the line's tension is at least the brake.
        EXPECT_GE(e.deployment.line_tension, d.brake_force);
        ++checked;
    }
    EXPECT_GT(checked, 10);
}

TEST(DeploymentRun, TheSnatchLoadIsTheTwoMassClosedForms) {
    // Rigid bridle legs and suspension lines: the riser (the model's K, C)
    // is the spring between the forebody and the canopy, from the instant it
    // is taut. Both bodies' pitch inertias are made huge: the riser pulls
    // from bridle attach point 1, off both bodies' axes, and the closed form
    // has no rotation.
    std::string text = replaced(deployed_case("4 s"), "pitch_inertia = \"1.8e7 slug*ft^2\"",
                                "pitch_inertia = \"1e12 kg*m^2\"");
    text =
        replaced(text, "pitch_inertia = \"418000 slug*ft^2\"", "pitch_inertia = \"1e12 kg*m^2\"");
    const Outcome r = run(text, dopri5(1e-9), [](ModelOptions& o) {
        o.rigid_bridle_legs = true;
        o.elastic_suspension_lines = false;
    });
    ASSERT_TRUE(r.summary.snatch.present);
    const Event* ls = line_stretch(r.result);
    ASSERT_NE(ls, nullptr);
    EXPECT_DOUBLE_EQ(r.summary.snatch.line_stretch_time, ls->time);
    // The first state with the riser taut after line stretch.
    const Step* taut = nullptr;
    for (const Step& st : r.steps)
        if (!st.e.deployment.active && st.t > ls->time && st.e.tether.tension > 0.) {
            taut = &st;
            break;
        }
    ASSERT_NE(taut, nullptr);
    const Evaluation& e = taut->e;
    const double m1 = r.model.input.forebody.mass;
    const double m2 = e.decel_mass;
    const SnatchEstimate est = snatch_estimate(m1, m2, e.tether.riser.LTD, e.tether.stiffness,
                                               r.model.input.riser.damping);
    // The closed form has no drag, weight or turning riser over the 0.08 s
    // to the peak; their relative acceleration (~10 m/s^2: 0.8 m/s of the
    // 47 m/s separation speed) and the riser's turn are worth ~2 % of the
    // peak: 3 %. The canopy starts to fill at line stretch, and its growing
    // drag holds the riser stretched a little longer: 5 % on the time.
    EXPECT_NEAR(r.summary.snatch.peak_tension, est.peak_tension, 0.03 * est.peak_tension);
    EXPECT_NEAR(r.summary.snatch.peak_time - taut->t, est.time_to_peak, 0.05 * est.time_to_peak);
    // The snatch is the first peak, not the inflation's later loads.
    EXPECT_LT(r.summary.snatch.peak_time, taut->t + 2 * est.time_to_peak);
}

TEST(DeploymentRun, TheSnatchLoadConvergesAsTheToleranceShrinks) {
    const Outcome coarse = run(deployed_case("4 s"), dopri5(1e-7));
    const Outcome fine = run(deployed_case("4 s"), dopri5(1e-10));
    ASSERT_TRUE(coarse.summary.snatch.present && fine.summary.snatch.present);
    const SnatchSummary& a = coarse.summary.snatch;
    const SnatchSummary& b = fine.summary.snatch;
    EXPECT_NEAR(a.line_stretch_time, b.line_stretch_time, 1e-7);
    // The peak over accepted states: the steps near it are ~1 ms long.
    EXPECT_NEAR(a.peak_tension, b.peak_tension, 2e-3 * b.peak_tension);
}

TEST(DeploymentRun, APackReleasedBeyondLineStretchIsRefused) {
    // The payout at line stretch is the model's (the riser and the
    // confluence point's reach): the reader cannot check it, the model does.
    const std::string text =
        replaced(deployed_case(), "initial_payout = \"3 ft\"", "initial_payout = \"400 ft\"");
    const CaseFile f = parse_case_toml(text, "deployed.toml");
    try {
        (void)build_model(f.runs.front().input, f.runs.front().options);
        FAIL() << "built";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("decelerator.opening.initial_payout: expected less than the payout at "
                         "line stretch, 83.3551 m"),
                  std::string::npos)
            << m;
    }
}

TEST(DeploymentRun, ADeploymentInputIsDispersedOnlyFromThePacksRelease) {
    // At line stretch the deployment's inputs do not act: refused by path,
    // as the case reader refuses the keys.
    const std::string dispersion =
        "\n[dispersions.\"decelerator.opening.brake_force\"]\ndistribution = \"uniform\"\n"
        "lower = \"100 lbf\"\nupper = \"900 lbf\"\n";
    const std::string reefed =
        read_text(std::string(PARALOAD_TEST_DATA) + "/../examples/reefed_main.toml");
    try {
        (void)study::read_study_case(reefed + dispersion, "reefed.toml");
        FAIL() << "read";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("decelerator.opening.start = \"pack_release\""),
                  std::string::npos)
            << e.what();
    }
    // From the pack's release it is an input like any other.
    const study::StudyCase c = study::read_study_case(deployed_case() + dispersion, "d.toml");
    ASSERT_EQ(c.dispersions.inputs.size(), 1u);
    EXPECT_EQ(c.dispersions.inputs.front().path, "decelerator.opening.brake_force");
}

TEST(DeploymentRun, RunsUnderRk4AndTheListingsCallSequence) {
    // The fixed step finds line stretch at the first step past it.
    IntegratorSettings rk4;
    rk4.method = IntegrationMethod::rk4;
    const Outcome r = run(deployed_case("4 s"), rk4);
    ASSERT_EQ(r.result.end_reason, EndReason::end_time);
    const Event* ls = line_stretch(r.result);
    ASSERT_NE(ls, nullptr);
    const Outcome ref = run(deployed_case("4 s"), dopri5(1e-9));
    EXPECT_NEAR(ls->time, line_stretch(ref.result)->time, 0.025);
    EXPECT_NEAR(r.summary.snatch.peak_tension, ref.summary.snatch.peak_tension,
                0.1 * ref.summary.snatch.peak_tension);
}

}  // namespace
}  // namespace paraload
