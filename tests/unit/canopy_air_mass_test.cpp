// The canopy's air mass and inertia (canopy_air_mass.hpp) and the
// deployment's rates and snatch estimate (deployment.hpp) in cases with a
// closed form; the model-facing InflationState from them (opening_inflation.hpp).
#include "paraload/inflation/canopy_air_mass.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "paraload/inflation/deployment.hpp"
#include "paraload/inflation/opening_inflation.hpp"
#include "paraload/inflation/reef_stages.hpp"

namespace paraload {
namespace {

TEST(CanopyAirMass, HemisphereOfTheProjectedDiameter) {
    CanopyShape shape;
    shape.projected_diameter_ratio = 0.5;
    shape.depth_ratio = 1.;
    shape.apparent_mass_coefficient = 0.8;
    // D = 20 m: R_p = 5 m, V = 2/3 pi 125.
    const CanopyAirMass m = canopy_air_mass(shape, 20., 0., 1.1);
    const double volume = 2. / 3. * std::numbers::pi * 125.;
    EXPECT_NEAR(m.volume, volume, 1e-12 * volume);
    EXPECT_NEAR(m.enclosed_mass, 1.1 * volume, 1e-9);
    EXPECT_NEAR(m.apparent_mass, 0.8 * 1.1 * volume, 1e-9);
    EXPECT_NEAR(m.total, 1.8 * 1.1 * volume, 1e-9);
    // A solid hemisphere about a diameter of its base: 2/5 m R^2.
    EXPECT_NEAR(m.pitch_inertia, 0.4 * m.total * 25., 1e-9 * m.pitch_inertia);
    shape.include_enclosed_air = false;
    EXPECT_NEAR(canopy_air_mass(shape, 20., 0., 1.1).total, 0.8 * 1.1 * volume, 1e-9);
}

TEST(CanopyAirMass, InertiaMovesWithTheSkirtOffsetByTheParallelAxisRule) {
    CanopyShape shape;
    shape.depth_ratio = 0.7;
    const CanopyAirMass at_skirt = canopy_air_mass(shape, 15., 0., 1.);
    shape.skirt_offset = 4.;
    const CanopyAirMass below = canopy_air_mass(shape, 15., 0., 1.);
    const double depth = 0.7 * 0.5 * 0.67 * 15.;
    const double centroid = 3. / 8. * depth;
    // I_a = I_c + m (a + c)^2 and I_0 = I_c + m c^2.
    EXPECT_NEAR(below.pitch_inertia - at_skirt.pitch_inertia,
                at_skirt.total * ((4. + centroid) * (4. + centroid) - centroid * centroid),
                1e-9 * below.pitch_inertia);
}

TEST(CanopyAirMass, MassRateFollowsTheDragAreaHistory) {
    // Through the stage law: D from S, m ~ D^3, so dm/dt = 3 m D'/D.
    CanopyInflation c;
    c.nominal_diameter = 25.;
    ReefStage full;
    full.drag_area = 450.;
    full.fill_constant = 8.;
    full.growth_exponent = 2.;
    full.overinflation = 1.2;
    full.deflation_time = 0.5;
    c.stages = {full};
    const StageStart start{0., 0., 50.};
    const StageTiming tm = stage_timing(c, 0, start);
    const CanopyShape shape;
    auto mass = [&](double t) {
        const DragAreaSample s = stage_drag_area(c, 0, start, tm, t);
        return canopy_air_mass(shape, canopy_diameter(c, s.drag_area),
                               canopy_diameter_rate(c, s.drag_area, s.rate), 1.0);
    };
    for (double t : {0.3 * tm.fill_time, 0.9 * tm.fill_time, tm.peak_time + 0.2}) {
        const double h = 1e-6;
        const double numeric = (mass(t + h).total - mass(t - h).total) / (2. * h);
        EXPECT_NEAR(mass(t).mass_rate, numeric, 1e-6 * std::fabs(numeric)) << t;
    }
}

TEST(CanopyAirMass, MomentumForceOpposesTheAirVelocityWhileTheMassGrows) {
    const PlaneForce f = air_momentum_force(300., 40., -30.);
    EXPECT_EQ(f.x, -12000.);
    EXPECT_EQ(f.z, 9000.);
}

TEST(Deployment, PackReleasedAtTheAttachPointPlusItsOffsetAndEjectionSpeed) {
    Deployment d;
    d.initial_payout = 0.5;
    d.ejection_speed = 20.;
    const PackState p = released_pack(d, {10., 100., 60., -5.}, 0.6, -0.8);
    EXPECT_DOUBLE_EQ(p.x, 10.3);
    EXPECT_DOUBLE_EQ(p.z, 99.6);
    EXPECT_DOUBLE_EQ(p.x_rate, 72.);
    EXPECT_DOUBLE_EQ(p.z_rate, -21.);
}

TEST(Deployment, BrakeMassFluxDragAndWeightInALineAlongTheFlight) {
    Deployment d;
    d.canopy_mass = 30.;
    d.line_mass_per_length = 0.2;
    d.line_length = 25.;
    d.initial_payout = 1.;
    d.brake_force = 100.;
    d.pack_drag_area = 0.3;
    d.pilot_drag_area = 1.2;
    // Pack 10 m behind the attach point, 12 m/s slower: payout rate 12 m/s.
    const AttachPoint a{0., 0., 70., 0.};
    const PackState p{-10., 0., 58., 0.};
    const DeploymentRates r = deployment_rates(d, p, a, 1.0, 9.8, 0.);
    EXPECT_DOUBLE_EQ(r.payout_length, 10.);
    EXPECT_DOUBLE_EQ(r.payout_rate, 12.);
    EXPECT_DOUBLE_EQ(r.pack_mass, 30. + 0.2 * 15.);
    EXPECT_DOUBLE_EQ(r.paid_out_mass, 0.2 * 9.);
    EXPECT_DOUBLE_EQ(r.line_tension, 100. + 0.2 * 144.);
    // On the forebody: brake toward the pack (-x) plus mu s' (V_p - V_a) (-x).
    EXPECT_DOUBLE_EQ(r.on_forebody.x, -100. - 0.2 * 12. * 12.);
    EXPECT_DOUBLE_EQ(r.on_forebody.z, 0.);
    // On the pack: the brake toward the forebody (+x), drag of pack and pilot.
    const double drag = 0.5 * 1.0 * 58. * 58. * 1.5;
    EXPECT_NEAR(r.derivative.x_rate, (100. - drag) / 33., 1e-12);
    EXPECT_NEAR(r.derivative.z_rate, -9.8, 1e-12);
    EXPECT_NEAR(r.dissipation_rate, 100. * 12. + 0.5 * 0.2 * 12. * 144., 1e-9);
    // Closing on the forebody: slack, no brake, no flux.
    const DeploymentRates slack = deployment_rates(d, {-10., 0., 75., 0.}, a, 0., 0., 0.);
    EXPECT_EQ(slack.line_tension, 0.);
    EXPECT_EQ(slack.on_forebody.x, 0.);
}

TEST(Deployment, SnatchEstimateUndampedIsMassSpring) {
    // zeta = 0: T = v sqrt(k m) at a quarter period.
    const SnatchEstimate e = snatch_estimate(1000., 50., 20., 4e4, 0.);
    const double m = 1000. * 50. / 1050.;
    EXPECT_NEAR(e.peak_tension, 20. * std::sqrt(4e4 * m), 1e-9);
    EXPECT_NEAR(e.time_to_peak, 0.5 * std::numbers::pi * std::sqrt(m / 4e4), 1e-12);
    EXPECT_EQ(e.damping_ratio, 0.);
    // Heavily damped: c v at line stretch.
    const SnatchEstimate h = snatch_estimate(1000., 50., 20., 4e4, 3000.);
    EXPECT_GT(h.damping_ratio, 0.5);
    EXPECT_EQ(h.peak_tension, 3000. * 20.);
    EXPECT_EQ(h.time_to_peak, 0.);
}

}  // namespace
}  // namespace paraload

