// Aerodynamic coefficients (AERO: bilinear in Mach and |alpha|, CN and Cm
// taking the sign of alpha) and the generalized forces of eqs. 85-90.
#include "paraload/aero/aerodynamic_coefficients.hpp"
#include "paraload/aero/generalized_forces.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

namespace paraload {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A table with two identical Mach rows (Mach 0 and 10), as in the sample.
Table2D sample_table(const std::vector<double>& alpha_deg, const std::vector<double>& row) {
    Table2D t;
    t.mach = {0.0, 10.0};
    for (double a : alpha_deg) t.alpha.push_back(a * kDeg);
    t.values = row;
    t.values.insert(t.values.end(), row.begin(), row.end());
    return t;
}

// The sample forebody (CCA, CCN, CCM, CCMQ at 0 ... 180 deg).
AeroTables sample_forebody() {
    const std::vector<double> a = {0, 45, 80, 90, 110, 135, 180};
    return {sample_table(a, {4.85, 2.3, -0.68, -1.0, -1.2, -1.1, -0.55}),
            sample_table(a, {0, 8.5, 16.5, 17.0, 15.8, 10.0, 0}),
            sample_table(a, {0, -1.0, -0.6, -0.3, 0.4, 1.3, 0.0}),
            sample_table(a, {0, 0, 0, 0, 0, 0, 0})};
}

TEST(Aero, SampleForebodyCoefficientsAt166Degrees) {
    // alpha = 166 deg, Mach 0.6: fraction 31/45 in the 135-180 segment.
    // CA = -1.1 + 0.55 * 31/45 = -0.72111, CN = 10 * 14/45 = 3.1111,
    // CM = 1.3 * 14/45 = 0.40444 (printed -0.72111, 3.1111, 0.4044).
    const Coefficients c = aerodynamic_coefficients(sample_forebody(), 0.6, 166 * kDeg, 0.0);
    EXPECT_NEAR(c.axial, -0.72111, 5e-6);
    EXPECT_NEAR(c.normal, 3.1111, 5e-5);
    EXPECT_NEAR(c.moment, 0.4044, 5e-5);
    EXPECT_EQ(c.damping_moment, 0.0);
    EXPECT_FALSE(c.mach_out_of_range);
    EXPECT_FALSE(c.alpha_out_of_range);
}

TEST(Aero, NormalForceAndMomentTakeTheSignOfAlpha) {
    const AeroTables t = sample_forebody();
    const Coefficients p = aerodynamic_coefficients(t, 0.6, 166 * kDeg, 0.0);
    const Coefficients n = aerodynamic_coefficients(t, 0.6, -166 * kDeg, 0.0);
    EXPECT_EQ(n.axial, p.axial);  // CA is even in alpha
    EXPECT_EQ(n.normal, -p.normal);
    EXPECT_EQ(n.moment, -p.moment);
    EXPECT_EQ(n.damping_moment, p.damping_moment);
    // alpha = -30 deg: CN = -8.5 * 30/45 = -5.6667, CM = -(-1.0 * 30/45) = +0.6667.
    const Coefficients m = aerodynamic_coefficients(t, 0.6, -30 * kDeg, 0.0);
    EXPECT_NEAR(m.normal, -8.5 * 30 / 45, 1e-12);
    EXPECT_NEAR(m.moment, 1.0 * 30 / 45, 1e-12);
    EXPECT_NEAR(m.axial, 4.85 + (2.3 - 4.85) * 30 / 45, 1e-12);
}

TEST(Aero, DeceleratorMomentTransferIsAppliedBeforeTheSign) {
    // Decelerator tables about its confluence point: Cm about the c.g. is
    // CMP + (APBAR / DP) CNP, then the sign of alpha. Sample APBAR = 68.115,
    // DP = 46.0: APBAR / DP = 1.480761. At |alpha| = 5 deg with CNP = 0.5,
    // CMP = 0.1: Cm = 0.1 + 1.480761 * 0.5 = 0.840380; at -5 deg, -0.840380.
    const std::vector<double> a = {0, 10};
    const AeroTables t{sample_table(a, {0.5, 0.5}), sample_table(a, {0.0, 1.0}),
                       sample_table(a, {0.0, 0.2}), sample_table(a, {-0.1, -0.1})};
    const double transfer = 68.115 / 46.0;
    const Coefficients p = aerodynamic_coefficients(t, 0.6, 5 * kDeg, transfer);
    EXPECT_NEAR(p.normal, 0.5, 1e-12);
    EXPECT_NEAR(p.moment, 0.840380, 1e-6);
    const Coefficients n = aerodynamic_coefficients(t, 0.6, -5 * kDeg, transfer);
    EXPECT_NEAR(n.normal, -0.5, 1e-12);
    EXPECT_NEAR(n.moment, -0.840380, 1e-6);
    // Not CMP with its sign plus the transfer of the unsigned CNP
    // (-0.1 + 0.740380 = 0.640380).
    EXPECT_GT(std::fabs(n.moment - 0.640380), 0.1);
    // Zero transfer: the bare table.
    EXPECT_NEAR(aerodynamic_coefficients(t, 0.6, -5 * kDeg, 0.0).moment, -0.1, 1e-12);
}

TEST(Aero, AlphaBeyondTheTableIsHeldAndFlagged) {
    // |alpha| > 180 deg cannot happen after the wrap; but Mach 12 > 10 holds
    // the Mach-10 row and says so.
    const Coefficients c = aerodynamic_coefficients(sample_forebody(), 12.0, 166 * kDeg, 0.0);
    EXPECT_TRUE(c.mach_out_of_range);
    EXPECT_FALSE(c.alpha_out_of_range);
    EXPECT_NEAR(c.axial, -0.72111, 5e-6);
}

TEST(Aero, GeneralizedForcesHandCase) {
    // q = 100, S = 2, d = 3, CA = 0.5, CN = 0.2, Cm = 0.1, Cmq = -2,
    // theta = 30 deg, theta' = 0.4 rad/s, V = 50 m/s:
    //   QX = -q S (CA cos + CN sin) = -200 (0.4330127 + 0.1) = -106.60254
    //   QZ =  q S (CN cos - CA sin) =  200 (0.1732051 - 0.25) = -15.35898
    //   QTHE = q S d (Cm + Cmq theta' d / V) = 600 (0.1 - 0.048) = 31.2
    const Coefficients c{0.5, 0.2, 0.1, -2.0, false, false};
    const double th = 30 * kDeg;
    const BodyForces f =
        aerodynamic_forces(c, 100.0, 2.0, 2.0, 3.0, std::sin(th), std::cos(th), 0.4, 50.0);
    EXPECT_NEAR(f.x, -106.60254, 1e-5);
    EXPECT_NEAR(f.z, -15.35898, 1e-5);
    EXPECT_NEAR(f.pitch, 31.2, 1e-9);
}

TEST(Aero, SampleForebodyXForceAtTimeZero) {
    // q = 11474.61 (printed DY-PR), S = 133 ft^2 = 12.3561 m^2, CA = -0.72111,
    // CN = 10 * 14/45 = 3.111111 (the table; printed 3.1111), theta = 90 deg:
    // QX = -q S (CA cos 90 + CN sin 90) = -141781.4 * 3.111111 = -441097.8;
    // printed QX -441099. Budget: q to 0.005 (0.2 N), S to 5e-5 (1.8 N) -> 2 N.
    const Coefficients c{-0.72111, 10.0 * 14 / 45, 0.40444, 0.0, false, false};
    const double th = 90 * kDeg;
    const BodyForces f = aerodynamic_forces(c, 11474.61, 12.3561, 12.3561, 13 * 0.3048,
                                            std::sin(th), std::cos(th), 0.0, 187.452);
    EXPECT_NEAR(f.x, -441099.0, 2.0);
    // QZ = q S (CN cos 90 - CA sin 90) = 141781.4 * 0.72111 = 102240.0
    // (the manual prints 102249: its theta is 90/57.2958 rad, whose cosine
    // 5.7e-7 times q S CN adds only 0.25 N, so the 9 N are not explained by
    // these inputs; +-0.5 N for q and CA as printed).
    EXPECT_NEAR(f.z, 102240.0, 0.5);
}

TEST(Aero, ZeroRateSpeedGivesNoDampingTerm) {
    const Coefficients c{0.5, 0.2, 0.1, -2.0, false, false};
    const BodyForces f = aerodynamic_forces(c, 100.0, 2.0, 2.0, 3.0, 0.0, 1.0, 0.4, 0.0);
    EXPECT_TRUE(std::isfinite(f.pitch));
    EXPECT_NEAR(f.pitch, 600 * 0.1, 1e-12);  // q S d Cm only
}

TEST(Aero, ZeroNormalAreaDropsTheNormalForceFromXOnly) {
    // The listing's QXP = -DYPRP*(SPI*CAP*CTHEP+SP*CNP*STHEP) with SP = 0.
    const Coefficients c{0.5, 0.2, 0.1, 0.0, false, false};
    const double th = 30 * kDeg;
    const BodyForces full =
        aerodynamic_forces(c, 100.0, 2.0, 2.0, 3.0, std::sin(th), std::cos(th), 0.0, 50.0);
    const BodyForces sp0 =
        aerodynamic_forces(c, 100.0, 2.0, 0.0, 3.0, std::sin(th), std::cos(th), 0.0, 50.0);
    EXPECT_NEAR(sp0.x, -100.0 * 2.0 * 0.5 * std::cos(th), 1e-12);  // -86.60254
    EXPECT_NEAR(full.x - sp0.x, -100.0 * 2.0 * 0.2 * std::sin(th), 1e-12);
    EXPECT_EQ(sp0.z, full.z);
    EXPECT_EQ(sp0.pitch, full.pitch);
}

}  // namespace
}  // namespace paraload

