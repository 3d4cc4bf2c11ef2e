// The total energy of eqs. 10-11 is conserved by the equations of motion
// when nothing dissipates or drives (no aerodynamics, no damping, no
// reaction control, rigid bridle legs, uniform gravity); what the run loses
// or gains is RK4's truncation error, which falls as DT^4.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "test_cases.hpp"

namespace paraload::test {
namespace {

constexpr double kRunTime = 2.;  // [s]: 3 rad of spin, ~4 riser oscillations

// A spinning, tumbling pair: c.g. offset, both bodies pitching, riser
// oblique to both axes, riser stretching and contracting.
SpringMassSpec energy_spec(double step) {
    SpringMassSpec s;
    s.cg_axial = 0.8;     // XBAR
    s.cg_lateral = -0.3;  // ZBAR
    s.step = step;
    s.end_time = kRunTime;
    return s;
}

Motion energy_motion() {
    Motion m;
    m.riser_direction = 0.6;
    m.forebody_misalignment = 0.25;  // phi(0) = -0.25 rad: off-axis pull at the forebody
    m.decel_misalignment = -0.3;     // and at the decelerator
    // The spin's centripetal load keeps the riser taut (without it the pair,
    // in free fall, would oscillate about zero stretch and go slack); the
    // separation rate (V != VP along the riser) adds to the oscillation.
    m.spin = 1.5;
    m.forebody_extra_rate = 0.2;
    m.decel_extra_rate = -0.4;
    m.separation_rate = 0.3;
    return m;
}

struct EnergyRun {
    double max_error = 0;           // max |E(t) - E(0)| [J]
    double max_error_no_cross = 0;  // the same without eq. 10's c.g. cross term
    double min_stretch = 1e300;     // min LT - LT0 [m]
    double max_stretch = -1e300;    // max LT - LT0 [m]
    double max_stretch_energy = 0;  // [J]
    long not_two_legged = 0;        // samples with a slack bridle leg
    std::size_t samples = 0;
    EndReason end = EndReason::numerical_failure;
};

// E without the term m theta' [...] of eq. 10, i.e. as if the c.g. sat at
// the body-axes origin: the negative control that shows the offset matters.
double energy_without_cross_term(const Model& m, const State& s, const Evaluation& e) {
    const Forebody& fb = m.input.forebody;
    const BodyState& f = s.forebody;
    const double sn = std::sin(f.pitch), cs = std::cos(f.pitch);
    const double cross = fb.mass * f.pitch_rate *
                         (-f.x_rate * (fb.cg_lateral * cs + fb.cg_axial * sn) -
                          f.z_rate * (fb.cg_lateral * sn - fb.cg_axial * cs));
    return total_energy(m, s, e) - cross;
}

EnergyRun run_energy(const ModelOptions& equations, double step) {
    Case c = spring_mass_case(energy_spec(step));
    set_motion(c, energy_motion());
    const Model m = build_model(c, idealised(equations));
    const Recording r = record_run(m, kRunTime);
    EnergyRun out;
    out.end = r.result.end_reason;
    out.samples = r.samples.size();
    if (r.samples.empty()) return out;
    const Sample& first = r.samples.front();
    const double e0 = total_energy(m, first.state, first.evaluation);
    const double e0_no_cross = energy_without_cross_term(m, first.state, first.evaluation);
    for (const Sample& s : r.samples) {
        const Evaluation& e = s.evaluation;
        out.max_error = std::max(out.max_error, std::fabs(total_energy(m, s.state, e) - e0));
        out.max_error_no_cross =
            std::max(out.max_error_no_cross,
                     std::fabs(energy_without_cross_term(m, s.state, e) - e0_no_cross));
        out.min_stretch = std::min(out.min_stretch, stretch(e));
        out.max_stretch = std::max(out.max_stretch, stretch(e));
        out.max_stretch_energy = std::max(out.max_stretch_energy, stretch_energy(e));
        if (e.tether.configuration != BridleConfiguration::both_legs) ++out.not_two_legged;
    }
    return out;
}

void check_energy_conservation(const ModelOptions& equations, const char* name) {
    // DT, DT/2, DT/4; powers of two so that every run hits t = 2 s exactly.
    const std::array<double, 3> steps{1. / 256., 1. / 512., 1. / 1024.};
    std::array<EnergyRun, 3> runs;
    for (std::size_t i = 0; i < steps.size(); ++i) {
        SCOPED_TRACE(testing::Message() << name << ", DT = " << steps[i]);
        runs[i] = run_energy(equations, steps[i]);
        const EnergyRun& r = runs[i];
        ASSERT_EQ(r.end, EndReason::end_time);
        ASSERT_EQ(r.samples, static_cast<std::size_t>(std::lround(kRunTime / steps[i])) + 1);
        // Energy is only conserved while the spring law is smooth: a slack
        // riser or a slack leg is a kink in the right-hand side.
        ASSERT_GT(r.min_stretch, 0.);
        ASSERT_EQ(r.not_two_legged, 0);
        // A real oscillation: the riser's stretch sweeps over 0.1 m or more
        // (it starts at 0.01 m and swings out to ~0.9 m under the spin).
        EXPECT_GT(r.max_stretch - r.min_stretch, 0.1);
    }
    const double order_coarse = std::log2(runs[0].max_error / runs[1].max_error);
    const double order_fine = std::log2(runs[1].max_error / runs[2].max_error);
    std::printf(
        "[%s] max|E-E0| = %.3e, %.3e, %.3e J (log2 ratios %.3f, %.3f); "
        "max stretch energy %.1f J; stretch %.4f..%.4f m; without cross term %.3e J\n",
        name, runs[0].max_error, runs[1].max_error, runs[2].max_error, order_coarse, order_fine,
        runs[2].max_stretch_energy, runs[2].min_stretch, runs[2].max_stretch,
        runs[2].max_error_no_cross);
    // RK4's global error is C DT^4 (1 + O(DT)): halving DT divides the energy
    // error by 16, log2 = 4, with the O(DT) remainder (here omega DT <= 0.06
    // for the riser mode, omega ~ 15 rad/s) moving it by a few tenths at most.
    // The band 3.5-4.5 is halfway to the neighbouring orders: a third-order
    // defect (a kink in the right-hand side such as a slack riser, or a
    // right-hand side that depends on the previous call) gives <= 3, while
    // the superconvergent DT^5 energy drift RK4 has on a purely linear
    // oscillator would give ~5 (here the spin makes the dynamics nonlinear).
    EXPECT_GE(order_coarse, 3.5) << name;
    EXPECT_LE(order_coarse, 4.5) << name;
    EXPECT_GE(order_fine, 3.5) << name;
    EXPECT_LE(order_fine, 4.5) << name;
    // At DT/4 the error is below 1e-8 of the largest stretch energy. Measured
    // ~3e-10 relative; the bound leaves a factor 30 and is still ~300 below
    // what a third-order error would leave ((omega DT/4)^3 ~ 3e-6).
    // E(0) itself is ~1.1e7 J (mostly m g Z), so rounding contributes ~1e-9 J.
    EXPECT_LT(runs[2].max_error, 1e-8 * runs[2].max_stretch_energy) << name;
    // Negative control: dropping eq. 10's c.g. cross term breaks conservation
    // by far more than the tolerance, so the offset is really exercised.
    EXPECT_GT(runs[2].max_error_no_cross, 1e3 * 1e-8 * runs[2].max_stretch_energy) << name;
}

TEST(EnergyTestCase, GeometryAsDesigned) {
    for (const ModelOptions& o : {ModelOptions::listing_1973(), ModelOptions::manual()}) {
        const SpringMassSpec spec = energy_spec(1. / 256.);
        const Model m = build_model(spring_mass_case(spec), idealised(o));
        // Figure 6: the confluence point on the axis ahead of the attach points.
        EXPECT_NEAR(m.bridle.A0BAR, kAttachAxial + std::sqrt(5.), 1e-9);
        EXPECT_NEAR(m.bridle.B0BAR, 0., 1e-9);
        // atan(2 / sqrt 5): the half-sector with both legs taut.
        EXPECT_NEAR(m.bridle.SIG1, std::atan(2. / std::sqrt(5.)), 1e-6);
        EXPECT_NEAR(m.bridle.SIG2, std::atan(2. / std::sqrt(5.)), 1e-6);
        // APBAR along the decelerator axis: sqrt(5^2 - 3^2) = 4 m. The
        // listing's half pi (1.5707963) leaves BPBAR = 4 * 2.7e-8 m.
        EXPECT_NEAR(m.suspension.APBAR, 4., 1e-9);
        EXPECT_NEAR(m.suspension.BPBAR, 0., 1e-6);
        EXPECT_DOUBLE_EQ(m.kspkb, 2. * 8000.);  // rigid legs: K = 2 KS
        // IY is about the body-axes origin and must exceed M (XBAR^2 + ZBAR^2).
        EXPECT_GT(spec.pitch_inertia,
                  spec.mass * (spec.cg_axial * spec.cg_axial + spec.cg_lateral * spec.cg_lateral));
    }
}

TEST(Energy, ConservedToFourthOrderListing1973) {
    check_energy_conservation(ModelOptions::listing_1973(), "1973");
}

TEST(Energy, ConservedToFourthOrderManual) {
    check_energy_conservation(ModelOptions::manual(), "manual");
}

}  // namespace
}  // namespace paraload::test
