// The canopy's air in the model (decelerator.opening, docs/inflation.md §3):
// the added mass and inertia from the shape against a hand calculation, the
// momentum force -dm_a/dt V against the stage law's closed form with the
// forebody's speed held, the decelerator's momentum balance with the force
// on (and off, the negative control), the force off changing nothing, and
// the case's inflation table standing for the shape's air when given.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "heavy_opening_case.hpp"
#include "paraload/dynamics/model.hpp"
#include "paraload/inflation/inflation_schedule.hpp"
#include "paraload/io/case/case_file.hpp"
#include "paraload/run/run_control.hpp"
#include "text_file.hpp"

namespace paraload {
namespace {

using paraload::test::read_text;
using paraload::test::replaced;

const std::string kExamples = std::string(PARALOAD_TEST_DATA) + "/../examples";
constexpr double kFt2 = 0.09290304;
constexpr double kD0 = 151 * 0.3048;
constexpr double kFullArea = 17800 * kFt2;
constexpr double kInitialArea = 15 * kFt2;
constexpr double kDryInertia = 418000 * 1.3558179483314004;  // slug ft^2 in kg m^2

// The shape's keys after include_enclosed_air.
std::string with_opening_keys(std::string text, const std::string& keys) {
    return replaced(std::move(text), "include_enclosed_air = true\n",
                    "include_enclosed_air = true\n" + keys + "\n");
}

IntegratorSettings dopri5() {
    IntegratorSettings s;
    s.method = IntegrationMethod::dopri5;
    s.rtol = 1e-9;
    s.atol = 1e-9;
    return s;
}

struct Step {
    double t;
    State state;
    Evaluation e;
};

std::vector<Step> steps_of(const std::string& text, const IntegratorSettings& settings,
                           RunResult* result = nullptr) {
    const CaseFile f = parse_case_toml(text, "air.toml");
    const Model m = build_model(f.runs.front().input, f.runs.front().options);
    std::vector<Step> steps;
    StepObserver obs;
    obs.on_step = [&](double t, const State& s, const Evaluation& e) {
        steps.push_back({t, s, e});
    };
    const RunResult r = run_case(m, 1, settings, &obs);
    EXPECT_EQ(r.end_reason, EndReason::end_time);
    if (result) *result = r;
    return steps;
}

// The infinite-mass setup of opening_model_test.cpp, in level flight so
// that gravity hardly changes the speed: a 1e7 kg forebody the opening does
// not slow, tail first, one stage (n = 10, j = 2, C_o = 1.3, t_d = 0.5 s)
// to 4 s, past the end of deflation.
std::string infinite_mass_case(const std::string& opening_keys) {
    std::string text = test::heavy_one_stage_case();
    text = replaced(text, "end_time = \"45 s\"", "end_time = \"4 s\"");
    // A stiff riser (and a damper near a third of critical): the decelerator
    // moves with the forebody instead of ringing on the sample's riser.
    text = replaced(text, "stiffness = [30000, 30000]", "stiffness = [3e7, 3e7]");
    text = replaced(text, "damping = \"60 lbf*s/ft\"", "damping = \"1e5 lbf*s/ft\"");
    text = replaced(text, "flight_path = \"-76 deg\"\npitch = \"90 deg\"",
                    "flight_path = \"0 deg\"\npitch = \"180 deg\"");
    text = replaced(text, "{ pitch = \"-76 deg\", flight_path = \"-76 deg\"",
                    "{ pitch = \"0 deg\", flight_path = \"0 deg\"");
    return with_opening_keys(text, opening_keys);
}

double density_of(const Evaluation& e) {
    return 2. * e.decelerator.dynamic_pressure / (e.decelerator.airspeed * e.decelerator.airspeed);
}

// A hemisphere (depth ratio 1) of projected radius R = 0.67 D / 2, D = D0
// sqrt(S / S_full), k_a = 0.5 and the enclosed air: m_a = 1.5 rho (2/3) pi
// R^3. Its inertia about a base diameter is 2/5 m R^2; its centroid 3R/8
// above the base, the pitch axis 2 m below the skirt: I = m (2/5 R^2 - (3R/8)^2
// + (2 + 3R/8)^2). At full open, by hand: D = 46.0248 m, R = 15.4183 m,
// V = 7676.6 m^3.
TEST(OpeningAir, HemisphereAirMassAndInertiaByHand) {
    EXPECT_NEAR(2. / 3. * std::numbers::pi * std::pow(0.67 * kD0 / 2., 3), 7676.6, 0.1);
    const std::string text =
        with_opening_keys(read_text(kExamples + "/reefed_main.toml"), "skirt_offset = \"2 m\"");
    const std::string shape =
        replaced(text, "apparent_mass_coefficient = 1\n", "apparent_mass_coefficient = 0.5\n");
    const std::vector<Step> steps = steps_of(shape, dopri5());
    ASSERT_GT(steps.size(), 100u);
    bool full_open_seen = false;
    for (const Step& s : steps) {
        const double area = s.e.decel_drag_area_at_zero_incidence;
        const double r = 0.67 * kD0 * std::sqrt(area / kFullArea) / 2.;
        const double rho = density_of(s.e);
        const double mass = 1.5 * rho * 2. / 3. * std::numbers::pi * r * r * r;
        EXPECT_NEAR(s.e.inflation.added_mass, mass, 1e-9 * mass) << s.t;
        const double c = 3. / 8. * r;
        const double inertia = mass * (0.4 * r * r - c * c + (2. + c) * (2. + c));
        EXPECT_NEAR(s.e.inflation.pitch_inertia, kDryInertia + inertia,
                    1e-9 * (kDryInertia + inertia))
            << s.t;
        if (area == kFullArea) {
            full_open_seen = true;
            EXPECT_NEAR(s.e.inflation.added_mass, 1.5 * rho * 7676.6, 1e-4 * mass);
        }
        // No force asked: none applied.
        EXPECT_EQ(s.e.decel_air_momentum_force.x, 0.);
        EXPECT_EQ(s.e.decel_air_momentum_force.z, 0.);
    }
    EXPECT_TRUE(full_open_seen);
}

// With S = S0 + (S_i - S0)(tau/t_f)^2 to the peak t_p, then C_o S_i
// C_o^(-(tau - t_p)/t_d), then S_i: m_a = c rho S^(3/2) (V ~ D^3 ~ S^(3/2)),
// so dm_a/dt = 3/2 m_a S'/S and the force is -dm_a/dt V_air: against the
// airspeed while the canopy grows, along it while it relaxes, 0 once steady.
// At a held speed its impulse over the opening is -V0 (m_a,end - m_a,0).
TEST(OpeningAir, MomentumForceIsTheClosedFormOfTheAreaGrowth) {
    RunResult result;
    const std::vector<Step> steps =
        steps_of(infinite_mass_case("momentum_force = true"), dopri5(), &result);
    const double v0 = steps.front().e.decelerator.airspeed;
    const double dl = (kFullArea - kInitialArea) / kFullArea;
    const double tf = 10 * kD0 * std::sqrt(dl) / v0;
    const double tp = tf * std::sqrt((1.3 - kInitialArea / kFullArea) / dl);
    const double td = 0.5;
    std::vector<double> corners;
    for (const Event& e : result.events)
        if (e.kind == EventKind::opening_corner || e.kind == EventKind::opening_steady)
            corners.push_back(e.time);
    ASSERT_EQ(corners.size(), 2u);
    EXPECT_NEAR(corners[0], tp, 1e-9);
    EXPECT_NEAR(corners[1], tp + td, 1e-9);
    int growing = 0, shedding = 0, steady = 0;
    double speed_change = 0, impulse_x = 0, impulse_z = 0, total_rate = 0;
    for (std::size_t i = 0; i < steps.size(); ++i) {
        const Step& s = steps[i];
        speed_change = std::max(speed_change, std::fabs(s.e.decelerator.airspeed / v0 - 1));
        // The state at a corner is the one after it (the rate jumps there).
        double area = kFullArea, rate = 0;
        if (s.t < corners[0]) {
            area = kInitialArea + (kFullArea - kInitialArea) * (s.t / tf) * (s.t / tf);
            rate = 2 * (kFullArea - kInitialArea) * s.t / (tf * tf);
            ++growing;
        } else if (s.t < corners[1]) {
            area = 1.3 * kFullArea * std::pow(1.3, -(s.t - tp) / td);
            rate = -area * std::log(1.3) / td;
            ++shedding;
        } else {
            ++steady;
        }
        const double mass = s.e.inflation.added_mass;
        EXPECT_NEAR(s.e.decel_drag_area_at_zero_incidence, area, 1e-9 * kFullArea) << s.t;
        const double mass_rate = 1.5 * mass * rate / area;
        EXPECT_NEAR(s.e.decel_air_mass_rate, mass_rate, 1e-6 * std::fabs(mass_rate) + 1e-6) << s.t;
        const double fx = -mass_rate * s.state.decelerator.x_rate;  // still air
        const double fz = -mass_rate * s.state.decelerator.z_rate;
        const double scale = 1e-6 * std::hypot(fx, fz) + 1e-3;
        EXPECT_NEAR(s.e.decel_air_momentum_force.x, fx, scale) << s.t;
        EXPECT_NEAR(s.e.decel_air_momentum_force.z, fz, scale) << s.t;
        if (rate == 0) {
            EXPECT_EQ(s.e.decel_air_momentum_force.x, 0.) << s.t;
            EXPECT_EQ(s.e.decel_air_momentum_force.z, 0.) << s.t;
        } else {
            // Along the airspeed: against it while growing, with it while shedding.
            const double along = s.e.decel_air_momentum_force.x * s.state.decelerator.x_rate +
                                 s.e.decel_air_momentum_force.z * s.state.decelerator.z_rate;
            EXPECT_EQ(along<0, rate> 0) << s.t;
        }
        if (i > 0) {
            // A step ending at a corner: its left end's value (the force
            // jumps there; the step is short, as the integrator closes in).
            const bool corner = s.t == corners[0] || s.t == corners[1];
            const Step& p = steps[i - 1];
            const Step& q = corner ? p : s;
            const double h = s.t - p.t;
            impulse_x +=
                0.5 * h * (p.e.decel_air_momentum_force.x + q.e.decel_air_momentum_force.x);
            impulse_z +=
                0.5 * h * (p.e.decel_air_momentum_force.z + q.e.decel_air_momentum_force.z);
            total_rate +=
                0.5 * h * (std::fabs(p.e.decel_air_mass_rate) + std::fabs(q.e.decel_air_mass_rate));
        }
    }
    EXPECT_GT(growing, 10);
    EXPECT_GT(shedding, 3);
    EXPECT_GT(steady, 3);
    // The speed is held to 5 % (the forebody, at the reader's 1e7 kg limit,
    // still slows under the peak's 24 MN), so the impulse is -V0 dm_a within
    // max|V - V0| int |dm_a/dt| dt.
    EXPECT_LT(speed_change, 0.05);
    const Step& first = steps.front();
    const double gained = steps.back().e.inflation.added_mass - first.e.inflation.added_mass;
    const double bound = speed_change * v0 * total_rate;
    EXPECT_NEAR(impulse_x, -first.state.decelerator.x_rate * gained, bound);
    EXPECT_NEAR(impulse_z, -first.state.decelerator.z_rate * gained, bound);
    EXPECT_GT(std::fabs(impulse_x), 10 * bound);
    EXPECT_LT(impulse_x, 0.);  // against the decelerator's flight, toward +x
}

// The decelerator's momentum: (m_p + m_a) dV/dt = F (riser, aero, weight)
// + F_mom, so d((m_p + m_a) V)/dt = F + F_mom + dm_a/dt V = F with the
// force on (still air), dm_a/dt being the shape's rate at constant density
// (docs/inflation.md §3). The change of (m_p + m_a) V over the opening
// equals the impulse of F alone, plus int V (m_a / rho) drho: the air mass
// also grows with the density the decelerator sinks into, which the force
// leaves out by design. The force's impulse carries the air's momentum,
// -int dm_a/dt V dt. Without the force the balance is off by that impulse
// (the negative control).
struct Balance {
    // d((m_p + m_a) V) - int F dt - the density's part below [N s]
    double residual_x = 0, residual_z = 0;
    double impulse_x = 0, impulse_z = 0;            // int F_mom dt [N s]
    double air_momentum_x = 0, air_momentum_z = 0;  // int dm_a/dt V dt [N s]
    // int V (m_a / rho) drho: the air mass's change with the density the
    // decelerator falls through, which the force leaves out [N s].
    double density_x = 0, density_z = 0;
};

// dopri5 with its step held to `max_step`: the drag area's corners are
// accepted states, so the trapezoid rule over the steps integrates smooth
// pieces, to O(h^2).
Balance balance_of(bool force, double max_step) {
    IntegratorSettings settings = dopri5();
    settings.max_step = max_step;
    RunResult result;
    const std::vector<Step> steps =
        steps_of(infinite_mass_case(force ? "momentum_force = true" : ""), settings, &result);
    std::vector<double> corners;
    for (const Event& e : result.events)
        if (e.kind == EventKind::opening_corner || e.kind == EventKind::opening_steady)
            corners.push_back(e.time);
    Balance b;
    const double dry = 155 * 14.593902937206364;  // slug in kg
    struct Rates {
        double fx, fz, mx, mz, ax, az;
    };
    auto rates = [&](const Step& s) {
        const Evaluation& e = s.e;
        const auto& r = e.tether.riser;
        const double pull = e.tether.tension + e.tether.damping_force;
        const BodyState& d = s.state.decelerator;
        return Rates{-pull * r.A / r.LT + e.decel_forces.x,
                     -pull * r.B / r.LT + e.decel_forces.z - e.decel_gravity * dry,
                     e.decel_air_momentum_force.x,
                     e.decel_air_momentum_force.z,
                     e.decel_air_mass_rate * d.x_rate,
                     e.decel_air_mass_rate * d.z_rate};
    };
    double fx = 0, fz = 0;
    for (std::size_t i = 1; i < steps.size(); ++i) {
        const double h = steps[i].t - steps[i - 1].t;
        // A step ending at a corner: its left end's rates (dm_a/dt jumps there).
        const bool corner = std::find(corners.begin(), corners.end(), steps[i].t) != corners.end();
        const Rates a = rates(steps[i - 1]), c = corner ? a : rates(steps[i]);
        fx += 0.5 * h * (a.fx + c.fx);
        fz += 0.5 * h * (a.fz + c.fz);
        b.impulse_x += 0.5 * h * (a.mx + c.mx);
        b.impulse_z += 0.5 * h * (a.mz + c.mz);
        b.air_momentum_x += 0.5 * h * (a.ax + c.ax);
        b.air_momentum_z += 0.5 * h * (a.az + c.az);
        const Step& p = steps[i - 1];
        const Step& q = corner ? p : steps[i];
        const double rho0 = density_of(p.e), rho1 = density_of(q.e);
        const double k0 = p.e.inflation.added_mass / rho0, k1 = q.e.inflation.added_mass / rho1;
        b.density_x += 0.5 * (k0 * p.state.decelerator.x_rate + k1 * q.state.decelerator.x_rate) *
                       (rho1 - rho0);
        b.density_z += 0.5 * (k0 * p.state.decelerator.z_rate + k1 * q.state.decelerator.z_rate) *
                       (rho1 - rho0);
    }
    const Step& s0 = steps.front();
    const Step& s1 = steps.back();
    const double m0 = s0.e.decel_mass, m1 = s1.e.decel_mass;
    b.residual_x =
        m1 * s1.state.decelerator.x_rate - m0 * s0.state.decelerator.x_rate - fx - b.density_x;
    b.residual_z =
        m1 * s1.state.decelerator.z_rate - m0 * s0.state.decelerator.z_rate - fz - b.density_z;
    return b;
}

TEST(OpeningAir, DeceleratorMomentumBalancesWithTheForce) {
    const Balance on = balance_of(true, 1e-3);
    const Balance fine = balance_of(true, 5e-4);
    const Balance off = balance_of(false, 1e-3);
    const double impulse = std::hypot(on.impulse_x, on.impulse_z);
    ASSERT_GT(impulse, 1e5);  // the air's momentum at full open, about V0 m_a
    EXPECT_NEAR(on.impulse_x, -on.air_momentum_x, 1e-9 * impulse);
    EXPECT_NEAR(on.impulse_z, -on.air_momentum_z, 1e-9 * impulse);
    // With the force: only the quadrature's error is left (the trapezoid
    // rule over the riser's ring, the steps closing in on the corners; the
    // integrator's, at 1e-9, is far below): 1.3e-5 of the force's impulse at
    // 1 ms, 5e-6 at 0.5 ms, 2.7e-6 at 0.25 ms (measured): it falls with the
    // step, where a missing term would not.
    const double r_on = std::hypot(on.residual_x, on.residual_z);
    const double r_fine = std::hypot(fine.residual_x, fine.residual_z);
    EXPECT_LT(r_on, 1e-4 * impulse);
    EXPECT_LT(r_fine, 0.6 * r_on);
    // Without it: off by the air's momentum, int dm_a/dt V dt.
    EXPECT_NEAR(off.residual_x, off.air_momentum_x, 1e-4 * impulse);
    EXPECT_NEAR(off.residual_z, off.air_momentum_z, 1e-4 * impulse);
    EXPECT_GT(std::hypot(off.residual_x, off.residual_z), 0.9 * impulse);
}

// momentum_force = false is the model without the key: the same states,
// bit for bit; with the force on, the opening shock is higher.
TEST(OpeningAir, ForceOffChangesNothing) {
    const std::string example = read_text(kExamples + "/reefed_main.toml");
    RunResult plain, off, on;
    IntegratorSettings s;
    s.method = IntegrationMethod::dopri5;
    const std::vector<Step> a = steps_of(example, s, &plain);
    const std::vector<Step> b =
        steps_of(with_opening_keys(example, "momentum_force = false"), s, &off);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a[i].t, b[i].t);
        ASSERT_EQ(a[i].e.tether.tension, b[i].e.tether.tension);
        ASSERT_EQ(a[i].state.decelerator.x_rate, b[i].state.decelerator.x_rate);
        ASSERT_EQ(a[i].e.inflation.added_mass, b[i].e.inflation.added_mass);
    }
    EXPECT_EQ(plain.peak_tension, off.peak_tension);
    steps_of(with_opening_keys(example, "momentum_force = true"), s, &on);
    EXPECT_GT(on.peak_tension, plain.peak_tension);
}

