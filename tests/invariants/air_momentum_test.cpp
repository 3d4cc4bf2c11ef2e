// The momentum force of the air mass, -dm_a/dt V, as an option: a body of
// mass m under a light canopy on a stiff riser (the Pflanz setting, gravity
// off) carrying the canopy's enclosed and apparent air m_a(t). With the
// option, d((m + m_a) V)/dt = -D: momentum plus drag impulse is conserved.
// Without it (today's model: m_a as inertia only), (m + m_a) dV/dt = -D and
// that balance is off by the integral of dm_a/dt V. The riser load on the
// body, -m dV/dt, is higher with the option while the air mass grows.
#include <algorithm>
#include <array>
#include <cmath>

#include <gtest/gtest.h>

#include "opening_driver.hpp"
#include "paraload/inflation/canopy_air_mass.hpp"

namespace paraload::test {
namespace {

constexpr double kDensity = 1.2;
constexpr double kDragArea = 100.;
constexpr double kSpeed = 80.;
constexpr double kFillTime = 1.;
// D0 for C_D0 = 0.8 at full open.
const double kDiameter = std::sqrt(4. * kDragArea / (M_PI * 0.8));

struct MomentumRun {
    double peak_load = 0;      // max of -m dV/dt [N]
    double balance_error = 0;  // max |(m + m_a) V + int D dt - m V0| / (m V0)
    double final_air_mass = 0;
};

// V and the drag impulse.
using Flight = std::array<double, 2>;

MomentumRun run(double a, bool momentum_force) {
    OpeningSequence seq;
    seq.canopy.nominal_diameter = kDiameter;
    ReefStage full;
    full.drag_area = kDragArea;
    full.fill_constant = kFillTime * kSpeed / kDiameter;
    full.growth_exponent = 2.;
    seq.canopy.stages = {full};
    const CanopyShape shape;  // 0.67 D, hemisphere, k_a = 1, enclosed air included
    const double mass = a * kDensity * kDragArea * kSpeed * kFillTime / 2.;
    FlightSample start;
    start.airspeed = kSpeed;
    OpeningState phase = start_at_line_stretch(seq, 0., start);

    auto air = [&](double t, const OpeningState& ph) {
        const DragAreaSample s = opening_drag_area(seq, ph, t);
        return canopy_air_mass(shape, canopy_diameter(seq.canopy, s.drag_area),
                               canopy_diameter_rate(seq.canopy, s.drag_area, s.rate), kDensity);
    };
    auto acceleration = [&](double t, double v, const OpeningState& ph) {
        const CanopyAirMass m_a = air(t, ph);
        const double drag = 0.5 * kDensity * opening_drag_area(seq, ph, t).drag_area * v * v;
        const double extra = momentum_force ? -air_momentum_force(m_a.mass_rate, v, 0.).x : 0.;
        return -(drag + extra) / (mass + m_a.total);
    };
    OpeningRun<Flight> r;
    r.sequence = &seq;
    r.rhs = [&](const Flight& y, Flight& dy, double t, const OpeningState& ph) {
        dy[0] = acceleration(t, y[0], ph);
        dy[1] = 0.5 * kDensity * opening_drag_area(seq, ph, t).drag_area * y[0] * y[0];
    };
    r.sample = [](double, const Flight& y, const OpeningState&) {
        FlightSample f;
        f.airspeed = y[0];
        return f;
    };
    MomentumRun out;
    r.observe = [&](double t0, double t1, const std::function<Flight(double)>& at,
                    const OpeningState& ph) {
        for (int i = 0; i <= 64; ++i) {
            const double t = t0 + (t1 - t0) * i / 64.;
            const Flight y = at(t);
            out.peak_load = std::max(out.peak_load, -mass * acceleration(t, y[0], ph));
            const double p = (mass + air(t, ph).total) * y[0] + y[1];
            out.balance_error =
                std::max(out.balance_error, std::fabs(p - mass * kSpeed) / (mass * kSpeed));
        }
    };
    double t = 0;
    Flight y{kSpeed, 0.};
    while (t < 4.) r.advance(t, y, 4., phase);
    out.final_air_mass = air(t, phase).total;
    return out;
}

TEST(AirMomentum, WithTheOptionMomentumPlusDragImpulseIsConserved) {
    for (double a : {0.1, 1., 10.}) {
        const MomentumRun with = run(a, true);
        const MomentumRun without = run(a, false);
        EXPECT_LT(with.balance_error, 1e-10) << "A = " << a;
        // Negative control: without it the balance is off by int dm_a/dt V,
        // at least the air mass times the final speed's share.
        EXPECT_GT(without.balance_error, 1e-3) << "A = " << a;
        EXPECT_GT(with.peak_load, without.peak_load) << "A = " << a;
    }
}

}  // namespace
}  // namespace paraload::test
