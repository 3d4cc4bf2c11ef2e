// Linear momentum: the tether's pull acts equally and oppositely on the two
// bodies, so without aerodynamics the only external force is the weight,
// (M + MP) g downwards (the added mass is inertia, not weight). In uniform
// gravity m v_cg + m_p v_p therefore changes by exactly -(M + MP) g t.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "test_cases.hpp"

namespace paraload::test {
namespace {

constexpr double kRunTime = 2.;  // [s]

struct MomentumRun {
    double error_x = 0;         // max |Px(t) - Px(0)|
    double error_z = 0;         // max |Pz(t) - Pz(0) + (M + MP) g t|
    double scale = 0;           // max |P(t)|
    double error_origin = 0;    // the same check with the origin's velocity (negative control)
    double tether_impulse = 0;  // integral of the riser tension [N s]
    double min_stretch = 1e300;
    long not_two_legged = 0;
    EndReason end = EndReason::numerical_failure;
};

MomentumRun run_momentum(const ModelOptions& equations, double xbar, double zbar) {
    SpringMassSpec spec;
    spec.cg_axial = xbar;
    spec.cg_lateral = zbar;
    // An added mass makes the decelerator's inertia (MP + MA) differ from
    // the mass its weight acts on (MP): the check below would see MA g t.
    spec.decel_added_mass = 30.;
    spec.step = 1. / 256.;
    spec.end_time = kRunTime;
    Case c = spring_mass_case(spec);
    Motion motion;
    motion.riser_direction = 0.6;
    motion.forebody_misalignment = 0.25;
    motion.decel_misalignment = -0.3;
    motion.spin = 1.2;
    motion.forebody_extra_rate = 0.2;
    motion.decel_extra_rate = -0.4;
    motion.separation_rate = 0.3;
    set_motion(c, motion);
    const Model m = build_model(c, idealised(equations));
    const Recording r = record_run(m, kRunTime);
    MomentumRun out;
    out.end = r.result.end_reason;
    if (r.samples.empty()) return out;
    const double weight = (c.forebody.mass + c.decelerator.mass) * kSeaLevelGravity;
    const Sample& first = r.samples.front();
    const Vec2 p0 = linear_momentum(m, first.state, first.evaluation);
    const double mp = first.evaluation.decel_mass;
    auto origin_momentum = [&](const State& s) {
        return Vec2{c.forebody.mass * s.forebody.x_rate + mp * s.decelerator.x_rate,
                    c.forebody.mass * s.forebody.z_rate + mp * s.decelerator.z_rate};
    };
    const Vec2 q0 = origin_momentum(first.state);
    for (std::size_t i = 0; i < r.samples.size(); ++i) {
        const Sample& s = r.samples[i];
        const double t = s.t - first.t;
        const Vec2 p = linear_momentum(m, s.state, s.evaluation);
        out.error_x = std::max(out.error_x, std::fabs(p.x - p0.x));
        out.error_z = std::max(out.error_z, std::fabs(p.z - p0.z + weight * t));
        out.scale = std::max(out.scale, std::hypot(p.x, p.z));
        const Vec2 q = origin_momentum(s.state);
        out.error_origin =
            std::max(out.error_origin, std::hypot(q.x - q0.x, q.z - q0.z + weight * t));
        if (i > 0) out.tether_impulse += s.evaluation.tether.tension * (s.t - r.samples[i - 1].t);
        out.min_stretch = std::min(out.min_stretch, stretch(s.evaluation));
        if (s.evaluation.tether.configuration != BridleConfiguration::both_legs)
            ++out.not_two_legged;
    }
    return out;
}

void check_momentum(const ModelOptions& equations, const char* name) {
    const MomentumRun r = run_momentum(equations, 0.8, -0.3);
    std::printf(
        "[%s] momentum error x %.3e, z %.3e of %.3e kg m/s (%.2e, %.2e relative); "
        "tether impulse %.3e N s; origin-velocity control %.3e\n",
        name, r.error_x, r.error_z, r.scale, r.error_x / r.scale, r.error_z / r.scale,
        r.tether_impulse, r.error_origin);
    ASSERT_EQ(r.end, EndReason::end_time) << name;
    ASSERT_GT(r.min_stretch, 0.) << name;
    ASSERT_EQ(r.not_two_legged, 0) << name;
    // The internal force is large: its impulse is a sizeable fraction of the
    // momentum, so an imbalance between the two bodies' pulls would show.
    EXPECT_GT(r.tether_impulse, 0.1 * r.scale) << name;
    // With a c.g. offset, v_cg involves theta' sin(theta), not a linear
    // function of the integrated state, so RK4 keeps the momentum only to
    // its truncation error: measured ~1e-10 relative at DT = 1/256 s,
    // falling 16-fold per halving of DT. 1e-9 leaves a factor ~10; any
    // physical error is far larger (the added mass in the weight would
    // leave MA g t / P ~ 2.4e-2, a missing offset term ~1e-2).
    EXPECT_LT(r.error_x, 1e-9 * r.scale) << name;
    EXPECT_LT(r.error_z, 1e-9 * r.scale) << name;
    // Negative control: the body-axes origin's velocity is not the c.g.'s;
    // the "momentum" built from it is not conserved at all.
    EXPECT_GT(r.error_origin, 1e3 * 1e-9 * r.scale) << name;
}

// Without the offset the momentum is linear in the state, and every
// Runge-Kutta method conserves linear invariants exactly: only rounding
// remains (measured ~2e-15 relative over 512 steps). 1e-13 allows ~50x.
void check_momentum_without_offset(const ModelOptions& equations, const char* name) {
    const MomentumRun r = run_momentum(equations, 0., 0.);
    std::printf("[%s] no c.g. offset: momentum error x %.2e, z %.2e relative\n", name,
                r.error_x / r.scale, r.error_z / r.scale);
    ASSERT_EQ(r.end, EndReason::end_time) << name;
    ASSERT_GT(r.min_stretch, 0.) << name;
    ASSERT_EQ(r.not_two_legged, 0) << name;
    EXPECT_GT(r.tether_impulse, 0.1 * r.scale) << name;
    EXPECT_LT(r.error_x, 1e-13 * r.scale) << name;
    EXPECT_LT(r.error_z, 1e-13 * r.scale) << name;
}

TEST(Momentum, ChangesOnlyByTheWeightImpulseListing1973) {
    check_momentum(ModelOptions::listing_1973(), "1973");
}

TEST(Momentum, ChangesOnlyByTheWeightImpulseManual) {
    check_momentum(ModelOptions::manual(), "manual");
}

TEST(Momentum, ConservedToRoundingWithoutOffsetListing1973) {
    check_momentum_without_offset(ModelOptions::listing_1973(), "1973");
}

TEST(Momentum, ConservedToRoundingWithoutOffsetManual) {
    check_momentum_without_offset(ModelOptions::manual(), "manual");
}

}  // namespace
}  // namespace paraload::test
