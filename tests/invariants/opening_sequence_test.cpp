// The whole opening in one run, the components together as the model will
// call them: a forebody extracts its main with a pilot chute (deployment),
// the lines pay out to line stretch, the canopy is snatched through the
// riser's spring and dashpot, fills through two reefed stages disreefed by
// cutters and opens fully. Gravity off, air on: momentum changes only by
// the drag impulses, and kinetic plus spring energy only by the drag's
// work and the losses (brake, line pick-up, dashpot), through line stretch
// and through each disreef (the second comes during stage 2's relaxation
// from its overinflation peak).
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "opening_driver.hpp"
#include "paraload/inflation/deployment.hpp"
#include "paraload/tether/spring_law.hpp"

namespace paraload::test {
namespace {

// forebody x, z, vx, vz; pack/canopy x, z, vx, vz; drag impulse x, z;
// drag work; losses.
using Drop = std::array<double, 12>;

constexpr double kRho = 1.0;
constexpr double kForebodyMass = 20000.;   // [kg]
constexpr double kForebodyDragArea = 1.5;  // [m^2]
constexpr double kStiffness = 2.0e5;       // [N/m]
constexpr double kDamping = 2.0e3;         // [N s/m]

Deployment deployment() {
    Deployment d;
    d.canopy_mass = 60.;
    d.line_mass_per_length = 0.4;
    d.line_length = 45.;
    d.initial_payout = 1.;
    d.brake_force = 300.;
    d.pack_drag_area = 0.2;
    d.pilot_drag_area = 3.;
    return d;
}

OpeningSequence sequence() {
    OpeningSequence seq;
    seq.canopy.nominal_diameter = 30.;
    seq.canopy.initial_drag_area = 3.;
    auto stage = [](double s, double n, double co, double td, double cutter) {
        ReefStage r;
        r.drag_area = s;
        r.fill_constant = n;
        r.growth_exponent = 2.;
        r.overinflation = co;
        r.deflation_time = td;
        if (cutter > 0.)
            r.disreef = {
                {TriggerQuantity::time_from_line_stretch, TriggerSense::rises_above, cutter}};
        return r;
    };
    seq.canopy.stages = {stage(60., 6., 1.3, 0.3, 2.), stage(200., 8., 1.2, 0.4, 4.),
                         stage(560., 10., 1.1, 0.8, 0.)};
    seq.line_length = deployment().line_length;
    seq.extraction_time = 0.05;
    return seq;
}

struct Balances {
    std::vector<OpeningEventKind> events;
    double momentum_error = 0;          // relative
    double energy_error = 0;            // relative
    std::vector<double> peak_by_phase;  // riser tension, one per phase entered after line stretch
    SnatchLoad snatch;
};

Balances run_drop(double t_end) {
    const Deployment d = deployment();
    const OpeningSequence seq = sequence();
    OpeningState phase;
    phase.phase = OpeningPhase::deploying;
    const double line = d.line_mass_per_length * (d.line_length - d.initial_payout);

    auto forebody_mass = [&](const Drop& y, const OpeningState& ph) {
        if (ph.phase != OpeningPhase::deploying) return kForebodyMass + line;
        return kForebodyMass +
               deployment_rates(d, {y[4], y[5], y[6], y[7]}, {y[0], y[1], y[2], y[3]}, kRho, 0., 0.)
                   .paid_out_mass;
    };
    auto pack_mass = [&](const Drop& y, const OpeningState& ph) {
        if (ph.phase != OpeningPhase::deploying) return d.canopy_mass;
        return deployment_rates(d, {y[4], y[5], y[6], y[7]}, {y[0], y[1], y[2], y[3]}, kRho, 0., 0.)
            .pack_mass;
    };
    auto riser = [&](const Drop& y) {
        const double dx = y[4] - y[0], dz = y[5] - y[1];
        const double s = std::hypot(dx, dz);
        const double rate = (dx * (y[6] - y[2]) + dz * (y[7] - y[3])) / s;
        const RiserForce f = riser_force(s, d.line_length, rate, kStiffness, kDamping);
        return std::array<double, 5>{f.tension + f.damping, dx / s, dz / s, rate, s};
    };
    // Drag on a body at (vx, vz) with drag area s: force and power.
    auto drag = [](double vx, double vz, double s) {
        const double v = std::hypot(vx, vz);
        return std::array<double, 3>{-0.5 * kRho * v * s * vx, -0.5 * kRho * v * s * vz,
                                     0.5 * kRho * v * v * v * s};
    };
    auto canopy_drag_area = [&](double t, const OpeningState& ph) {
        return opening_drag_area(seq, ph, t).drag_area + d.pilot_drag_area;
    };

    OpeningRun<Drop> run;
    run.sequence = &seq;
    run.rhs = [&](const Drop& y, Drop& dy, double t, const OpeningState& ph) {
        const auto fd = drag(y[2], y[3], kForebodyDragArea);
        dy[0] = y[2];
        dy[1] = y[3];
        dy[4] = y[6];
        dy[5] = y[7];
        if (ph.phase == OpeningPhase::deploying) {
            const DeploymentRates r = deployment_rates(d, {y[4], y[5], y[6], y[7]},
                                                       {y[0], y[1], y[2], y[3]}, kRho, 0., 0.);
            const double m = kForebodyMass + r.paid_out_mass;
            const auto pd = drag(y[6], y[7], d.pack_drag_area + d.pilot_drag_area);
            dy[2] = (r.on_forebody.x + fd[0]) / m;
            dy[3] = (r.on_forebody.z + fd[1]) / m;
            dy[6] = r.derivative.x_rate;
            dy[7] = r.derivative.z_rate;
            dy[8] = fd[0] + pd[0];
            dy[9] = fd[1] + pd[1];
            dy[10] = fd[2] + pd[2];
            dy[11] = r.dissipation_rate;
        } else {
            const auto [pull, ex, ez, rate, s] = riser(y);
            const auto cd = drag(y[6], y[7], canopy_drag_area(t, ph));
            const double m = kForebodyMass + line;
            dy[2] = (pull * ex + fd[0]) / m;
            dy[3] = (pull * ez + fd[1]) / m;
            dy[6] = (-pull * ex + cd[0]) / d.canopy_mass;
            dy[7] = (-pull * ez + cd[1]) / d.canopy_mass;
            dy[8] = fd[0] + cd[0];
            dy[9] = fd[1] + cd[1];
            dy[10] = fd[2] + cd[2];
            dy[11] = s >= d.line_length ? kDamping * rate * rate : 0.;
        }
    };
    run.sample = [&](double, const Drop& y, const OpeningState& ph) {
        FlightSample f;
        f.altitude = y[5];
        f.airspeed = std::hypot(y[6], y[7]);
        f.dynamic_pressure = 0.5 * kRho * f.airspeed * f.airspeed;
        f.payout_length = std::hypot(y[4] - y[0], y[5] - y[1]);
        f.tension = ph.phase == OpeningPhase::deploying ? 0. : std::max(riser(y)[0], 0.);
        return f;
    };
    auto momentum = [&](const Drop& y, const OpeningState& ph) {
        const double mf = forebody_mass(y, ph), mp = pack_mass(y, ph);
        return std::array<double, 2>{mf * y[2] + mp * y[6] - y[8], mf * y[3] + mp * y[7] - y[9]};
    };
    auto energy = [&](const Drop& y, const OpeningState& ph) {
        const double mf = forebody_mass(y, ph), mp = pack_mass(y, ph);
        double e = 0.5 * mf * (y[2] * y[2] + y[3] * y[3]) + 0.5 * mp * (y[6] * y[6] + y[7] * y[7]) +
                   y[10] + y[11];
        if (ph.phase != OpeningPhase::deploying) {
            const double stretch = std::max(riser(y)[4] - d.line_length, 0.);
            e += 0.5 * kStiffness * stretch * stretch;
        }
        return e;
    };

    // Level flight at 90 m/s; the pack leaves 1 m behind at the forebody's speed.
    Drop y{};
    y[2] = 90.;
    const PackState p = released_pack(d, {y[0], y[1], y[2], y[3]}, -1., 0.);
    y[4] = p.x;
    y[5] = p.z;
    y[6] = p.x_rate;
    y[7] = p.z_rate;
    const auto p0 = momentum(y, phase);
    const double p_scale = std::hypot(p0[0], p0[1]);
    const double e0 = energy(y, phase);

    Balances out;
    run.observe = [&](double t0, double t1, const std::function<Drop(double)>& at,
                      const OpeningState& ph) {
        for (int i = 0; i <= 20; ++i) {
            const double t = t0 + (t1 - t0) * i / 20.;
            const Drop s = at(t);
            const auto pm = momentum(s, ph);
            out.momentum_error =
                std::max(out.momentum_error, std::hypot(pm[0] - p0[0], pm[1] - p0[1]) / p_scale);
            out.energy_error = std::max(out.energy_error, std::fabs(energy(s, ph) - e0) / e0);
            if (ph.phase != OpeningPhase::deploying) {
                const double tension = std::max(riser(s)[0], 0.);
                out.peak_by_phase.back() = std::max(out.peak_by_phase.back(), tension);
                out.snatch.observe(t, tension);
            }
        }
    };
    double t = 0.;
    while (t < t_end) {
        const auto e = run.advance(t, y, t_end, phase);
        if (!e) continue;
        if (e->kind == OpeningEventKind::drag_area_corner) continue;
        out.events.push_back(e->kind);
        out.peak_by_phase.push_back(0.);
        if (e->kind == OpeningEventKind::line_stretch) out.snatch.start(e->time);
    }
    return out;
}

TEST(OpeningSequence, MomentumAndEnergyBalanceThroughLineStretchAndEachDisreef) {
    const Balances b = run_drop(20.);
    const std::vector<OpeningEventKind> expected = {
        OpeningEventKind::line_stretch, OpeningEventKind::canopy_extraction,
        OpeningEventKind::disreef, OpeningEventKind::disreef, OpeningEventKind::steady};
    ASSERT_EQ(b.events, expected);
    EXPECT_LT(b.momentum_error, 1e-9);
    EXPECT_LT(b.energy_error, 1e-9);
    // A load in every phase after line stretch, and a closed snatch peak.
    for (double peak : b.peak_by_phase) EXPECT_GT(peak, 1e3);
    ASSERT_TRUE(b.snatch.closed());
    EXPECT_GT(b.snatch.peak(), 1e3);
}

}  // namespace
}  // namespace paraload::test
