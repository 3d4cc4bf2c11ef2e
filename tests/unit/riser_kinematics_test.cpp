// Riser kinematics: A, B, LT and their rates (eqs. 24-25, 74-78), the angles
// chi, mu, phi (eqs. 94-96) with the listing's B < 0 branches.
#include "paraload/tether/riser_kinematics.hpp"

#include <cmath>
#include <numbers>
#include <utility>

#include <gtest/gtest.h>

namespace paraload {
namespace {

constexpr double kPi = std::numbers::pi;

Attitudes attitudes_of(const State& s) {
    return {std::sin(s.forebody.pitch), std::cos(s.forebody.pitch), std::sin(s.decelerator.pitch),
            std::cos(s.decelerator.pitch)};
}

TEST(RiserKinematics, HandBuiltStateGivesA345Triangle) {
    // Forebody at the origin, pitch 0; its riser end (ABAR, BBAR) = (3, 1).
    // Decelerator c.g. at (10, 6), pitch 90 deg; its end (APBAR, BPBAR) =
    // (3, 1) in its axes, i.e. (-BPBAR, APBAR) = (-1, 3) inertial.
    //   A = 10 - 1 - 0 - 3 = 6,  B = 6 + 3 - 0 - 1 = 8,  LT = 10.
    State s;
    s.decelerator.x = 10.0;
    s.decelerator.z = 6.0;
    s.decelerator.pitch = kPi / 2;
    const Attitudes att{0.0, 1.0, 1.0, 0.0};  // exact sin/cos of 0 and 90 deg
    const RiserEnds e{3.0, 1.0, std::atan2(1.0, 3.0), 3.0, 1.0, std::atan2(1.0, 3.0)};
    const RiserKinematics r = riser_kinematics(s, att, e, AngleConstants::exact(), false);
    EXPECT_DOUBLE_EQ(r.A, 6.0);
    EXPECT_DOUBLE_EQ(r.B, 8.0);
    EXPECT_DOUBLE_EQ(r.LT, 10.0);
    // chi = atan(6/8) = 36.87 deg from the Z axis toward X.
    EXPECT_NEAR(r.CHI, std::atan(0.75), 1e-15);
    // At rest, no rates.
    EXPECT_EQ(r.LTD, 0.0);
    EXPECT_EQ(r.CHID, 0.0);
    // A pure translation of the decelerator along the riser, 2 m/s, gives
    // LT' = 2 and chi' = 0: (XPD, ZPD) = 2 (0.6, 0.8).
    s.decelerator.x_rate = 1.2;
    s.decelerator.z_rate = 1.6;
    const RiserKinematics m = riser_kinematics(s, att, e, AngleConstants::exact(), false);
    EXPECT_NEAR(m.LTD, 2.0, 1e-15);
    EXPECT_NEAR(m.CHID, 0.0, 1e-16);
    // ...and across it, 2 m/s along (0.8, -0.6): LT' = 0, chi' = 2 / 10.
    s.decelerator.x_rate = 1.6;
    s.decelerator.z_rate = -1.2;
    const RiserKinematics c = riser_kinematics(s, att, e, AngleConstants::exact(), false);
    EXPECT_NEAR(c.LTD, 0.0, 1e-15);
    EXPECT_NEAR(c.CHID, 0.2, 1e-15);
    EXPECT_NEAR(c.MUD, -c.CHID, 1e-15);   // MUD = -THEPD - CHID, THEPD = 0
    EXPECT_NEAR(c.PHID, -c.CHID, 1e-15);  // PHID = -THED - CHID
}

// Both bodies moving and turning; the state at time h along the motion.
State moving_state() {
    State s;
    s.forebody = {1.0, 2.0, 0.3, 5.0, -3.0, 0.2};
    s.decelerator = {-10.0, 15.0, -0.4, 4.0, -2.0, -0.7};
    return s;
}
State advanced(State s, double h) {
    for (BodyState* b : {&s.forebody, &s.decelerator}) {
        b->x += b->x_rate * h;
        b->z += b->z_rate * h;
        b->pitch += b->pitch_rate * h;
    }
    return s;
}
const RiserEnds kEnds{23.876, 8.056, 0.3254, 68.115, 0.7, 0.01};

TEST(RiserKinematics, RatesMatchAFiniteDifferenceAlongTheMotion) {
    // Central difference with h = 1e-5 s: truncation h^2/6 |LT'''| with
    // |LT'''| ~ v^3 / LT^2 ~ 60^3 / 30^2 = 240 gives 4e-9; rounding
    // eps LT / h ~ 1e-9. Tolerance 1e-7 (m/s, rad/s).
    const double h = 1e-5;
    const AngleConstants k = AngleConstants::exact();
    const State s = moving_state();
    const RiserKinematics r = riser_kinematics(s, attitudes_of(s), kEnds, k, false);
    const State sp = advanced(s, h), sm = advanced(s, -h);
    const RiserKinematics rp = riser_kinematics(sp, attitudes_of(sp), kEnds, k, false);
    const RiserKinematics rm = riser_kinematics(sm, attitudes_of(sm), kEnds, k, false);
    ASSERT_GT(std::fabs(r.LTD), 1.0);  // the case really moves
    ASSERT_GT(std::fabs(r.CHID), 0.1);
    EXPECT_NEAR(r.LTD, (rp.LT - rm.LT) / (2 * h), 1e-7);
    EXPECT_NEAR(r.AD, (rp.A - rm.A) / (2 * h), 1e-7);
    EXPECT_NEAR(r.BD, (rp.B - rm.B) / (2 * h), 1e-7);
    EXPECT_NEAR(r.CHID, (rp.CHI - rm.CHI) / (2 * h), 1e-7);
    EXPECT_NEAR(r.PHID, (rp.PHI - rm.PHI) / (2 * h), 1e-7);
    EXPECT_NEAR(r.MUD, (rp.MU - rm.MU) / (2 * h), 1e-7);
    // LT is the length of (A, B).
    EXPECT_NEAR(r.LT, std::hypot(r.A, r.B), 1e-12);
}

// A state with the decelerator below the forebody's end (B < 0), on either
// side (A > 0 and A < 0).
State below_state(double side) {
    State s;
    s.forebody = {0.0, 100.0, 0.5, 0.0, 0.0, 0.0};
    s.decelerator = {side * 7.0, 80.0, -1.0, 0.0, 0.0, 0.0};
    return s;
}

TEST(RiserKinematics, NegativeBUsesTheListingBranches) {
    // SUBR: CHI=DATAN(A/B); IF(B.LT.0.) MU=1.5707963-THEP-NUP-CHI;
    //       IF(B.LT.0.) PHI=4.7123889-THE-LAM-CHI.
    const AngleConstants k = AngleConstants::listing_1973();
    for (double side : {1.0, -1.0}) {
        const State s = below_state(side);
        const RiserKinematics r = riser_kinematics(s, attitudes_of(s), kEnds, k, true);
        ASSERT_LT(r.B, 0.0);
        EXPECT_EQ(r.CHI, std::atan(r.A / r.B));
        EXPECT_LT(std::fabs(r.CHI), kPi / 2);  // atan, not atan2
        EXPECT_EQ(r.MU, 1.5707963 - s.decelerator.pitch - kEnds.NUP - r.CHI);
        EXPECT_EQ(r.PHI, 4.7123889 - s.forebody.pitch - kEnds.LAM - r.CHI);
    }
    // B > 0: the -1.5707963 / +1.5707963 branches.
    State up = below_state(1.0);
    up.decelerator.z = 200.0;
    const RiserKinematics r = riser_kinematics(up, attitudes_of(up), kEnds, k, true);
    ASSERT_GT(r.B, 0.0);
    EXPECT_EQ(r.MU, -1.5707963 - up.decelerator.pitch - kEnds.NUP - r.CHI);
    EXPECT_EQ(r.PHI, 1.5707963 - up.forebody.pitch - kEnds.LAM - r.CHI);
}

TEST(RiserKinematics, Atan2AnglesAgreeWithTheListingModulo2Pi) {
    const AngleConstants k = AngleConstants::exact();
    for (double side : {1.0, -1.0}) {
        const State s = below_state(side);
        const RiserKinematics l = riser_kinematics(s, attitudes_of(s), kEnds, k, true);
        const RiserKinematics r = riser_kinematics(s, attitudes_of(s), kEnds, k, false);
        ASSERT_LT(r.B, 0.0);
        EXPECT_EQ(r.CHI, std::atan2(r.A, r.B));
        EXPECT_GT(std::fabs(r.CHI), kPi / 2);  // the decelerator is below
        for (double a : {r.MU, r.PHI}) {
            EXPECT_GT(a, -kPi);
            EXPECT_LE(a, kPi);
        }
        // Same direction: chi differs by pi, mu and phi by a multiple of 2 pi.
        EXPECT_NEAR(std::remainder(r.CHI - l.CHI, kPi), 0.0, 1e-12);
        EXPECT_NEAR(std::remainder(r.MU - l.MU, 2 * kPi), 0.0, 1e-12);
        EXPECT_NEAR(std::remainder(r.PHI - l.PHI, 2 * kPi), 0.0, 1e-12);
        // Length and rates do not depend on the angle convention.
        EXPECT_EQ(r.LT, l.LT);
        EXPECT_EQ(r.CHID, l.CHID);
    }
}

TEST(RiserKinematics, LeverArmsMatchAFiniteDifference) {
    // Eqs. 29-32: dA/dtheta = ABAR sin(theta) + BBAR cos(theta) ... against a
    // central difference in each pitch angle (h = 1e-6 rad, tolerance 1e-7 m).
    const State s = moving_state();
    const RiserLever lever = riser_lever(attitudes_of(s), kEnds);
    const AngleConstants k = AngleConstants::exact();
    const double h = 1e-6;
    auto ab = [&](double dthe, double dthep) {
        State t = s;
        t.forebody.pitch += dthe;
        t.decelerator.pitch += dthep;
        const RiserKinematics r = riser_kinematics(t, attitudes_of(t), kEnds, k, false);
        return std::pair{r.A, r.B};
    };
    const auto [ap, bp] = ab(h, 0.0);
    const auto [am, bm] = ab(-h, 0.0);
    EXPECT_NEAR(lever.DADTHE, (ap - am) / (2 * h), 1e-7);
    EXPECT_NEAR(lever.DBDTHE, (bp - bm) / (2 * h), 1e-7);
    const auto [aq, bq] = ab(0.0, h);
    const auto [an, bn] = ab(0.0, -h);
    EXPECT_NEAR(lever.DADTHP, (aq - an) / (2 * h), 1e-7);
    EXPECT_NEAR(lever.DBDTHP, (bq - bn) / (2 * h), 1e-7);
}

}  // namespace
}  // namespace paraload
