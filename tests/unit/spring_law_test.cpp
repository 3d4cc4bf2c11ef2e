// The riser as a spring and dashpot carrying tension only while stretched
// (eqs. 72-73), and the system spring constant (eqs. 136-138).
#include "paraload/tether/spring_law.hpp"

#include <limits>

#include <gtest/gtest.h>

namespace paraload {
namespace {

TEST(SpringLaw, SlackRiserCarriesNothingEvenWhileStretching) {
    // LT = 15.00 < LT0 = 15.24: no tension and no damping, also with LT' > 0
    // (SUBR: IF(LT.LT.LTO) GO TO 30 / 30 TENS=0. DAMP=0.).
    const RiserForce f = riser_force(15.00, 15.24, 3.0, 557480.0, 875.63);
    EXPECT_EQ(f.tension, 0.0);
    EXPECT_EQ(f.damping, 0.0);
    const RiserForce g = riser_force(15.00, 15.24, -3.0, 557480.0, 875.63);
    EXPECT_EQ(g.tension, 0.0);
    EXPECT_EQ(g.damping, 0.0);
}

TEST(SpringLaw, StretchedRiserTensionAndDamping) {
    // The sample at T = 0.05 s: K = 557486, LT - LT0 = 0.0168 m
    // -> TENS = 9365.8 N; C = 875.63 N s/m, LT' = 0.7 -> DAMP = 612.9 N.
    const RiserForce f = riser_force(15.2568, 15.24, 0.7, 557486.0, 875.63);
    EXPECT_NEAR(f.tension, 557486.0 * 0.0168, 1e-6);
    EXPECT_NEAR(f.damping, 875.63 * 0.7, 1e-9);
    // While stretched the damping follows the sign of LT': negative while the
    // riser shortens (the listing does not limit TENS + DAMP to >= 0).
    const RiserForce r = riser_force(15.2568, 15.24, -20.0, 557486.0, 875.63);
    EXPECT_NEAR(r.damping, -17512.6, 1e-6);
    EXPECT_LT(r.tension + r.damping, 0.0);
    // Exactly at the unstretched length the riser counts as taut (LT < LT0 is
    // false): no tension, but the dashpot acts.
    const RiserForce e = riser_force(15.24, 15.24, 2.0, 557486.0, 875.63);
    EXPECT_EQ(e.tension, 0.0);
    EXPECT_NEAR(e.damping, 1751.26, 1e-9);
}

TEST(SpringLaw, SeriesStiffness) {
    // 2 KS Kb / (2 KS + Kb): lines (two in parallel, 2 KS) in series with Kb.
    EXPECT_DOUBLE_EQ(system_stiffness(1.0, 2.0), 1.0);  // 2 * 2 / (2 + 2)
    EXPECT_DOUBLE_EQ(system_stiffness(3.0, 6.0), 3.0);  // 36 / 12
    // The sample: KKS 437817.1 with KH2 5837561 -> 761421.0 (printed KSPKH2).
    EXPECT_NEAR(system_stiffness(437817.1, 5837561.0), 761421.0, 0.5);
    // Softer than either part.
    const double k = system_stiffness(437817.1, 1527445.0);
    EXPECT_LT(k, 2 * 437817.1);
    EXPECT_LT(k, 1527445.0);
}

TEST(SpringLaw, RigidBridleGivesTwiceTheLineStiffness) {
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_EQ(system_stiffness(437817.1, inf), 2 * 437817.1);
    // ...which is also the limit of a very stiff bridle.
    EXPECT_NEAR(system_stiffness(437817.1, 1e15), 2 * 437817.1, 1e-3);
}

}  // namespace
}  // namespace paraload
