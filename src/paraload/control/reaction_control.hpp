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

// The same state machine in continuous time, for the adaptive runs: each
// transition the state can make is a switching function of the pitch rate
// (and, for the ramp's end, of time) that is negative while the state holds
// and reaches zero where the transition is due. The conditions are those of
// update_reaction_control: on at |rate| >= THEDU, the ramp once |rate|
// falls to THEDL, full again once |rate| > THEDL during
// the ramp, the torque following the rate's sign during the ramp, off at
// TC + DTVC. A driver locates the zeros inside a step and, at every
// accepted state, applies any transition already due there (a state a hair
// past a threshold it was stepped to is still switched).
enum class ReactionControlSwitch {
    on,          // off -> full: |rate| >= THEDU
    ramp,        // full -> ramp (or off when DTVC = 0): |rate| <= THEDL
    full_again,  // ramp -> full: |rate| > THEDL
    reverse,     // ramp: the rate changed sign, the torque follows
};

struct ReactionControlSwitches {
    ReactionControlSwitch list[2];
    int count = 0;
};

// The switches of the state's phase driven by the rate (the ramp's end is
// a time: reaction_control_off_time).
ReactionControlSwitches reaction_control_switches(const ReactionControlState& s);

// The switching function of `w` from state s at pitch rate `rate`.
double reaction_control_switching(const ReactionControlState& s, ReactionControlSwitch w,
                                  double rate, const ReactionControl& p);

// Whether `w` is due at this rate: the switching function is >= 0 (> 0 for
// full_again and reverse, whose conditions are strict).
bool reaction_control_due(const ReactionControlState& s, ReactionControlSwitch w, double rate,
                          const ReactionControl& p);

// The state after `w` made at time t with pitch rate `rate`.
ReactionControlState reaction_control_after(const ReactionControlState& s, ReactionControlSwitch w,
                                            double rate, double t, const ReactionControl& p);

// When the ramp ends (TC + DTVC), for a state in the ramp; +inf otherwise.
double reaction_control_off_time(const ReactionControlState& s, const ReactionControl& p);

// The state at the ramp's end.
ReactionControlState reaction_control_switched_off(const ReactionControlState& s);

}  // namespace paraload
