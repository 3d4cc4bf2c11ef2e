// A stretch along the axis: forebody, bridle confluence point, riser and
// decelerator in one vertical line, no c.g. offset, no rotation. In uniform
// gravity the pair falls together and the riser length obeys
//   s'' = -K (1/M + 1/MPT) s + const,   MPT = MP + MA,
// a pure spring-mass oscillation at omega = sqrt(K (M + MPT) / (M MPT)).
//
// Pure free fall would oscillate about zero stretch, i.e. go slack half the
// time. The decelerator's added mass MA (inertia without weight) makes it
// fall slower than the forebody, which gives a static stretch of
// M g MA / ((M + MPT) K) = 0.094 m that keeps the riser taut.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "test_cases.hpp"

namespace paraload::test {
namespace {

constexpr double kRunTime = 5.;  // [s]: ~6.6 periods

struct OscillationRun {
    double period = 0;  // from the upward crossings of LT about its mean [s]
    std::size_t crossings = 0;
    double stiffness = 0;            // evaluation.tether.stiffness, mean over the run [N/m]
    double stiffness_spread = 0;     // (max - min) / mean
    double bridle_longitudinal = 0;  // KBL of the unstretched bridle [N/m]
    double forebody_mass = 0, decel_mass = 0, decel_real_mass = 0, decel_added_mass = 0;
    double min_stretch = 1e300;
    double max_pitch_rate = 0;  // either body [rad/s]
    long not_two_legged = 0;
    EndReason end = EndReason::numerical_failure;
};

OscillationRun run_oscillation(const ModelOptions& equations, bool rigid_legs) {
    SpringMassSpec spec;
    spec.decel_added_mass = 200.;
    spec.leg_stiffness = 1.0e6;  // KBL = 2 cos^2(sigma) KH = 1.11e6 N/m, 70 x 2 KS
    spec.step = 1. / 512.;
    spec.end_time = kRunTime;
    Case c = spring_mass_case(spec);
    Motion motion;  // riser straight up from the forebody, both axes along it
    motion.riser_direction = std::numbers::pi / 2;
    motion.separation_rate = 0.2;  // V != VP: the bodies start moving apart
    set_motion(c, motion);
    ModelOptions o = idealised(equations);
    o.rigid_bridle_legs = rigid_legs;
    const Model m = build_model(c, o);
    const Recording r = record_run(m, kRunTime);

    OscillationRun out;
    out.end = r.result.end_reason;
    out.forebody_mass = c.forebody.mass;
    out.decel_real_mass = c.decelerator.mass;
    out.decel_added_mass = spec.decel_added_mass;
    out.bridle_longitudinal = m.bridle_stiffness.longitudinal;
    if (r.samples.size() < 2) return out;
    out.decel_mass = r.samples.front().evaluation.decel_mass;
    double mean = 0, kmin = 1e300, kmax = 0;
    for (const Sample& s : r.samples) {
        const Evaluation& e = s.evaluation;
        mean += e.tether.riser.LT;
        out.stiffness += e.tether.stiffness;
        kmin = std::min(kmin, e.tether.stiffness);
        kmax = std::max(kmax, e.tether.stiffness);
        out.min_stretch = std::min(out.min_stretch, stretch(e));
        out.max_pitch_rate = std::max({out.max_pitch_rate, std::fabs(s.state.forebody.pitch_rate),
                                       std::fabs(s.state.decelerator.pitch_rate)});
        if (e.tether.configuration != BridleConfiguration::both_legs) ++out.not_two_legged;
    }
    mean /= static_cast<double>(r.samples.size());
    out.stiffness /= static_cast<double>(r.samples.size());
    out.stiffness_spread = (kmax - kmin) / out.stiffness;
    // Upward crossings, linearly interpolated between steps. Successive
    // upward crossings are one period apart whatever the level, so the
    // mean's own error (not a whole number of periods) cancels.
    std::vector<double> up;
    for (std::size_t i = 1; i < r.samples.size(); ++i) {
        const double a = r.samples[i - 1].evaluation.tether.riser.LT - mean;
        const double b = r.samples[i].evaluation.tether.riser.LT - mean;
        if (a < 0. && b >= 0.)
            up.push_back(r.samples[i - 1].t +
                         (r.samples[i].t - r.samples[i - 1].t) * (-a / (b - a)));
    }
    out.crossings = up.size();
    if (up.size() >= 2) out.period = (up.back() - up.front()) / static_cast<double>(up.size() - 1);
    return out;
}

double spring_mass_period(double k, double m, double mp) {
    return 2. * std::numbers::pi / std::sqrt(k * (m + mp) / (m * mp));
}

void check_common(const OscillationRun& r, const char* name) {
    ASSERT_EQ(r.end, EndReason::end_time) << name;
    ASSERT_GE(r.crossings, 5u) << name;
    // A slack riser would be no spring-mass system at all.
    ASSERT_GT(r.min_stretch, 0.) << name;
    ASSERT_EQ(r.not_two_legged, 0) << name;
    // The inertia of the decelerator includes its added mass.
    ASSERT_DOUBLE_EQ(r.decel_mass, r.decel_real_mass + r.decel_added_mass) << name;
    // Collinear: nothing rotates. The listing's rounded degree factor tilts
    // the two axes by ~1e-6 rad relative to each other, hence not exactly 0.
    EXPECT_LT(r.max_pitch_rate, 1e-4) << name;
}

void check_rigid_legs(const ModelOptions& equations, const char* name) {
    const OscillationRun r = run_oscillation(equations, true);
    check_common(r, name);
    // Rigid legs: K = 2 KS, the same at every call.
    EXPECT_DOUBLE_EQ(r.stiffness, 2. * SpringMassSpec{}.line_stiffness) << name;
    EXPECT_EQ(r.stiffness_spread, 0.) << name;
    const double theory = spring_mass_period(r.stiffness, r.forebody_mass, r.decel_mass);
    const double rel = r.period / theory - 1.;
    std::printf("[%s] rigid legs: period %.7f s, theory %.7f s (K = %.1f N/m), rel %.2e\n", name,
                r.period, theory, r.stiffness, rel);
    // 0.1 %: the physics tolerance. It resolves a 0.2 % error in K or in the
    // reduced mass, far below the errors it guards against (K = KS instead
    // of 2 KS: 41 %; the added mass left out of the inertia: -37 %). One
    // step, DT = 1/512 s, is 0.26 % of the period, so the crossings must be
    // (and are) interpolated between steps rather than counted in steps.
    EXPECT_LT(std::fabs(rel), 1e-3) << name;
    // 1e-6: what the integrator and the measurement can deliver at this DT.
    // RK4's phase error per period is (omega DT)^4 / 120 ~ 6e-10 (omega DT =
    // 0.016); the interpolation error is the same at every upward crossing
    // and cancels in the differences. Measured ~5e-9.
    EXPECT_LT(std::fabs(rel), 1e-6) << name;
}

void check_elastic_legs(const ModelOptions& equations, const char* name) {
    const OscillationRun r = run_oscillation(equations, false);
    check_common(r, name);
    // Eq. 136 at phi = 0: K = 2 KS KBL / (2 KS + KBL) < 2 KS.
    EXPECT_LT(r.stiffness, 2. * SpringMassSpec{}.line_stiffness) << name;
    const double theory = spring_mass_period(r.stiffness, r.forebody_mass, r.decel_mass);
    const double rel = r.period / theory - 1.;
    // The legs' stretch is counted twice: eqs. 117-122 move the confluence
    // point out by TENS / KBL (which shortens LT), and eq. 136 puts KBL in
    // series with 2 KS once more. The riser therefore oscillates with
    // K_eff = 1 / (1/K + 1/KBL), a period longer by sqrt(1 + K/KBL) - 1.
    const double k_eff = 1. / (1. / r.stiffness + 1. / r.bridle_longitudinal);
    const double shift = std::sqrt(1. + r.stiffness / r.bridle_longitudinal) - 1.;
    const double rel_eff = r.period / spring_mass_period(k_eff, r.forebody_mass, r.decel_mass) - 1.;
    std::printf(
        "[%s] elastic legs: period %.7f s, theory with K = %.2f N/m %.7f s, rel %.3e "
        "(double-counted bridle predicts %.3e; vs K_eff = %.2f: %.2e)\n",
        name, r.period, r.stiffness, theory, rel, shift, k_eff, rel_eff);
    // K varies with the stretch only through the stretched bridle's KBL (manual:
    // ~1.4e-5 over a cycle); a larger spread would make "the" K meaningless.
    EXPECT_LT(r.stiffness_spread, 1e-4) << name;
    // Against eq. 136's K: the rigid-leg tolerance (0.1 %) widened by the
    // predicted shift (0.71 % with KH = 1e6 N/m).
    EXPECT_LT(std::fabs(rel), shift + 1e-3) << name;
    // And the explanation, pinned: K_eff fits to 1e-4, i.e. 70 times finer
    // than the shift it accounts for, and above the effect of K's spread
    // (~1e-5) and of the listing's one-call lag of the confluence point.
    EXPECT_LT(std::fabs(rel_eff), 1e-4) << name;
}

TEST(Oscillation, RigidLegsPeriodListing1973) {
    check_rigid_legs(ModelOptions::listing_1973(), "1973");
}

TEST(Oscillation, RigidLegsPeriodManual) {
    check_rigid_legs(ModelOptions::manual(), "manual");
}

TEST(Oscillation, ElasticLegsPeriodListing1973) {
    check_elastic_legs(ModelOptions::listing_1973(), "1973");
}

TEST(Oscillation, ElasticLegsPeriodManual) {
    check_elastic_legs(ModelOptions::manual(), "manual");
}

}  // namespace
}  // namespace paraload::test