namespace paraload {
namespace {

TEST(OpeningInputs, BadValuesAreNamedByField) {
    CanopyShape shape;
    EXPECT_TRUE(check_canopy_shape(shape).empty());
    shape.depth_ratio = 0.;
    shape.apparent_mass_coefficient = -1.;
    const std::vector<std::string> s = check_canopy_shape(shape);
    ASSERT_EQ(s.size(), 2u);
    EXPECT_EQ(s[0].rfind("depth_ratio:", 0), 0u);
    EXPECT_EQ(s[1].rfind("apparent_mass_coefficient:", 0), 0u);

    Deployment d;
    d.canopy_mass = 40.;
    d.line_length = 30.;
    d.initial_payout = 0.5;
    EXPECT_TRUE(check_deployment(d).empty());
    d.initial_payout = 0.;  // the pack would start on the attach point: no line direction
    d.brake_force = NAN;
    const std::vector<std::string> p = check_deployment(d);
    ASSERT_EQ(p.size(), 2u);
    EXPECT_EQ(p[0].rfind("initial_payout:", 0), 0u);
    EXPECT_EQ(p[1].rfind("brake_force:", 0), 0u);
}

}  // namespace
}  // namespace paraload

namespace paraload {
namespace {

TEST(OpeningInflation, GivesTheTableModelsQuantitiesFromThePhysics) {
    OpeningSequence seq;
    seq.canopy.nominal_diameter = 20.;
    ReefStage full;
    full.drag_area = 250.;
    full.fill_constant = 8.;
    full.overinflation = 1.2;
    full.deflation_time = 0.5;
    seq.canopy.stages = {full};
    CanopyShape shape;
    shape.include_momentum_force = true;
    FlightSample f;
    f.airspeed = 60.;
    const OpeningState s = start_at_line_stretch(seq, 1., f);
    const double t = 1. + 0.5 * s.timing.fill_time;
    const OpeningInflation o = opening_inflation(seq, shape, s, t, 1.1, 5000., 0.8);
    const DragAreaSample area = opening_drag_area(seq, s, t);
    EXPECT_EQ(o.drag_area, area.drag_area);
    EXPECT_DOUBLE_EQ(o.state.area, area.drag_area / 0.8);
    const CanopyAirMass air =
        canopy_air_mass(shape, canopy_diameter(seq.canopy, area.drag_area),
                        canopy_diameter_rate(seq.canopy, area.drag_area, area.rate), 1.1);
    EXPECT_DOUBLE_EQ(o.state.added_mass, air.total);
    EXPECT_DOUBLE_EQ(o.state.pitch_inertia, 5000. + air.pitch_inertia);
    EXPECT_GT(o.air_mass_rate, 0.);
    EXPECT_TRUE(o.momentum_force);
    EXPECT_FALSE(o.state.out_of_range);
    // Released: no area, no air, the dry inertia.
    OpeningState released = s;
    released.phase = OpeningPhase::released;
    const OpeningInflation r = opening_inflation(seq, shape, released, t, 1.1, 5000., 0.8);
    EXPECT_EQ(r.state.area, 0.);
    EXPECT_EQ(r.state.added_mass, 0.);
    EXPECT_EQ(r.state.pitch_inertia, 5000.);
}

}  // namespace
}  // namespace paraload