// Stages with the case's inflation table: the stages give the drag area,
// the table the added mass and the pitch inertia against time.
TEST(OpeningAir, TheCasesTableGivesTheAirMassWhenGiven) {
    const std::string sample = read_text(kExamples + "/sample_manual.toml");
    const auto from = sample.find("[decelerator.inflation]");
    const auto to = sample.find("[decelerator.aero]");
    const std::string table = sample.substr(from, to - from);
    std::string text = read_text(kExamples + "/reefed_main.toml");
    text = replaced(text, "[decelerator.aero]\n", table + "[decelerator.aero]\n");
    const CaseFile f = parse_case_toml(text, "table.toml");
    const InflationSchedule schedule = f.runs.front().input.decelerator.inflation;
    ASSERT_EQ(schedule.time.size(), 7u);
    const std::vector<Step> steps = steps_of(text, dopri5());
    const std::vector<Step> shape = steps_of(read_text(kExamples + "/reefed_main.toml"), dopri5());
    for (const Step& s : steps) {
        const InflationState at = inflation_at(schedule, s.t);
        EXPECT_EQ(s.e.inflation.added_mass, at.added_mass) << s.t;
        EXPECT_EQ(s.e.inflation.pitch_inertia, at.pitch_inertia) << s.t;
        EXPECT_EQ(s.e.decel_air_mass_rate, 0.);
        EXPECT_GT(s.e.decel_drag_area_at_zero_incidence, 0.);
    }
    // The drag area is the stages' whichever gives the air: the same at the start.
    EXPECT_EQ(steps.front().e.decel_drag_area_at_zero_incidence,
              shape.front().e.decel_drag_area_at_zero_incidence);
    EXPECT_NE(steps.back().e.inflation.added_mass, shape.back().e.inflation.added_mass);
}

}  // namespace
}  // namespace paraload
