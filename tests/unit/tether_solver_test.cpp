// The confluence-point iteration of SUBR: lagged (1973) and converged
// policies on the sample's first call, one leg going slack either way and
// coming back, a slack riser, and the non-convergence flag.
#include "paraload/tether/tether_solver.hpp"

#include <cmath>
#include <cstring>
#include <vector>

#include <gtest/gtest.h>

#include "paraload/dynamics/equations_of_motion.hpp"
#include "paraload/dynamics/initial_state.hpp"
#include "paraload/dynamics/model.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/tether/bridle_geometry.hpp"
#include "paraload/tether/spring_law.hpp"

namespace paraload {
namespace {

Attitudes attitudes_of(const State& s) {
    return {std::sin(s.forebody.pitch), std::cos(s.forebody.pitch), std::sin(s.decelerator.pitch),
            std::cos(s.decelerator.pitch)};
}

// ---- The manual's sample run, first call (T = 0) --------------------------

struct Sample {
    Model model;
    State state;
};
Sample sample_first_call() {
    const Deck deck = read_deck_file(PARALOAD_TEST_DATA "/validation/data/sample.deck");
    Sample s{build_model(deck.runs.at(0), ModelOptions::listing_1973()), {}};
    s.state = initial_state(s.model);
    return s;
}

TEST(TetherSolver, LaggedPolicyGivesTheManualsFirstTension) {
    // The manual prints TENS 3485.7 N at T = 0 (one decimal): SUBR stretches
    // the bridle with the tension of the unstretched geometry, once, and the
    // pass changes phi by far less than .0083 rad.
    Sample s = sample_first_call();
    TetherMemory memory = initial_call_memory(s.model).tether;
    BodyState decel = s.state.decelerator;
    const TetherSolution t = solve_tether(s.model.tether, s.state, attitudes_of(s.state), memory,
                                          IterationPolicy::listing_1973(), &decel);
    EXPECT_EQ(t.passes, 1);
    EXPECT_TRUE(t.converged);
    EXPECT_EQ(t.configuration, BridleConfiguration::both_legs);
    EXPECT_NEAR(t.tension, 3485.7, 0.05);
    // Printed with it: LT0 15.24, LT 15.25, PHI -4.6 deg, CHI -14.0 deg,
    // DAMP 0.0 (the bodies start with equal velocities), K 557480 (+-1 N/m,
    // see READING-NOTES: the printed K column is reproduced to 1 N/m).
    EXPECT_NEAR(t.unstretched_length, 15.24, 0.005);
    EXPECT_NEAR(t.riser.LT, 15.25, 0.005);
    EXPECT_NEAR(t.riser.PHI * 57.2958, -4.6, 0.05);
    EXPECT_NEAR(t.riser.CHI * 57.2958, -14.0, 0.05);
    EXPECT_NEAR(t.damping_force, 0.0, 0.05);
    EXPECT_NEAR(t.stiffness, 557480.0, 1.0);
    // The memory now holds the stretched bridle: the confluence point moved.
    EXPECT_NE(memory.ends.ABAR, s.model.reference.ends.ABAR);
    EXPECT_EQ(memory.ends.ABAR, t.ends.ABAR);
    // Rigid suspension lines: the decelerator is not moved.
    EXPECT_EQ(decel.x, s.state.decelerator.x);
    EXPECT_EQ(decel.z, s.state.decelerator.z);
}

TEST(TetherSolver, ConvergedPolicyGivesTheFixedPointWhateverTheStart) {
    // Iterated to convergence the first call's tension is about 4053.5 N
    // (READING-NOTES: the literal PHI-PHID test, never converging, runs the
    // iteration to its 10 passes and gives 4053.5; the fully converged fixed
    // point lies 0.13 N below). Tolerance 0.5 N.
    Sample s = sample_first_call();
    const Attitudes att = attitudes_of(s.state);
    TetherMemory from_reference = s.model.reference;
    const TetherSolution a = solve_tether(s.model.tether, s.state, att, from_reference,
                                          IterationPolicy::converged(), nullptr);
    EXPECT_TRUE(a.converged);
    EXPECT_GT(a.passes, 1);
    EXPECT_NEAR(a.tension, 4053.5, 0.5);
    // Start instead from the memory a lagged call leaves (stretched bridle,
    // another K): same configuration, same answer. The iteration stops at a
    // 1e-10 relative tension change, contracting by ~0.4 per pass, so two
    // starts agree to ~1e-9 relative: 1e-5 N.
    TetherMemory lagged = s.model.reference;
    solve_tether(s.model.tether, s.state, att, lagged, IterationPolicy::listing_1973(), nullptr);
    ASSERT_NE(lagged.stiffness, s.model.reference.stiffness);
    const TetherSolution b =
        solve_tether(s.model.tether, s.state, att, lagged, IterationPolicy::converged(), nullptr);
    EXPECT_TRUE(b.converged);
    EXPECT_NEAR(b.tension, a.tension, 1e-5);
    EXPECT_NEAR(b.stiffness, a.stiffness, 1e-4);
    EXPECT_NEAR(b.riser.PHI, a.riser.PHI, 1e-10);
    EXPECT_NEAR(b.ends.ABAR, a.ends.ABAR, 1e-10);
    // And from its own converged result (a memory already at the fixed point).
    const TetherSolution c = solve_tether(s.model.tether, s.state, att, from_reference,
                                          IterationPolicy::converged(), nullptr);
    EXPECT_NEAR(c.tension, a.tension, 1e-5);
}

TEST(TetherSolver, NonConvergenceIsFlaggedWhenPassesRunOut) {
    // One pass allowed and phi moves (by ~1e-6 rad in the sample's first
    // pass) more than the 1e-12 rad tolerance: flagged.
    Sample s = sample_first_call();
    TetherMemory memory = s.model.reference;
    const IterationPolicy one_pass{IterationPolicy::Kind::listing_1973, 1e-12, 0.0, 1};
    const TetherSolution t =
        solve_tether(s.model.tether, s.state, attitudes_of(s.state), memory, one_pass, nullptr);
    EXPECT_EQ(t.passes, 1);
    EXPECT_FALSE(t.converged);
    // The listing's tolerance, with its 10 passes: converged after one.
    TetherMemory again = s.model.reference;
    EXPECT_TRUE(solve_tether(s.model.tether, s.state, attitudes_of(s.state), again,
                             IterationPolicy::listing_1973(), nullptr)
                    .converged);
}

// ---- A hand-built tether: the sample bridle, decelerator end at its c.g. ---

constexpr double kLTR = 15.24;  // 50 ft
constexpr double kKS = 437817.1;

struct Hand {
    TetherParams p;
    BridleGeometry g;
    TetherMemory reference;
};
Hand hand_tether() {
    Hand h;
    Bridle& b = h.p.bridle;
    b.leg1_length = 36.576;
    b.leg2_length = 6.096;
    b.attach1_axial = -12.192;
    b.attach2_axial = 24.384;
    b.attach1_lateral = 1.98118;
    b.attach2_lateral = 1.98118;
    b.leg1_stiffness = 1459390.0;
    b.leg2_stiffness = 5837561.0;
    h.p.suspension = {69.7992, 69.7992, 30.48};
    h.p.riser_length = kLTR;
    h.p.damping = 875.63;
    h.p.line_stiffness = {{0.0}, {kKS}};
    h.p.listing_angles = false;  // atan2 angles, wrapped
    h.p.k = AngleConstants::exact();
    h.g = bridle_geometry(b.leg1_length, b.leg2_length, b, h.p.k);
    h.p.unstretched_stiffness =
        bridle_stiffness(h.g.SIG1, h.g.SIG2, b.leg1_stiffness, b.leg2_stiffness);
    h.p.stiffness_follows_stretch = false;
    // Decelerator confluence point at its c.g. (APBAR = BPBAR = NUP = 0);
    // rigid lines, so SUSPEN's geometry is never recomputed.
    const SuspensionGeometry none{};
    h.reference = initial_tether_memory(
        h.p, h.g, none, system_stiffness(kKS, h.p.unstretched_stiffness.longitudinal));
    return h;
}

// Forebody at the origin, pitch 0; decelerator at distance `reach` from the
// unstretched confluence point, in the direction NU + phi: seen from the
// confluence point the riser pulls off at phi (PHI = pi/2 - LAM - CHI with
// CHI = atan2(A, B) = pi/2 - (NU + phi)).
State pulled(const Hand& h, double phi, double reach) {
    State s;
    const double dir = h.g.NU + phi;
    s.decelerator.x = h.g.A0BAR + reach * std::cos(dir);
    s.decelerator.z = h.g.B0BAR + reach * std::sin(dir);
    return s;
}
const Attitudes kLevel{0.0, 1.0, 0.0, 1.0};

TEST(TetherSolver, HandTetherPullOffAngleIsPhi) {
    const Hand h = hand_tether();
    const State s = pulled(h, 0.3, kLTR + 0.01);
    const RiserKinematics r = riser_kinematics(s, kLevel, h.reference.ends, h.p.k, false);
    EXPECT_NEAR(r.PHI, 0.3, 1e-12);
    EXPECT_NEAR(r.LT, kLTR + 0.01, 1e-12);
}

TEST(TetherSolver, LegOneSlackBeyondSigma2AndBack) {
    // phi = sigma2 + 0.1 rad: the pull passes leg 2's line (leg 2 runs from
    // attach point 2 in the direction NU + sigma2), leg 1 goes slack and the
    // riser with leg 2 acts at attach point 2 (SUBR label 15):
    // ABAR = A2BAR, BBAR = B2BAR, LT0 = LTR + LH2, K = KSPKH2, PHI2 = ETA2,
    // LAM = LAM2.
    const Hand h = hand_tether();
    const Bridle& b = h.p.bridle;
    const double reach = kLTR + 0.5;
    TetherMemory m = h.reference;
    const TetherSolution t = solve_tether(h.p, pulled(h, h.g.SIG2 + 0.1, reach), kLevel, m,
                                          IterationPolicy::converged(), nullptr);
    EXPECT_EQ(t.configuration, BridleConfiguration::at_attach_point2);
    EXPECT_EQ(t.ends.ABAR, b.attach2_axial);
    EXPECT_EQ(t.ends.BBAR, b.attach2_lateral);
    EXPECT_EQ(t.ends.LAM, h.g.LAM2);
    EXPECT_DOUBLE_EQ(t.unstretched_length, kLTR + b.leg2_length);
    EXPECT_DOUBLE_EQ(t.stiffness, system_stiffness(kKS, b.leg2_stiffness));
    EXPECT_NEAR(t.stiffness, 761421.0, 0.5);  // printed KSPKH2
    EXPECT_DOUBLE_EQ(t.sector2, h.g.ETA2);
    EXPECT_TRUE(t.converged);
    // The riser now runs from attach point 2: leg 2 (LH2) and the riser
    // (reach) meet at the confluence point at 0.1 rad, so
    // LT^2 = LH2^2 + reach^2 + 2 LH2 reach cos(0.1).
    const double lt = std::sqrt(b.leg2_length * b.leg2_length + reach * reach +
                                2 * b.leg2_length * reach * std::cos(0.1));
    EXPECT_NEAR(t.riser.LT, lt, 1e-9);
    EXPECT_NEAR(t.tension, t.stiffness * (lt - kLTR - b.leg2_length), 1e-4);
    EXPECT_GT(t.tension, 0.0);
    // Back inside the sector (phi = 0), starting from that memory: both legs
    // again, and the same answer as from the unstretched reference (the
    // converged policy is a function of the state within a configuration).
    const State inside = pulled(h, 0.0, reach);
    const TetherSolution back =
        solve_tether(h.p, inside, kLevel, m, IterationPolicy::converged(), nullptr);
    EXPECT_EQ(back.configuration, BridleConfiguration::both_legs);
    EXPECT_EQ(back.unstretched_length, kLTR);
    TetherMemory fresh = h.reference;
    const TetherSolution ref =
        solve_tether(h.p, inside, kLevel, fresh, IterationPolicy::converged(), nullptr);
    EXPECT_NEAR(back.tension, ref.tension, 1e-5);
    EXPECT_NEAR(sector_limit2(back), sector_limit2(ref), 1e-10);  // SIG2 of the stretched bridle
    EXPECT_NEAR(pull_off_angle(back), pull_off_angle(ref), 1e-10);
    EXPECT_NEAR(back.ends.ABAR, ref.ends.ABAR, 1e-10);
    // Stretched by ~280 kN the bridle moves the confluence point by
    // centimetres, not metres: the pull stays near phi = 0.
    EXPECT_NEAR(pull_off_angle(back), 0.0, 0.01);
    EXPECT_NEAR(back.ends.ABAR, h.g.A0BAR, 0.2);
    EXPECT_GT(back.tension, 0.0);
}

TEST(TetherSolver, LegTwoSlackBelowMinusSigma1AndBack) {
    // phi = -sigma1 - 0.1 rad: past leg 1's line (direction NU - sigma1), leg 2
    // goes slack: ABAR = A1BAR, BBAR = B1BAR, LT0 = LTR + LH1, K = KSPKH1,
    // PHI1 = ETA1, LAM = LAM1.
    const Hand h = hand_tether();
    const Bridle& b = h.p.bridle;
    const double reach = kLTR + 0.5;
    TetherMemory m = h.reference;
    const TetherSolution t = solve_tether(h.p, pulled(h, -h.g.SIG1 - 0.1, reach), kLevel, m,
                                          IterationPolicy::converged(), nullptr);
    EXPECT_EQ(t.configuration, BridleConfiguration::at_attach_point1);
    EXPECT_EQ(t.ends.ABAR, b.attach1_axial);
    EXPECT_EQ(t.ends.BBAR, b.attach1_lateral);
    EXPECT_EQ(t.ends.LAM, h.g.LAM1);
    EXPECT_DOUBLE_EQ(t.unstretched_length, kLTR + b.leg1_length);
    EXPECT_DOUBLE_EQ(t.stiffness, system_stiffness(kKS, b.leg1_stiffness));
    EXPECT_NEAR(t.stiffness, 547271.0, 0.5);  // printed KSPKH1
    EXPECT_DOUBLE_EQ(t.sector1, h.g.ETA1);
    const double lt = std::sqrt(b.leg1_length * b.leg1_length + reach * reach +
                                2 * b.leg1_length * reach * std::cos(0.1));
    EXPECT_NEAR(t.riser.LT, lt, 1e-9);
    EXPECT_GT(t.tension, 0.0);
    const State inside = pulled(h, 0.0, reach);
    const TetherSolution back =
        solve_tether(h.p, inside, kLevel, m, IterationPolicy::converged(), nullptr);
    EXPECT_EQ(back.configuration, BridleConfiguration::both_legs);
    EXPECT_EQ(back.unstretched_length, kLTR);
    TetherMemory fresh = h.reference;
    const TetherSolution ref =
        solve_tether(h.p, inside, kLevel, fresh, IterationPolicy::converged(), nullptr);
    EXPECT_NEAR(back.tension, ref.tension, 1e-5);
    EXPECT_NEAR(sector_limit1(back), sector_limit1(ref), 1e-10);
    EXPECT_NEAR(pull_off_angle(back), pull_off_angle(ref), 1e-10);
    EXPECT_NEAR(pull_off_angle(back), 0.0, 0.01);
}

TEST(TetherSolver, InsideTheSectorBothLegsStayTaut) {
    // Just inside either limit the configuration stays both_legs.
    const Hand h = hand_tether();
    for (double phi : {h.g.SIG2 - 0.02, -h.g.SIG1 + 0.02, 0.0}) {
        TetherMemory m = h.reference;
        const TetherSolution t = solve_tether(h.p, pulled(h, phi, kLTR + 0.05), kLevel, m,
                                              IterationPolicy::converged(), nullptr);
        EXPECT_EQ(t.configuration, BridleConfiguration::both_legs) << phi;
        EXPECT_EQ(t.unstretched_length, kLTR);
        EXPECT_GT(t.tension, 0.0);
    }
}

TEST(TetherSolver, SlackRiserGivesNoTensionAndNoDamping) {
    // The decelerator 0.5 m inside the riser's length, moving away at 3 m/s
    // (LT' > 0): slack, so neither spring nor dashpot acts.
    const Hand h = hand_tether();
    State s = pulled(h, 0.0, kLTR - 0.5);
    s.decelerator.x_rate = 3.0 * std::cos(h.g.NU);
    s.decelerator.z_rate = 3.0 * std::sin(h.g.NU);
    for (const IterationPolicy& policy :
         {IterationPolicy::listing_1973(), IterationPolicy::converged()}) {
        TetherMemory m = h.reference;
        const TetherSolution t = solve_tether(h.p, s, kLevel, m, policy, nullptr);
        EXPECT_GT(t.riser.LTD, 2.9);
        EXPECT_LT(t.riser.LT, t.unstretched_length);
        EXPECT_EQ(t.tension, 0.0);
        EXPECT_EQ(t.damping_force, 0.0);
        // No tension, no stretch: the confluence point stays put.
        EXPECT_NEAR(t.ends.ABAR, h.g.A0BAR, 1e-12);
        EXPECT_NEAR(t.ends.BBAR, h.g.B0BAR, 1e-12);
    }
}

// ---- The converged solve's shortcuts and its failure ---------------------

Model sample_manual() {
    const Deck deck = read_deck_file(PARALOAD_TEST_DATA "/validation/data/sample.deck");
    return build_model(deck.runs.at(0), ModelOptions::manual());
}

TEST(TetherSolver, ConstantSpringTableNeedsNoSubstitution) {
    // A table whose KKS varies by 1e-12 relative takes the substitution;
    // the constant one gives K before the tension. Same answer.
    const Model manual = sample_manual();
    const Sample s{manual, initial_state(manual)};
    TetherParams varying = manual.tether;
    varying.line_stiffness.y.back() *= 1. + 1e-12;
    const Attitudes att = attitudes_of(s.state);
    TetherMemory a = manual.reference, b = manual.reference;
    const TetherSolution constant =
        solve_tether(manual.tether, s.state, att, a, IterationPolicy::converged(), nullptr);
    const TetherSolution substituted =
        solve_tether(varying, s.state, att, b, IterationPolicy::converged(), nullptr);
    EXPECT_TRUE(constant.converged);
    EXPECT_TRUE(substituted.converged);
    EXPECT_EQ(constant.line_stiffness, manual.tether.line_stiffness.y.front());
    EXPECT_NEAR(substituted.tension, constant.tension, 1e-6);
    EXPECT_NEAR(substituted.stiffness, constant.stiffness, 1e-5);
    EXPECT_FALSE(constant.tension_out_of_table);
    // A table ending below the tension: flagged as lookup() flags it.
    TetherParams short_table = manual.tether;
    short_table.line_stiffness.x.back() = 0.5 * constant.tension;
    TetherMemory c = manual.reference;
    EXPECT_TRUE(solve_tether(short_table, s.state, att, c, IterationPolicy::converged(), nullptr)
                    .tension_out_of_table);
}

TEST(TetherSolver, ConvergedNonConvergenceCountsBothAttempts) {
    // Two passes allowed: the Newton-started iteration and then the plain
    // one run out of them (the sample's first call needs 2, the second not
    // by the map, and 4), and the passes of both are reported.
    const Model manual = sample_manual();
    const Sample s{manual, initial_state(manual)};
    IterationPolicy short_policy = IterationPolicy::converged();
    short_policy.max_passes = 2;
    TetherMemory m = manual.reference;
    const TetherSolution t =
        solve_tether(manual.tether, s.state, attitudes_of(s.state), m, short_policy, nullptr);
    EXPECT_FALSE(t.converged);
    EXPECT_EQ(t.passes, 4);
    EXPECT_TRUE(std::isfinite(t.tension));
    // With its 40 the Newton-started one converges alone.
    TetherMemory again = manual.reference;
    const TetherSolution ok = solve_tether(manual.tether, s.state, attitudes_of(s.state), again,
                                           IterationPolicy::converged(), nullptr);
    EXPECT_TRUE(ok.converged);
    EXPECT_EQ(ok.passes, 2);
    EXPECT_TRUE(ok.last_pass_first_order);
}

// The converged solve writes its solution in place without clearing it
// first (converged_bridle.cpp): every member must be set at every call.
// Solved into two solutions filled beforehand with different bytes (0x00:
// zeros and false; 0x01: 7.7e-304 and true), the two must agree member by
// member, for a taut riser (the sample, both legs taut), a leg slack and a
// slack riser, with and without Newton's steps.
bool same_bits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

template <class T>
bool same_doubles(const T& a, const T& b) {
    static_assert(sizeof(T) % sizeof(double) == 0);
    return std::memcmp(&a, &b, sizeof(T)) == 0;  // all doubles: no padding
}

void expect_same_solution(const TetherSolution& a, const TetherSolution& b) {
    // A member added to TetherSolution changes its size: add it here too.
    static_assert(sizeof(TetherSolution) == 296, "compare the new member below");
    EXPECT_TRUE(same_doubles(a.riser, b.riser));
    EXPECT_TRUE(same_doubles(a.ends, b.ends));
    EXPECT_TRUE(same_bits(a.tension, b.tension));
    EXPECT_TRUE(same_bits(a.damping_force, b.damping_force));
    EXPECT_TRUE(same_bits(a.stiffness, b.stiffness));
    EXPECT_TRUE(same_bits(a.line_stiffness, b.line_stiffness));
    EXPECT_TRUE(same_bits(a.unstretched_length, b.unstretched_length));
    EXPECT_TRUE(same_bits(a.sector1, b.sector1));
    EXPECT_TRUE(same_bits(a.sector2, b.sector2));
    EXPECT_EQ(a.configuration, b.configuration);
    EXPECT_EQ(a.passes, b.passes);
    EXPECT_EQ(a.last_pass_first_order, b.last_pass_first_order);
    EXPECT_EQ(a.converged, b.converged);
    EXPECT_EQ(a.behind_bridle, b.behind_bridle);
    EXPECT_EQ(a.tension_out_of_table, b.tension_out_of_table);
    EXPECT_EQ(a.angles_pending, b.angles_pending);
    EXPECT_TRUE(same_doubles(a.pull, b.pull));
}

TEST(TetherSolver, ConvergedSolveWritesEveryMember) {
    const Model manual = sample_manual();
    const Hand h = hand_tether();
    struct Setting {
        const TetherParams* p;
        State s;
        Attitudes att;
        TetherMemory m;
    };
    const State sample = initial_state(manual);
    const std::vector<Setting> settings = {
        {&manual.tether, sample, attitudes_of(sample), manual.reference},
        {&h.p, pulled(h, h.g.SIG2 + 0.1, kLTR + 0.05), kLevel, h.reference},  // leg 1 slack
        {&h.p, pulled(h, 0.0, kLTR - 0.5), kLevel, h.reference},              // riser slack
    };
    IterationPolicy plain = IterationPolicy::converged();
    plain.newton = false;
    for (const Setting& c : settings) {
        for (const IterationPolicy& policy : {IterationPolicy::converged(), plain}) {
            TetherSolution zeros, ones;
            std::memset(static_cast<void*>(&zeros), 0x00, sizeof zeros);
            std::memset(static_cast<void*>(&ones), 0x01, sizeof ones);
            TetherMemory a = c.m, b = c.m;
            solve_tether(*c.p, c.s, c.att, a, policy, nullptr, zeros);
            solve_tether(*c.p, c.s, c.att, b, policy, nullptr, ones);
            expect_same_solution(zeros, ones);
        }
    }
}

}  // namespace
}  // namespace paraload
