// The reduction to the 1973 table: the sample's inflation table (TTI, SSPI)
// is three linear ramps, 0-2 s, 10-14 s and 30-38 s, with flat stretches
// between. The stage law with j = 1, C_o = 1, cutters at 10 s and 30 s
// from line stretch (t = 0) and fill constants n_i = t_f,i V_i^e /
// (D0 sqrt(dlambda_i)) for the sample's decelerator speeds V_i at each
// stage's start follows the table exactly: S_start + (S_i - S_start) tau /
// t_f is the table's linear interpolation.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "paraload/inflation/inflation_schedule.hpp"
#include "paraload/inflation/opening_phases.hpp"

namespace paraload {
namespace {

constexpr double kDiameter = 46.025;  // DP [m]

InflationSchedule sample_schedule() {
    InflationSchedule s;
    s.time = {0, 2, 10, 14, 30, 38, 1000};
    s.area = {2.7871, 371.612, 371.612, 1114.836, 1114.836, 3307.347, 3307.347};
    s.added_mass = {146, 876, 876, 2919, 2919, 8756, 8756};
    s.pitch_inertia = std::vector<double>(7, 566732.76);
    return s;
}

TEST(TableReduction, StagesWithLinearGrowthReproduceTheSampleTable) {
    const InflationSchedule table = sample_schedule();
    // The sample's VP at 0 s and 10 s (CSV); the third speed is a stand-in,
    // the run ends at 14 s: n_3 is fitted to it the same way.
    const std::vector<double> speed = {187.452, 105.74111340459129, 70.};
    const std::vector<double> fill = {2., 4., 8.};
    const std::vector<double> start_area = {2.7871, 371.612, 1114.836};
    const std::vector<double> steady = {371.612, 1114.836, 3307.347};
    OpeningSequence seq;
    seq.canopy.nominal_diameter = kDiameter;
    seq.canopy.initial_drag_area = start_area[0];
    for (int i = 0; i < 3; ++i) {
        ReefStage s;
        s.drag_area = steady[i];
        const double dl = (steady[i] - start_area[i]) / steady.back();
        s.fill_constant = fill[i] * speed[i] / (kDiameter * std::sqrt(dl));
        s.growth_exponent = 1.;
        s.overinflation = 1.;
        if (i < 2)
            s.disreef = {{TriggerQuantity::time_from_line_stretch, TriggerSense::rises_above,
                          i == 0 ? 10. : 30.}};
        seq.canopy.stages.push_back(s);
    }
    ASSERT_TRUE(check_canopy_inflation(seq.canopy).empty());
    FlightSample f;
    f.airspeed = speed[0];
    OpeningState state = start_at_line_stretch(seq, 0., f);
    // The disreefs, applied at their cutter times with the speeds above.
    for (double t = 0.; t <= 60.; t += 0.01) {
        for (const OpeningEvent& e : armed_events(seq, state)) {
            if (e.kind != OpeningEventKind::disreef || e.switching(t, f) < 0.) continue;
            f.airspeed = speed[state.stage + 1];
            const double at = t - e.switching(t, f);  // the cutter's own time
            e.action(at, f, state);
            break;
        }
        EXPECT_NEAR(opening_drag_area(seq, state, t).drag_area, inflation_at(table, t).area,
                    1e-9 * 3307.347)
            << "t = " << t;
    }
    EXPECT_EQ(state.stage, 2);
    // n as the sample implies: 24.4, 19.4 diameters (Knacke's canopies 5-14).
    EXPECT_NEAR(seq.canopy.stages[0].fill_constant, 24.39, 0.01);
    EXPECT_NEAR(seq.canopy.stages[1].fill_constant, 19.39, 0.01);
}

}  // namespace
}  // namespace paraload
