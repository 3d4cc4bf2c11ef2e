// The vector form of the bridle (used by the converged solve) against the
// listing's trigonometric form, eqs. 97-122, and the converged solve against
// the listing's own iteration run to convergence.
#include "paraload/tether/bridle_vector_form.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "paraload/dynamics/initial_state.hpp"
#include "paraload/dynamics/model.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/tether/bridle_geometry.hpp"
#include "paraload/tether/tether_solver.hpp"

namespace paraload {
namespace {

// The sample's bridle (shared/sample/SAMPLE-DECK-NOTES.md).
Bridle sample_bridle() {
    Bridle b;
    b.leg1_length = 36.576;
    b.leg2_length = 6.096;
    b.attach1_axial = -12.192;
    b.attach2_axial = 24.384;
    b.attach1_lateral = 1.98118;
    b.attach2_lateral = 1.98118;
    b.leg1_stiffness = 1459390.;
    b.leg2_stiffness = 5837561.;
    return b;
}

double angle_of(const Vector2& v) {
    return std::atan2(v.y(), v.x());
}

TEST(BridleVectorForm, MatchesTheListingsGeometry) {
    const Bridle b = sample_bridle();
    const AngleConstants k = AngleConstants::exact();
    // Unstretched, and stretched as at the sample's peak tension (~1.3 m on
    // leg 1, 0.3 m on leg 2), and a shortened leg.
    for (const auto& [d1, d2] : {std::pair{0., 0.}, {1.3, 0.3}, {-0.5, 0.1}}) {
        SCOPED_TRACE(d1);
        const BridleGeometry g = bridle_geometry(b.leg1_length + d1, b.leg2_length + d2, b, k);
        const BridleLegs v = bridle_legs(b, b.leg1_length + d1, b.leg2_length + d2);
        EXPECT_NEAR(v.confluence.x(), g.A0BAR, 1e-12);
        EXPECT_NEAR(v.confluence.y(), g.B0BAR, 1e-12);
        // Leg 1 points at NU - SIG1 and leg 2 at NU + SIG2 (Figure 6).
        EXPECT_NEAR(angle_of(v.leg1), g.NU - g.SIG1, 1e-12);
        EXPECT_NEAR(angle_of(v.leg2), g.NU + g.SIG2, 1e-12);
        for (double phi : {-0.3, -0.0811, 0.0, 0.5, 1.2}) {
            const Vector2 pull(std::cos(g.NU + phi), std::sin(g.NU + phi));
            const PullAngles a = pull_angles(v, pull);
            EXPECT_NEAR(a.sin_phi, std::sin(phi), 1e-12);
            EXPECT_NEAR(a.cos_phi, std::cos(phi), 1e-12);
            EXPECT_NEAR(a.sin_sig12, std::sin(g.SIG1 + g.SIG2), 1e-12);
            EXPECT_NEAR(a.sin_sig2_minus_phi, std::sin(g.SIG2 - phi), 1e-12);
            EXPECT_NEAR(a.sin_sig1_plus_phi, std::sin(g.SIG1 + phi), 1e-12);
            // Eqs. 115-118 both ways.
            const LegStretch t =
                leg_stretch(1e6, phi, g.SIG1, g.SIG2, b.leg1_stiffness, b.leg2_stiffness);
            const LegStretch u =
                leg_stretch_from_shares(1e6, a.sin_sig2_minus_phi, a.sin_sig1_plus_phi, a.sin_sig12,
                                        b.leg1_stiffness, b.leg2_stiffness);
            EXPECT_NEAR(t.leg1, u.leg1, 1e-12);
            EXPECT_NEAR(t.leg2, u.leg2, 1e-12);
            // Eqs. 119-120 and 135 as the compliance the converged solve
            // forms: 1 / K_phi of the stretched bridle, and of given KBT,
            // KBL, for a riser of any length along the pull.
            const double kh1 = b.leg1_stiffness, kh2 = b.leg2_stiffness;
            const BridleStiffness st = bridle_stiffness(g.SIG1, g.SIG2, kh1, kh2);
            for (double length : {0.5, 61.0}) {
                const ComplianceRatio c =
                    stretched_compliance_ratio(v, length * pull, 1. / kh1, 1. / kh2);
                EXPECT_NEAR(c.numerator / c.denominator * pull_off_stiffness(st, phi), 1., 1e-12);
                const BridleStiffness fixed{2.5e6, 7.1e6};
                const ComplianceRatio f = fixed_compliance_ratio(
                    v, length * pull, {1. / fixed.transverse, 1. / fixed.longitudinal});
                EXPECT_NEAR(f.numerator / f.denominator * pull_off_stiffness(fixed, phi), 1.,
                            1e-12);
            }
        }
    }
}

TEST(BridleVectorForm, LegsThatCannotMeetGiveNaN) {
    const Bridle b = sample_bridle();
    // 20 + 6 m cannot span the 36.6 m between the attach points.
    const BridleLegs v = bridle_legs(b, 20.0, 6.0);
    EXPECT_TRUE(std::isnan(v.confluence.x()));
    EXPECT_TRUE(std::isnan(bridle_geometry(20.0, 6.0, b, AngleConstants::exact()).A0BAR));
}

TEST(BridleVectorForm, ConvergedSolveIsTheListingIterationsFixedPoint) {
    // The listing's loop, from the same unstretched start, with a tolerance
    // of 1e-14 rad and as many passes as it needs, converges (slowly, ~0.4
    // per pass) to the point the accelerated vector-form solve reaches in a
    // few passes.
    const Deck deck = read_deck_file(PARALOAD_TEST_DATA "/validation/data/sample.deck");
    const Model m = build_model(deck.runs.at(0), ModelOptions::manual());
    State s = initial_state(m);
    // A state with the riser well stretched and pulling off-axis.
    s.decelerator.x -= 0.8;
    s.decelerator.z += 1.5;
    const Attitudes att{std::sin(s.forebody.pitch), std::cos(s.forebody.pitch),
                        std::sin(s.decelerator.pitch), std::cos(s.decelerator.pitch)};
    TetherMemory a = m.reference, b = m.reference;
    const IterationPolicy slow{IterationPolicy::Kind::listing_1973, 1e-14, 0., 400};
    const TetherSolution listed = solve_tether(m.tether, s, att, a, slow, nullptr);
    // The solve's tolerance, 1e-9 m on the stretch, tightened to 1e-12 m
    // for the comparison: the default's last iterate may lie anywhere
    // within 1e-9 m of the fixed point (checked below at that size).
    IterationPolicy tight = IterationPolicy::converged();
    tight.stretch_tolerance = 1e-12;
    const TetherSolution fast = solve_tether(m.tether, s, att, b, tight, nullptr);
    TetherMemory d = m.reference;
    const TetherSolution by_default =
        solve_tether(m.tether, s, att, d, IterationPolicy::converged(), nullptr);
    ASSERT_TRUE(listed.converged);
    ASSERT_TRUE(fast.converged);
    ASSERT_TRUE(by_default.converged);
    EXPECT_GT(fast.tension, 1e5);
    EXPECT_LE(fast.passes, 5);
    EXPECT_LE(by_default.passes, 4);
    EXPECT_GT(listed.passes, 20);
    EXPECT_NEAR(by_default.ends.ABAR, listed.ends.ABAR, 2e-9);
    EXPECT_NEAR(by_default.ends.BBAR, listed.ends.BBAR, 2e-9);
    EXPECT_NEAR(by_default.tension, listed.tension, 2e-9 * by_default.stiffness);
    EXPECT_NEAR(fast.tension, listed.tension, 1e-8 * listed.tension);
    EXPECT_NEAR(pull_off_angle(fast), pull_off_angle(listed), 1e-10);
    EXPECT_NEAR(fast.ends.ABAR, listed.ends.ABAR, 1e-10);
    EXPECT_NEAR(fast.ends.BBAR, listed.ends.BBAR, 1e-10);
    EXPECT_NEAR(sector_limit1(fast), sector_limit1(listed), 1e-10);
    EXPECT_NEAR(sector_limit2(fast), sector_limit2(listed), 1e-10);
    EXPECT_NEAR(fast.stiffness, listed.stiffness, 1e-8 * listed.stiffness);
}

}  // namespace
}  // namespace paraload
