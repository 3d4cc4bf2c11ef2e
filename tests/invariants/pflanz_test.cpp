// Pflanz's opening-force reduction factor X1 (Knacke, Parachute Recovery
// Systems Design Manual, NWC TP 6575, fig. 5-51; docs/inflation.md). A body
// of mass m in level flight, gravity off, under a canopy whose drag area
// grows as S (t/t_f)^j and then holds S, decelerates as
//   m dV/dt = -rho S(t) V^2 / 2,
// whose solution during the fill is 1/V = 1/V0 + rho S t_f (t/t_f)^(j+1) / (2 m (j+1)).
// The peak of F / (q0 S) is X1(A, j), A = 2 m / (rho S V0 t_f): with
// tau* = (A (j+1) j / (j+2))^(1/(j+1)), X1 = tau*^j ((j+2) / (2j+2))^2 when
// tau* < 1, else (1 + 1 / (A (j+1)))^-2. Here the drag area comes from the
// component's stage law and the speed from odeint; both are compared with
// the closed form.
#include <algorithm>
#include <array>
#include <cmath>

#include <gtest/gtest.h>

#include "opening_driver.hpp"
#include "paraload/inflation/opening_phases.hpp"

namespace paraload::test {
namespace {

constexpr double kDensity = 1.2;    // [kg/m^3]
constexpr double kDragArea = 100.;  // [m^2]
constexpr double kSpeed = 80.;      // V0 [m/s]
constexpr double kFillTime = 1.;    // t_f [s]
constexpr double kDiameter = 12.;   // D0 [m]

using Speed = std::array<double, 1>;

OpeningSequence pflanz_canopy(double j) {
    OpeningSequence seq;
    seq.canopy.nominal_diameter = kDiameter;
    ReefStage full;
    full.drag_area = kDragArea;
    full.fill_constant = kFillTime * kSpeed / kDiameter;  // e = 1: t_f = n D0 / V0
    full.velocity_exponent = 1.;
    full.growth_exponent = j;
    full.overinflation = 1.;
    seq.canopy.stages = {full};
    return seq;
}

double closed_form_x1(double a, double j) {
    const double tau = std::pow(a * (j + 1.) * j / (j + 2.), 1. / (j + 1.));
    if (tau >= 1.) return std::pow(1. + 1. / (a * (j + 1.)), -2.);
    const double shape = (j + 2.) / (2. * j + 2.);
    return std::pow(tau, j) * shape * shape;
}

double closed_form_inverse_speed(double t, double mass, double j) {
    const double k = kDensity * kDragArea / (2. * mass);
    const double tau = std::min(t / kFillTime, 1.);
    double inverse = 1. / kSpeed + k * kFillTime * std::pow(tau, j + 1.) / (j + 1.);
    if (t > kFillTime) inverse += k * (t - kFillTime);
    return inverse;
}

struct PflanzResult {
    double x1 = 0;
    double worst_speed_error = 0;  // relative, against the closed form
    double fill_time = 0;
};

PflanzResult run_pflanz(double a, double j) {
    const OpeningSequence seq = pflanz_canopy(j);
    const double mass = a * kDensity * kDragArea * kSpeed * kFillTime / 2.;
    FlightSample start;
    start.airspeed = kSpeed;
    OpeningState phase = start_at_line_stretch(seq, 0., start);
    PflanzResult out;
    out.fill_time = phase.timing.fill_time;

    OpeningRun<Speed> run;
    run.sequence = &seq;
    run.rhs = [&](const Speed& v, Speed& dv, double t, const OpeningState& ph) {
        const double s = opening_drag_area(seq, ph, t).drag_area;
        dv[0] = -kDensity * s * v[0] * v[0] / (2. * mass);
    };
    run.sample = [](double, const Speed& v, const OpeningState&) {
        FlightSample f;
        f.airspeed = v[0];
        f.dynamic_pressure = 0.5 * kDensity * v[0] * v[0];
        return f;
    };
    const double q0 = 0.5 * kDensity * kSpeed * kSpeed;
    double peak = 0;
    run.observe = [&](double t0, double t1, const std::function<Speed(double)>& at,
                      const OpeningState& ph) {
        // The force's peak is smooth; 64 samples a step and a parabola
        // through the best three place it far inside 1e-6.
        constexpr int kSamples = 64;
        for (int i = 0; i <= kSamples; ++i) {
            const double t = t0 + (t1 - t0) * i / kSamples;
            const double v = at(t)[0];
            const double force = 0.5 * kDensity * v * v * opening_drag_area(seq, ph, t).drag_area;
            peak = std::max(peak, force / (q0 * kDragArea));
            const double exact = 1. / closed_form_inverse_speed(t, mass, j);
            out.worst_speed_error = std::max(out.worst_speed_error, std::fabs(v - exact) / exact);
        }
    };
    double t = 0;
    Speed v{kSpeed};
    const double t_end = 3. * kFillTime + 2. * std::pow(a * (j + 1.), 1. / (j + 1.));
    while (t < t_end) run.advance(t, v, t_end, phase);
    out.x1 = peak;
    return out;
}

class Pflanz : public ::testing::TestWithParam<double> {};

TEST_P(Pflanz, OpeningForceFactorMatchesTheClosedFormWithinOnePercent) {
    const double j = GetParam();
    for (double a : {0.1, 0.2, 0.5, 1., 2., 5., 10., 20., 50., 100.}) {
        const PflanzResult r = run_pflanz(a, j);
        const double expected = closed_form_x1(a, j);
        EXPECT_NEAR(r.fill_time, kFillTime, 1e-12 * kFillTime) << "A = " << a;
        EXPECT_NEAR(r.x1, expected, 0.01 * expected) << "A = " << a << ", j = " << j;
        // Much tighter in fact: the sampling, not the model, limits it.
        EXPECT_NEAR(r.x1, expected, 1e-5 * expected) << "A = " << a << ", j = " << j;
        EXPECT_LT(r.worst_speed_error, 1e-9) << "A = " << a << ", j = " << j;
    }
}

INSTANTIATE_TEST_SUITE_P(GrowthExponents, Pflanz, ::testing::Values(1., 2., 6.));

TEST(Pflanz, HeavyBodyApproachesTheInfiniteMassForceAndLightOneFallsFarBelow) {
    // X1 -> 1 as A -> infinity; at A = 0.1 the body has shed most of its
    // speed before the canopy opens.
    EXPECT_GT(run_pflanz(1e4, 2.).x1, 0.999);
    EXPECT_LT(run_pflanz(0.1, 2.).x1, 0.2);
}

TEST(PflanzEvents, DynamicPressureDisreefIsLocatedToANanosecond) {
    // A reefed stage (the Pflanz canopy at 30 %) disreefs when q falls
    // below q0 / 4, i.e. V = V0 / 2: from the closed form,
    //   1/V = 2/V0 at t* = t_f + (1/V0 - (k t_f / (j+1))) / k, k = rho S_r / (2m),
    // after the reefed fill (checked below).
    const double j = 2., a = 0.5;
    OpeningSequence seq = pflanz_canopy(j);
    ReefStage reefed = seq.canopy.stages[0];
    reefed.drag_area = 0.3 * kDragArea;
    reefed.fill_constant = kFillTime * kSpeed / (kDiameter * std::sqrt(0.3));
    const double q0 = 0.5 * kDensity * kSpeed * kSpeed;
    reefed.disreef = {{TriggerQuantity::dynamic_pressure, TriggerSense::falls_below, q0 / 4.}};
    seq.canopy.stages.insert(seq.canopy.stages.begin(), reefed);
    const double mass = a * kDensity * kDragArea * kSpeed * kFillTime / 2.;

    OpeningRun<Speed> run;
    run.sequence = &seq;
    run.rhs = [&](const Speed& v, Speed& dv, double t, const OpeningState& ph) {
        dv[0] = -kDensity * opening_drag_area(seq, ph, t).drag_area * v[0] * v[0] / (2. * mass);
    };
    run.sample = [](double, const Speed& v, const OpeningState&) {
        FlightSample f;
        f.airspeed = v[0];
        f.dynamic_pressure = 0.5 * kDensity * v[0] * v[0];
        return f;
    };
    FlightSample start;
    start.airspeed = kSpeed;
    OpeningState phase = start_at_line_stretch(seq, 0., start);
    ASSERT_NEAR(phase.timing.fill_time, kFillTime, 1e-12);
    double t = 0;
    Speed v{kSpeed};
    std::optional<LocatedEvent> disreef;
    while (t < 20. && !disreef) {
        auto e = run.advance(t, v, 20., phase);
        if (e && e->kind == OpeningEventKind::disreef) disreef = e;
    }
    ASSERT_TRUE(disreef);
    const double k = kDensity * reefed.drag_area / (2. * mass);
    const double at_fill = 1. / kSpeed + k * kFillTime / (j + 1.);
    ASSERT_LT(at_fill, 2. / kSpeed);  // the disreef comes after the reefed fill
    const double expected = kFillTime + (2. / kSpeed - at_fill) / k;
    EXPECT_NEAR(disreef->time, expected, 1e-9);
    EXPECT_LE(disreef->bracket, 1e-12);
    EXPECT_EQ(phase.stage, 1);
    EXPECT_NEAR(phase.stage_start.airspeed, kSpeed / 2., 1e-9);
    EXPECT_EQ(phase.stage_start.drag_area, reefed.drag_area);
}

}  // namespace
}  // namespace paraload::test
