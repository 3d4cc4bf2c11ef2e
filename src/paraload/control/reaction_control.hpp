// Reaction control on the forebody, manual section II-6c: a torque TOR
// against the pitch rate once |theta'| exceeds THEDU, held until |theta'|
// falls below THEDL, then ramped to zero over DTVC.
#pragma once

#include "paraload/case.hpp"

namespace paraload {

// The listing's state: the torque now (TORQ) and the last time full torque
// was held (TC).
struct ReactionControlState {
    enum class Phase { off, full, ramp };
    double torque = 0;      // TORQ [N m]
    double held_until = 0;  // TC   [s]
    Phase phase = Phase::off;
};

// SUBR's logic, one call: returns the new state for pitch rate `rate` at
// time t. `listing_switch_on`: on switching on, TC = 0 as listed (so a rate
// that drops below THEDL at the next call skips the ramp); otherwise TC = t.
ReactionControlState update_reaction_control(const ReactionControlState& s, double rate, double t,
                                             const ReactionControl& p, bool listing_switch_on);

// The torque at time t within a step that started in state s (used when the
// state advances once per step): full torque stays full, a ramp keeps
// ramping, off stays off.
double reaction_torque_at(const ReactionControlState& s, double t, const ReactionControl& p);

}  // namespace paraload
