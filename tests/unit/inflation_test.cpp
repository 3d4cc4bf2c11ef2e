// The decelerator's inflation schedule against time (AERO), the sample's:
// TTI 0, 2, 10, 14, 30, 38, 1000 s; SSPI 2.7871, 371.612, 371.612, 1114.836,
// 1114.836, 3307.347, 3307.347 m^2; MMA 146, 876, 876, 2919, 2919, 8756,
// 8756 kg; IIYP 566732.76 kg m^2 throughout.
#include "paraload/inflation/inflation_schedule.hpp"

#include <vector>

#include <gtest/gtest.h>

namespace paraload {
namespace {

InflationSchedule sample_schedule() {
    InflationSchedule s;
    s.time = {0, 2, 10, 14, 30, 38, 1000};
    s.area = {2.7871, 371.612, 371.612, 1114.836, 1114.836, 3307.347, 3307.347};
    s.added_mass = {146, 876, 876, 2919, 2919, 8756, 8756};
    s.pitch_inertia = std::vector<double>(7, 566732.76);
    return s;
}

TEST(Inflation, AddedMassGrows18point25KgPerPrintStepDuringTheFirstStage) {
    // (876 - 146) / 2 s = 365 kg/s: 18.25 kg per 0.05 s, the manual's MASSP
    // steps (2408.055, 2426.305, 2444.555, ...).
    const InflationSchedule s = sample_schedule();
    EXPECT_EQ(inflation_at(s, 0.0).added_mass, 146.0);
    for (int i = 0; i < 40; ++i) {
        const double t = 0.05 * i;
        const double step = inflation_at(s, t + 0.05).added_mass - inflation_at(s, t).added_mass;
        EXPECT_NEAR(step, 18.25, 1e-9) << "t = " << t;
    }
    EXPECT_NEAR(inflation_at(s, 0.25).added_mass, 146 + 365 * 0.25, 1e-9);
}

TEST(Inflation, AreaAtOneSecond) {
    // Half-way through 0-2 s: 2.7871 + (371.612 - 2.7871) / 2 = 187.19955 m^2.
    const InflationState i = inflation_at(sample_schedule(), 1.0);
    EXPECT_NEAR(i.area, 187.19955, 1e-9);
    EXPECT_NEAR(i.added_mass, 511.0, 1e-9);
    EXPECT_EQ(i.pitch_inertia, 566732.76);
    EXPECT_FALSE(i.out_of_range);
    // The sample's CAAP = 0.5 SPI at T = 0: 1.4 (printed).
    EXPECT_NEAR(0.5 * inflation_at(sample_schedule(), 0.0).area, 1.4, 0.05);
}

TEST(Inflation, ReefingPlateauIsConstant) {
    const InflationSchedule s = sample_schedule();
    for (double t : {2.0, 2.5, 6.0, 9.99, 10.0}) {
        const InflationState i = inflation_at(s, t);
        EXPECT_EQ(i.area, 371.612) << t;
        EXPECT_EQ(i.added_mass, 876.0) << t;
        EXPECT_FALSE(i.out_of_range) << t;
    }
    // Then the next stage opens: at 12 s half-way to 1114.836.
    EXPECT_NEAR(inflation_at(s, 12.0).area, (371.612 + 1114.836) / 2, 1e-9);
}

TEST(Inflation, PastTheTableEndValuesAreHeldAndFlagged) {
    const InflationSchedule s = sample_schedule();
    const InflationState at_end = inflation_at(s, 1000.0);
    EXPECT_EQ(at_end.area, 3307.347);
    EXPECT_FALSE(at_end.out_of_range);
    const InflationState past = inflation_at(s, 1500.0);
    EXPECT_EQ(past.area, 3307.347);
    EXPECT_EQ(past.added_mass, 8756.0);
    EXPECT_EQ(past.pitch_inertia, 566732.76);
    EXPECT_TRUE(past.out_of_range);
    // Before the start likewise.
    const InflationState before = inflation_at(s, -1.0);
    EXPECT_EQ(before.area, 2.7871);
    EXPECT_TRUE(before.out_of_range);
}

}  // namespace
}  // namespace paraload
