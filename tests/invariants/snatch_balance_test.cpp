// Balances through deployment and the snatch, gravity and air off: the
// forebody (with the line paid out behind it) and the pack exchange only
// internal forces, so total mass and momentum stay exactly as they were,
// and the kinetic energy lost is the brake's work, the line's inelastic
// pick-up and, after line stretch, the riser dashpot's work, less the
// spring's stored energy. The line-stretch event is located to 1e-9 s,
// and the snatch's peak tension is the two-mass closed form's.
#include <algorithm>
#include <array>
#include <cmath>

#include <gtest/gtest.h>

#include "opening_driver.hpp"
#include "paraload/inflation/deployment.hpp"
#include "paraload/tether/spring_law.hpp"

namespace paraload::test {
namespace {

// forebody x, z, vx, vz; pack x, z, vx, vz; energy dissipated [J].
using Bodies = std::array<double, 9>;

constexpr double kForebodyMass = 900.;  // [kg] without the line
constexpr double kStiffness = 4.0e4;    // riser [N/m]

struct SnatchCase {
    Deployment d;
    double damping = 600.;  // riser [N s/m]
    double angle = -0.35;   // ejection direction below the x axis [rad]
};

SnatchCase default_case() {
    SnatchCase c;
    c.d.canopy_mass = 40.;
    c.d.line_mass_per_length = 0.25;
    c.d.line_length = 30.;
    c.d.initial_payout = 0.8;
    c.d.ejection_speed = 25.;
    c.d.brake_force = 150.;
    return c;
}

AttachPoint attach_of(const Bodies& y) {
    return {y[0], y[1], y[2], y[3]};
}
PackState pack_of(const Bodies& y) {
    return {y[4], y[5], y[6], y[7]};
}

struct Balance {
    double mass_error = 0;
    double momentum_error = 0;  // relative to the initial momentum
    double energy_error = 0;    // relative to the initial kinetic energy
    double peak_tension = 0;    // after line stretch [N]
    double line_stretch_time = -1;
    double line_stretch_bracket = 1;
    double line_stretch_payout = 0;
    double snatch_speed = 0;  // payout rate at line stretch
    SnatchLoad snatch;        // the recorder, fed every dense sample after line stretch
};

// `count_pick_up` false leaves the line's pick-up loss out of the account
// (a negative control: the balance must then fail).
Balance run_snatch(const SnatchCase& c, double t_end, bool count_pick_up = true) {
    const Deployment& d = c.d;
    OpeningSequence seq;
    seq.canopy.nominal_diameter = 10.;
    seq.canopy.stages.resize(1);
    seq.canopy.stages[0].drag_area = 50.;
    seq.canopy.stages[0].fill_constant = 8.;
    seq.line_length = d.line_length;
    seq.extraction_time = 10.;  // the whole run is the snatch
    OpeningState phase;
    phase.phase = OpeningPhase::deploying;

    auto riser = [&](const Bodies& y) {
        const double dx = y[4] - y[0], dz = y[5] - y[1];
        const double s = std::hypot(dx, dz);
        const double rate = (dx * (y[6] - y[2]) + dz * (y[7] - y[3])) / s;
        const RiserForce f = riser_force(s, d.line_length, rate, kStiffness, c.damping);
        return std::array<double, 5>{f.tension + f.damping, dx / s, dz / s, rate, s};
    };
    const double full_line = d.line_length - d.initial_payout;
    auto forebody_mass = [&](const Bodies& y, const OpeningState& ph) {
        if (ph.phase == OpeningPhase::deploying)
            return kForebodyMass +
                   deployment_rates(d, pack_of(y), attach_of(y), 0., 0., 0.).paid_out_mass;
        return kForebodyMass + d.line_mass_per_length * full_line;
    };
    auto pack_mass = [&](const Bodies& y, const OpeningState& ph) {
        if (ph.phase == OpeningPhase::deploying)
            return deployment_rates(d, pack_of(y), attach_of(y), 0., 0., 0.).pack_mass;
        return d.canopy_mass;
    };

    OpeningRun<Bodies> run;
    run.sequence = &seq;
    run.rhs = [&](const Bodies& y, Bodies& dy, double, const OpeningState& ph) {
        dy[0] = y[2];
        dy[1] = y[3];
        if (ph.phase == OpeningPhase::deploying) {
            const DeploymentRates r = deployment_rates(d, pack_of(y), attach_of(y), 0., 0., 0.);
            const double m = kForebodyMass + r.paid_out_mass;
            dy[2] = r.on_forebody.x / m;
            dy[3] = r.on_forebody.z / m;
            dy[4] = r.derivative.x;
            dy[5] = r.derivative.z;
            dy[6] = r.derivative.x_rate;
            dy[7] = r.derivative.z_rate;
            dy[8] = count_pick_up ? r.dissipation_rate
                                  : (r.payout_rate > 0. ? d.brake_force * r.payout_rate : 0.);
        } else {
            const auto [pull, ex, ez, rate, s] = riser(y);
            const double m = kForebodyMass + d.line_mass_per_length * full_line;
            dy[2] = pull * ex / m;
            dy[3] = pull * ez / m;
            dy[4] = y[6];
            dy[5] = y[7];
            dy[6] = -pull * ex / d.canopy_mass;
            dy[7] = -pull * ez / d.canopy_mass;
            dy[8] = s >= d.line_length ? c.damping * rate * rate : 0.;
        }
    };
    run.sample = [&](double, const Bodies& y, const OpeningState&) {
        FlightSample f;
        f.payout_length = std::hypot(y[4] - y[0], y[5] - y[1]);
        return f;
    };
    auto momentum = [&](const Bodies& y, const OpeningState& ph) {
        const double mf = forebody_mass(y, ph), mp = pack_mass(y, ph);
        return std::array<double, 2>{mf * y[2] + mp * y[6], mf * y[3] + mp * y[7]};
    };
    auto energy = [&](const Bodies& y, const OpeningState& ph) {
        const double mf = forebody_mass(y, ph), mp = pack_mass(y, ph);
        double e =
            0.5 * mf * (y[2] * y[2] + y[3] * y[3]) + 0.5 * mp * (y[6] * y[6] + y[7] * y[7]) + y[8];
        if (ph.phase != OpeningPhase::deploying) {
            const double stretch = std::max(riser(y)[4] - d.line_length, 0.);
            e += 0.5 * kStiffness * stretch * stretch;
        }
        return e;
    };

    Bodies y{};
    y[2] = 70.;  // the forebody flies along x
    const PackState p = released_pack(d, attach_of(y), std::cos(c.angle), std::sin(c.angle));
    y[4] = p.x;
    y[5] = p.z;
    y[6] = p.x_rate;
    y[7] = p.z_rate;
    const double total_mass = forebody_mass(y, phase) + pack_mass(y, phase);
    const auto p0 = momentum(y, phase);
    const double p_scale = std::hypot(p0[0], p0[1]);
    const double e0 = energy(y, phase);

    Balance out;
    run.observe = [&](double t0, double t1, const std::function<Bodies(double)>& at,
                      const OpeningState& ph) {
        for (int i = 0; i <= 50; ++i) {
            const Bodies s = at(t0 + (t1 - t0) * i / 50.);
            out.mass_error = std::max(
                out.mass_error, std::fabs(forebody_mass(s, ph) + pack_mass(s, ph) - total_mass));
            const auto pm = momentum(s, ph);
            out.momentum_error =
                std::max(out.momentum_error, std::hypot(pm[0] - p0[0], pm[1] - p0[1]) / p_scale);
            out.energy_error = std::max(out.energy_error, std::fabs(energy(s, ph) - e0) / e0);
            if (ph.phase != OpeningPhase::deploying) {
                out.peak_tension = std::max(out.peak_tension, riser(s)[0]);
                out.snatch.observe(t0 + (t1 - t0) * i / 50., riser(s)[0]);
            }
        }
    };
    double t = 0;
    while (t < t_end) {
        const auto e = run.advance(t, y, t_end, phase);
        if (e && e->kind == OpeningEventKind::line_stretch) {
            out.line_stretch_time = e->time;
            out.line_stretch_bracket = e->bracket;
            out.line_stretch_payout = std::hypot(y[4] - y[0], y[5] - y[1]);
            out.snatch_speed = riser(y)[3];
            out.snatch.start(e->time);
        }
    }
    return out;
}

TEST(SnatchBalance, MassMomentumAndEnergyBalanceThroughPayoutAndSnatch) {
    const SnatchCase c = default_case();
    const Balance b = run_snatch(c, 3.);
    ASSERT_GT(b.line_stretch_time, 0.);
    EXPECT_LT(b.mass_error, 1e-12 * (kForebodyMass + 50.));
    EXPECT_LT(b.momentum_error, 1e-10);
    EXPECT_LT(b.energy_error, 1e-9);
    EXPECT_GT(b.peak_tension, 0.);
}

TEST(SnatchBalance, EnergyBalanceFailsWithoutThePickUpLoss) {
    // Negative control: heavy lines, no brake. Leaving the pick-up loss
    // mu s' |dV|^2 / 2 out of the account shows as an energy error far above
    // the tolerance, so the balance above does test it.
    SnatchCase c = default_case();
    c.d.brake_force = 0.;
    c.d.line_mass_per_length = 1.;
    EXPECT_LT(run_snatch(c, 1.0).energy_error, 1e-9);
    EXPECT_GT(run_snatch(c, 1.0, false).energy_error, 1e-3);
}

TEST(SnatchBalance, LineStretchIsLocatedToANanosecond) {
    // Massless lines and a constant brake: the separation decelerates
    // uniformly, s = l0 + v t - F_b (1/m_f + 1/m_c) t^2 / 2.
    SnatchCase c = default_case();
    c.d.line_mass_per_length = 0.;
    c.angle = 0.;
    const Balance b = run_snatch(c, 1.5);
    const double a = c.d.brake_force * (1. / kForebodyMass + 1. / c.d.canopy_mass);
    const double v = c.d.ejection_speed, gap = c.d.line_length - c.d.initial_payout;
    const double expected = (v - std::sqrt(v * v - 2. * a * gap)) / a;
    EXPECT_NEAR(b.line_stretch_time, expected, 1e-9);
    EXPECT_LE(b.line_stretch_bracket, 1e-12);
    EXPECT_NEAR(b.line_stretch_payout, c.d.line_length, 1e-9);
    EXPECT_NEAR(b.snatch_speed, v - a * expected, 1e-8);
}

class SnatchPeak : public ::testing::TestWithParam<double> {};

TEST_P(SnatchPeak, PeakTensionIsTheTwoMassClosedForm) {
    SnatchCase c = default_case();
    c.damping = GetParam();
    const Balance b = run_snatch(c, 2.);
    ASSERT_GT(b.line_stretch_time, 0.);
    ASSERT_GT(b.snatch_speed, 1.);
    const double m1 =
        kForebodyMass + c.d.line_mass_per_length * (c.d.line_length - c.d.initial_payout);
    const SnatchEstimate e =
        snatch_estimate(m1, c.d.canopy_mass, b.snatch_speed, kStiffness, c.damping);
    ASSERT_GT(e.peak_tension, 1e3);
    EXPECT_NEAR(b.peak_tension, e.peak_tension, 1e-6 * e.peak_tension)
        << "zeta = " << e.damping_ratio;
    // The recorder's first peak is the snatch's, at the closed form's time
    // within the sampling (50 samples a step).
    ASSERT_TRUE(b.snatch.closed());
    EXPECT_NEAR(b.snatch.peak(), e.peak_tension, 1e-6 * e.peak_tension);
    EXPECT_NEAR(b.snatch.time() - b.snatch.line_stretch_time(), e.time_to_peak, 2e-3);
}

// zeta 0.05 (a nylon riser's order), 0.3, and 0.7 (peak at line stretch).
INSTANTIATE_TEST_SUITE_P(Damping, SnatchPeak, ::testing::Values(130., 780., 1820.));

}  // namespace
}  // namespace paraload::test