namespace paraload {
namespace {

TEST(Aero, SharedGridLookUpEqualsEachTableOnItsOwnGridExactly) {
    // The one-cell path (the sample's tables share their grid) against the
    // per-table path, at Mach and alpha inside and outside the tables and
    // of both signs, with a moment transfer.
    const AeroTables t = sample_forebody();
    ASSERT_TRUE(tables_share_grid(t));
    for (double mach : {-0.1, 0.0, 0.6, 10.0, 12.0}) {
        for (double deg : {-200., -166., -45., -0.1, 0., 30., 80., 166., 180., 200.}) {
            const Coefficients one = aerodynamic_coefficients(t, true, mach, deg * kDeg, 0.37);
            const Coefficients own = aerodynamic_coefficients(t, false, mach, deg * kDeg, 0.37);
            EXPECT_EQ(one.axial, own.axial) << mach << " " << deg;
            EXPECT_EQ(one.normal, own.normal) << mach << " " << deg;
            EXPECT_EQ(one.moment, own.moment) << mach << " " << deg;
            EXPECT_EQ(one.damping_moment, own.damping_moment) << mach << " " << deg;
            EXPECT_EQ(one.mach_out_of_range, own.mach_out_of_range) << mach << " " << deg;
            EXPECT_EQ(one.alpha_out_of_range, own.alpha_out_of_range) << mach << " " << deg;
        }
    }
}

TEST(Aero, TablesOnDifferentGridsAreEachLookedUpOnTheirOwn) {
    // CN on a coarser alpha grid (0, 90, 180 deg) than CA: not a shared
    // grid, and CN at 45 deg is the midpoint of its own 0-90 segment, not a
    // value read with CA's breakpoints; its flags count too.
    AeroTables t = sample_forebody();
    t.normal = sample_table({0, 90, 180}, {0, 17.0, 0});
    EXPECT_FALSE(tables_share_grid(t));
    const Coefficients c = aerodynamic_coefficients(t, 0.6, 45 * kDeg, 0.0);
    EXPECT_DOUBLE_EQ(c.normal, 8.5);
    EXPECT_DOUBLE_EQ(c.axial, 2.3);
    EXPECT_FALSE(c.alpha_out_of_range);
    t.damping_moment.mach = {0.0, 0.5};
    EXPECT_FALSE(tables_share_grid(t));
    EXPECT_TRUE(aerodynamic_coefficients(t, 0.6, 45 * kDeg, 0.0).mach_out_of_range);
}

}  // namespace
}  // namespace paraload
