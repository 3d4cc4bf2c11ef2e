// Reaction control (manual II-6c; SUBR before label 42): TOR against the
// pitch rate once |THED| > THEDU, held while |THED| > THEDL, then ramped to
// zero over DTVC. TOR = 1000 N m, THEDU = 9 deg/s, THEDL = 8 deg/s,
// DTVC = 0.01 s.
#include "paraload/control/reaction_control.hpp"

#include <numbers>

#include <gtest/gtest.h>

namespace paraload {
namespace {

using Phase = ReactionControlState::Phase;
constexpr double kDeg = std::numbers::pi / 180.0;

ReactionControl params() {
    return {1000.0, 9.0 * kDeg, 8.0 * kDeg, 0.01};
}

ReactionControlState step(const ReactionControlState& s, double rate_deg, double t,
                          bool listing = false) {
    return update_reaction_control(s, rate_deg * kDeg, t, params(), listing);
}

TEST(ReactionControl, OffBelowTheUpperRate) {
    const ReactionControlState off{};
    for (double r : {0.0, 5.0, -5.0, 8.5, -8.99}) {
        const ReactionControlState s = step(off, r, 0.1);
        EXPECT_EQ(s.torque, 0.0) << r;
        EXPECT_EQ(s.phase, Phase::off) << r;
    }
}

TEST(ReactionControl, OnAboveTheUpperRateAgainstTheRate) {
    const ReactionControlState up = step({}, 10.0, 0.1);
    EXPECT_EQ(up.torque, -1000.0);  // positive rate: -TOR
    EXPECT_EQ(up.phase, Phase::full);
    EXPECT_EQ(up.held_until, 0.1);  // TC = t (not the listing's 0)
    const ReactionControlState down = step({}, -10.0, 0.1);
    EXPECT_EQ(down.torque, 1000.0);
    EXPECT_EQ(down.phase, Phase::full);
}

TEST(ReactionControl, HeldBetweenTheRatesHysteresis) {
    // Switched on at 10 deg/s, the rate falls to 8.5 deg/s (below THEDU,
    // above THEDL): still full torque, TC follows t.
    ReactionControlState s = step({}, 10.0, 0.1);
    s = step(s, 8.5, 0.2);
    EXPECT_EQ(s.torque, -1000.0);
    EXPECT_EQ(s.phase, Phase::full);
    EXPECT_EQ(s.held_until, 0.2);
    // The same 8.5 deg/s from off does not switch it on.
    EXPECT_EQ(step({}, 8.5, 0.2).torque, 0.0);
}

TEST(ReactionControl, RampsToZeroOverDTVCThenOff) {
    // Held at t = 0.2, then |rate| = 7 deg/s < THEDL: TORQ = -TOR (1 - (t - TC)
    // / DTVC): quarter of DTVC (t = 0.2025) -> -750, half (0.205) -> -500.
    ReactionControlState held = step(step({}, 10.0, 0.1), 8.5, 0.2);
    const ReactionControlState q = step(held, 7.0, 0.2025);
    EXPECT_NEAR(q.torque, -750.0, 1e-9);
    EXPECT_EQ(q.phase, Phase::ramp);
    EXPECT_EQ(q.held_until, 0.2);  // the ramp does not move TC
    const ReactionControlState h = step(q, 7.0, 0.205);
    EXPECT_NEAR(h.torque, -500.0, 1e-9);
    EXPECT_EQ(h.phase, Phase::ramp);
    // A negative rate ramps the positive torque the same way.
    ReactionControlState neg = step(step({}, -10.0, 0.1), -8.5, 0.2);
    EXPECT_NEAR(step(neg, -7.0, 0.2025).torque, 750.0, 1e-9);
    // Past DTVC (t - TC = 0.0101 > 0.01): off.
    const ReactionControlState o = step(h, 7.0, 0.2101);
    EXPECT_EQ(o.torque, 0.0);
    EXPECT_EQ(o.phase, Phase::off);
    // ...and staying off at 8.5 deg/s (below THEDU).
    EXPECT_EQ(step(o, 8.5, 0.22).torque, 0.0);
}

TEST(ReactionControl, NewExcursionDuringTheRampRestoresFullTorque) {
    ReactionControlState held = step(step({}, 10.0, 0.1), 8.5, 0.2);
    const ReactionControlState r = step(held, 7.0, 0.2025);
    ASSERT_EQ(r.phase, Phase::ramp);
    // Above THEDL again (8.5 deg/s, still below THEDU): full, TC = t.
    const ReactionControlState f = step(r, 8.5, 0.205);
    EXPECT_EQ(f.torque, -1000.0);
    EXPECT_EQ(f.phase, Phase::full);
    EXPECT_EQ(f.held_until, 0.205);
    // An excursion the other way flips the torque.
    const ReactionControlState g = step(r, -8.5, 0.205);
    EXPECT_EQ(g.torque, 1000.0);
}

TEST(ReactionControl, ListingSwitchOnQuirkSkipsTheRamp) {
    // Listing: switching on sets TC=0. So at t = 0.5 on, at t = 0.505 the
    // rate is 7 deg/s: t - TC = 0.505 > DTVC, off at once, no ramp.
    const ReactionControlState on = step({}, 10.0, 0.5, true);
    EXPECT_EQ(on.torque, -1000.0);
    EXPECT_EQ(on.held_until, 0.0);
    const ReactionControlState l = step(on, 7.0, 0.505, true);
    EXPECT_EQ(l.torque, 0.0);
    EXPECT_EQ(l.phase, Phase::off);
    // With TC = t the same sequence ramps: -1000 (1 - 0.005 / 0.01) = -500.
    const ReactionControlState on2 = step({}, 10.0, 0.5, false);
    EXPECT_EQ(on2.held_until, 0.5);
    const ReactionControlState r = step(on2, 7.0, 0.505, false);
    EXPECT_NEAR(r.torque, -500.0, 1e-9);
    EXPECT_EQ(r.phase, Phase::ramp);
}

TEST(ReactionControl, TorqueWithinAStep) {
    const ReactionControl p = params();
    // Full stays full through the step.
    const ReactionControlState full = step({}, 10.0, 0.1);
    EXPECT_EQ(reaction_torque_at(full, 0.1, p), -1000.0);
    EXPECT_EQ(reaction_torque_at(full, 0.125, p), -1000.0);
    // A ramp that started at TC = 0.2 keeps ramping with t:
    // 0.2025 -> -750, 0.205 -> -500, 0.2075 -> -250, after 0.21 -> 0.
    const ReactionControlState ramp = step(step(full, 8.5, 0.2), 7.0, 0.2025);
    ASSERT_EQ(ramp.phase, Phase::ramp);
    EXPECT_NEAR(reaction_torque_at(ramp, 0.2025, p), -750.0, 1e-9);
    EXPECT_NEAR(reaction_torque_at(ramp, 0.205, p), -500.0, 1e-9);
    EXPECT_NEAR(reaction_torque_at(ramp, 0.2075, p), -250.0, 1e-9);
    EXPECT_EQ(reaction_torque_at(ramp, 0.211, p), 0.0);
    EXPECT_EQ(reaction_torque_at(ramp, 0.3, p), 0.0);
    // A positive ramp the same way.
    const ReactionControlState pos = step(step(step({}, -10.0, 0.1), -8.5, 0.2), -7.0, 0.2025);
    EXPECT_NEAR(reaction_torque_at(pos, 0.205, p), 500.0, 1e-9);
    // Off stays off.
    EXPECT_EQ(reaction_torque_at(ReactionControlState{}, 0.3, p), 0.0);
}

}  // namespace
}  // namespace paraload
