// Bridle geometry (manual III-2, eqs. 97-122) of the sample bridle against
// the manual's printed initial geometry (manual_initial_geometry.csv), and
// the leg loads and spring constants (eqs. 115-120, 135-138).
#include "paraload/tether/bridle_geometry.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "paraload/tether/spring_law.hpp"

namespace paraload {
namespace {

// The sample bridle (LH1 = 120 ft, LH2 = 20 ft, KH1 = 100000 lb/ft,
// KH2 = 400000 lb/ft ...).
Bridle sample_bridle() {
    Bridle b;
    b.leg1_length = 36.576;
    b.leg2_length = 6.096;
    b.attach1_axial = -12.192;
    b.attach2_axial = 24.384;
    b.attach1_lateral = 1.98118;
    b.attach2_lateral = 1.98118;
    b.leg1_stiffness = 1459390.0;
    b.leg2_stiffness = 5837561.0;
    return b;
}
constexpr double kKKS = 437817.1;  // KKS(1) [N/m], 30000 lb/ft

// The manual prints BRIDLE's values to 3 decimals (degrees = rad * 57.2958,
// as BRIDLE converts them): reproduce each to half a unit of the last digit.
constexpr double kHalfUnit = 0.0005 + 1e-9;
constexpr double kDeg = 57.2958;

void expect_printed_geometry(const BridleGeometry& g) {
    EXPECT_NEAR(g.L1, 12.352, kHalfUnit);
    EXPECT_NEAR(g.L2, 24.464, kHalfUnit);
    EXPECT_NEAR(g.DL, 36.576, kHalfUnit);
    EXPECT_NEAR(g.L0, 25.198, kHalfUnit);
    EXPECT_NEAR(g.BET1 * kDeg, 9.230, kHalfUnit);
    EXPECT_NEAR(g.BET2 * kDeg, 4.645, kHalfUnit);
    EXPECT_NEAR(g.EPS1 * kDeg, 9.560, kHalfUnit);
    EXPECT_NEAR(g.EPS2 * kDeg, 85.220, kHalfUnit);
    EXPECT_NEAR(g.ETA1 * kDeg, 161.210, kHalfUnit);
    EXPECT_NEAR(g.ETA2 * kDeg, 90.135, kHalfUnit);
    EXPECT_NEAR(g.SIG1 * kDeg, 9.084, kHalfUnit);
    EXPECT_NEAR(g.SIG2 * kDeg, 76.135, kHalfUnit);
    EXPECT_NEAR(g.LAM1 * kDeg, 170.770, kHalfUnit);
    EXPECT_NEAR(g.LAM2 * kDeg, 4.645, kHalfUnit);
    EXPECT_NEAR(g.LAM0 * kDeg, 18.645, kHalfUnit);
    EXPECT_NEAR(g.NU * kDeg, 18.645, kHalfUnit);
    EXPECT_NEAR(g.A0BAR, 23.876, kHalfUnit);
    EXPECT_NEAR(g.B0BAR, 8.056, kHalfUnit);
}

TEST(Bridle, SampleReproducesThePrintedGeometryWithListingConstants) {
    const Bridle b = sample_bridle();
    expect_printed_geometry(
        bridle_geometry(b.leg1_length, b.leg2_length, b, AngleConstants::listing_1973()));
}

TEST(Bridle, SampleReproducesThePrintedGeometryWithExactConstants) {
    const Bridle b = sample_bridle();
    expect_printed_geometry(
        bridle_geometry(b.leg1_length, b.leg2_length, b, AngleConstants::exact()));
}

TEST(Bridle, SampleSpringConstants) {
    // Printed KSPKB 556571., KSPKH1 547271., KSPKH2 761421. (N/m, integer
    // part printed: half a unit). KSPKH1 = 2 KKS KH1 / (2 KKS + KH1)
    // = 2 * 437817.1 * 1459390 / (875634.2 + 1459390) = 547271.3.
    const Bridle b = sample_bridle();
    for (const AngleConstants& k : {AngleConstants::listing_1973(), AngleConstants::exact()}) {
        const BridleGeometry g = bridle_geometry(b.leg1_length, b.leg2_length, b, k);
        const BridleStiffness s =
            bridle_stiffness(g.SIG1, g.SIG2, b.leg1_stiffness, b.leg2_stiffness);
        EXPECT_NEAR(system_stiffness(kKKS, s.longitudinal), 556571.0, 0.5);
    }
    EXPECT_NEAR(system_stiffness(kKKS, b.leg1_stiffness), 547271.0, 0.5);
    EXPECT_NEAR(system_stiffness(kKKS, b.leg2_stiffness), 761421.0, 0.5);
}

TEST(Bridle, BridleStiffnessIsTheSeriesOfTheLegsResolvedOnTheRiser) {
    // Eqs. 119-120 by hand: a pull T along phi = 0 loads leg 1 with
    // T sin(s2)/sin(s1+s2) and leg 2 with T sin(s1)/sin(s1+s2) (eqs. 115-116);
    // the work balance gives 1/KBL = (sin s2/sin(s1+s2))^2/KH1 +
    // (sin s1/sin(s1+s2))^2/KH2, and KBT likewise with the cosines.
    const double s1 = 0.3, s2 = 1.1, kh1 = 2e6, kh2 = 5e6;
    const BridleStiffness s = bridle_stiffness(s1, s2, kh1, kh2);
    const double d = std::sin(s1 + s2);
    EXPECT_NEAR(s.longitudinal,
                1.0 / (std::pow(std::sin(s2) / d, 2) / kh1 + std::pow(std::sin(s1) / d, 2) / kh2),
                1e-6);
    EXPECT_NEAR(s.transverse,
                1.0 / (std::pow(std::cos(s2) / d, 2) / kh1 + std::pow(std::cos(s1) / d, 2) / kh2),
                1e-6);
}

double distance(double a0, double b0, double a, double b) {
    return std::hypot(a0 - a, b0 - b);
}

TEST(Bridle, ConfluencePointIsOneLegLengthFromEachAttachPoint) {
    const Bridle b = sample_bridle();
    for (const AngleConstants& k : {AngleConstants::listing_1973(), AngleConstants::exact()}) {
        for (double stretch : {0.0, 0.05}) {
            const double lh1 = b.leg1_length + stretch, lh2 = b.leg2_length + 0.5 * stretch;
            const BridleGeometry g = bridle_geometry(lh1, lh2, b, k);
            EXPECT_NEAR(distance(g.A0BAR, g.B0BAR, b.attach1_axial, b.attach1_lateral), lh1, 1e-9);
            EXPECT_NEAR(distance(g.A0BAR, g.B0BAR, b.attach2_axial, b.attach2_lateral), lh2, 1e-9);
            EXPECT_NEAR(std::hypot(g.A0BAR, g.B0BAR), g.L0, 1e-9);
        }
    }
}

TEST(Bridle, LegStretchVanishesForTheLegThatLinesUpWithTheOther) {
    // Eqs. 115-116: DL1 = T sin(s2 - phi) / (KH1 sin(s1 + s2)),
    //               DL2 = T sin(s1 + phi) / (KH2 sin(s1 + s2)).
    const Bridle b = sample_bridle();
    const BridleGeometry g =
        bridle_geometry(b.leg1_length, b.leg2_length, b, AngleConstants::exact());
    const double T = 10000.0, kh1 = b.leg1_stiffness, kh2 = b.leg2_stiffness;
    const double scale = T / kh2;  // the size of a stretch [m]
    // phi = sigma2: the riser pulls along leg 2; leg 1 carries nothing.
    const LegStretch at2 = leg_stretch(T, g.SIG2, g.SIG1, g.SIG2, kh1, kh2);
    EXPECT_NEAR(at2.leg1, 0.0, 1e-14 * scale);
    EXPECT_NEAR(at2.leg2, T / kh2, 1e-12 * scale);  // sin(s1 + s2) / sin(s1 + s2)
    // phi = -sigma1: along leg 1; leg 2 carries nothing.
    const LegStretch at1 = leg_stretch(T, -g.SIG1, g.SIG1, g.SIG2, kh1, kh2);
    EXPECT_NEAR(at1.leg2, 0.0, 1e-14 * scale);
    EXPECT_NEAR(at1.leg1, T / kh1, 1e-12 * scale);
    // An arbitrary phi against the closed forms.
    const double phi = 0.4, d = std::sin(g.SIG1 + g.SIG2);
    const LegStretch s = leg_stretch(T, phi, g.SIG1, g.SIG2, kh1, kh2);
    EXPECT_NEAR(s.leg1, T * std::sin(g.SIG2 - phi) / (kh1 * d), 1e-12 * scale);
    EXPECT_NEAR(s.leg2, T * std::sin(g.SIG1 + phi) / (kh2 * d), 1e-12 * scale);
    // Linear in the tension; no tension, no stretch.
    const LegStretch none = leg_stretch(0.0, phi, g.SIG1, g.SIG2, kh1, kh2);
    EXPECT_EQ(none.leg1, 0.0);
    EXPECT_EQ(none.leg2, 0.0);
}

TEST(Bridle, StretchedBridleMovesTheConfluencePointAwayFromTheBody) {
    const Bridle b = sample_bridle();
    const AngleConstants k = AngleConstants::exact();
    const BridleGeometry g0 = bridle_geometry(b.leg1_length, b.leg2_length, b, k);
    // The sample's T = 0 tension pulling at phi = -4.64 deg.
    const LegStretch d =
        leg_stretch(3485.7, -4.64 / kDeg, g0.SIG1, g0.SIG2, b.leg1_stiffness, b.leg2_stiffness);
    ASSERT_GT(d.leg1, 0.0);
    ASSERT_GT(d.leg2, 0.0);
    const BridleGeometry g = bridle_geometry(b.leg1_length + d.leg1, b.leg2_length + d.leg2, b, k);
    EXPECT_GT(g.L0, g0.L0);
    // The legs meet further out: the confluence point moves outward from the
    // line through the attach points (B0BAR grows, the attach points being
    // at B = 1.98 m) by about the stretch (millimetres).
    EXPECT_GT(g.B0BAR, g0.B0BAR);
    EXPECT_LT(g.L0 - g0.L0, d.leg1 + d.leg2);
}

TEST(Bridle, PullOffStiffnessIsKBLAlongAndKBTAcross) {
    // Eq. 135: K_phi = KBL KBT / (KBT cos^2 phi + KBL sin^2 phi).
    const BridleStiffness s{4811767.0, 1527445.0};
    EXPECT_NEAR(pull_off_stiffness(s, 0.0), s.longitudinal, 1e-9 * s.longitudinal);
    EXPECT_NEAR(pull_off_stiffness(s, std::numbers::pi / 2), s.transverse, 1e-9 * s.transverse);
    EXPECT_NEAR(pull_off_stiffness(s, -std::numbers::pi / 2), s.transverse, 1e-9 * s.transverse);
    // 45 deg: 2 KBL KBT / (KBL + KBT) = 2318960.6.
    EXPECT_NEAR(pull_off_stiffness(s, std::numbers::pi / 4),
                2 * s.longitudinal * s.transverse / (s.longitudinal + s.transverse), 1e-6);
}

TEST(Bridle, LegsTooShortToMeetGiveNonFiniteGeometry) {
    // DL = 36.576 m: legs of 10 m and 6 m cannot reach each other.
    const Bridle b = sample_bridle();
    const BridleGeometry g = bridle_geometry(10.0, 6.0, b, AngleConstants::exact());
    EXPECT_FALSE(std::isfinite(g.EPS1));
    EXPECT_FALSE(std::isfinite(g.A0BAR));
    EXPECT_FALSE(std::isfinite(g.B0BAR));
    EXPECT_FALSE(std::isfinite(g.SIG1));
    // The attach-point geometry does not depend on the legs.
    EXPECT_NEAR(g.DL, 36.576, 1e-9);
}

}  // namespace
}  // namespace paraload
