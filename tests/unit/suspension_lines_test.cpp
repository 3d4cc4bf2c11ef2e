// Suspension-line geometry (manual III-3, eqs. 123-134) of the sample
// decelerator: LS1 = LS2 = 229 ft = 69.7992 m, DLP = 100 ft = 30.48 m.
#include "paraload/tether/suspension_lines.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace paraload {
namespace {

constexpr double kLS = 69.7992, kDLP = 30.48;
constexpr double kDeg = 57.2958;             // as SUSPEN prints
constexpr double kHalfUnit = 0.0005 + 1e-9;  // printed to 3 decimals

TEST(Suspension, SampleReproducesThePrintedGeometry) {
    // Printed: LOP 68.115, LAMOP 90.000, NUP 0.000, APBAR 68.115, BPBAR 0.000,
    // EPS1P = EPS2P = 77.388. By hand: cos EPS = (DLP/2)/LS = 15.24/69.7992,
    // EPS = 77.3884 deg; LOP = sqrt(69.7992^2 - 15.24^2) = 68.1151.
    for (const AngleConstants& k : {AngleConstants::listing_1973(), AngleConstants::exact()}) {
        const SuspensionGeometry g = suspension_geometry(kLS, kLS, kDLP, k);
        EXPECT_NEAR(g.LOP, 68.115, kHalfUnit);
        EXPECT_NEAR(g.LOP, std::sqrt(kLS * kLS - 15.24 * 15.24), 1e-9);
        EXPECT_NEAR(g.LAMOP * kDeg, 90.000, kHalfUnit);
        EXPECT_NEAR(g.NUP * kDeg, 0.000, kHalfUnit);
        EXPECT_NEAR(g.APBAR, 68.115, kHalfUnit);
        EXPECT_NEAR(g.BPBAR, 0.000, kHalfUnit);
        EXPECT_NEAR(g.EPSP1 * kDeg, 77.388, kHalfUnit);
        EXPECT_NEAR(g.EPSP2 * kDeg, 77.388, kHalfUnit);
        EXPECT_NEAR(std::cos(g.EPSP1), 15.24 / kLS, 1e-12);
    }
}

TEST(Suspension, EqualLinesShareTheTensionEqually) {
    // Equal lines, pull along the axis (mu = 0, NUP = 0): each line makes
    // the angle 90 deg - EPS with the riser, so the balance along the riser
    // 2 F sin(EPS) = T gives F = T / (2 sin EPS) and a stretch
    // F / KS = T / (2 KS sin EPS). Eq. 132 gives the same:
    // T cos(EPS) / (KS sin(2 EPS)) = T / (2 KS sin EPS).
    const SuspensionGeometry g = suspension_geometry(kLS, kLS, kDLP, AngleConstants::exact());
    const double T = 3485.7, ks = 437817.1;
    const LineStretch d = line_stretch(T, ks, 0.0, g);
    const double expected = T / (2 * ks * std::sin(g.EPSP1));  // [m]
    EXPECT_GT(d.line1, 0.0);
    EXPECT_NEAR(d.line1, d.line2, 1e-15);
    EXPECT_NEAR(d.line1, expected, 1e-12);
    // sin EPS = LOP / LS: 3485.7 * 69.7992 / (2 * 437817.1 * 68.1151) = 4.07919e-3.
    EXPECT_NEAR(d.line1, 4.07919e-3, 1e-8);
}

TEST(Suspension, PullToOneSideLoadsThatSideMore) {
    const SuspensionGeometry g = suspension_geometry(kLS, kLS, kDLP, AngleConstants::exact());
    const LineStretch plus = line_stretch(1000.0, 437817.1, 0.2, g);
    const LineStretch minus = line_stretch(1000.0, 437817.1, -0.2, g);
    EXPECT_NE(plus.line1, plus.line2);
    // Mirror symmetry: mu -> -mu swaps the lines.
    EXPECT_NEAR(plus.line1, minus.line2, 1e-15);
    EXPECT_NEAR(plus.line2, minus.line1, 1e-15);
}

TEST(Suspension, UnequalLinesTiltTheConfluencePoint) {
    // Skirt points at y = -DLP/2 (line 1) and +DLP/2 (line 2) from the c.g.:
    // the confluence point P = (x, y) with |P - S1| = LS1, |P - S2| = LS2
    // gives y = (LS1^2 - LS2^2) / (2 DLP), x = sqrt(LS1^2 - (y + DLP/2)^2).
    // LAMOP is the angle between S2 and P seen from the c.g., cos LAMOP =
    // y / LOP, so NUP = LAMOP - pi/2 = -asin(y / LOP), APBAR = x, BPBAR = -y.
    // LS1 = 70, LS2 = 69: y = 139 / 60.96 = 2.28018, x = 67.7539.
    const double ls1 = 70.0, ls2 = 69.0;
    const double y = (ls1 * ls1 - ls2 * ls2) / (2 * kDLP);
    const double x = std::sqrt(ls1 * ls1 - (y + kDLP / 2) * (y + kDLP / 2));
    const SuspensionGeometry g = suspension_geometry(ls1, ls2, kDLP, AngleConstants::exact());
    EXPECT_NEAR(g.LOP, std::hypot(x, y), 1e-9);
    EXPECT_NEAR(g.NUP, -std::atan2(y, x), 1e-12);
    EXPECT_NEAR(g.APBAR, x, 1e-9);
    EXPECT_NEAR(g.BPBAR, -y, 1e-9);
    EXPECT_LT(g.NUP, -0.03);  // -1.93 deg
    // Swapping the lines mirrors the tilt.
    const SuspensionGeometry m = suspension_geometry(ls2, ls1, kDLP, AngleConstants::exact());
    EXPECT_NEAR(m.NUP, -g.NUP, 1e-12);
    EXPECT_NEAR(m.BPBAR, -g.BPBAR, 1e-9);
}

}  // namespace
}  // namespace paraload
