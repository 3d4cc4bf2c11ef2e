#include "paraload/control/reaction_control.hpp"

#include <cmath>

namespace paraload {
namespace {

double ramp(double tor, double t, double tc, double dtvc) {
    return dtvc > 0. ? tor * (1. - (t - tc) / dtvc) : 0.;
}

}  // namespace

ReactionControlState update_reaction_control(const ReactionControlState& s, double rate, double t,
                                             const ReactionControl& p, bool listing_switch_on) {
    using Phase = ReactionControlState::Phase;
    ReactionControlState n = s;
    const double tor = p.max_torque;
    if (s.torque == 0.) {
        // Off: switch on above THEDU, against the rate.
        if (rate < p.rate_on && rate > -p.rate_on) {
            n.torque = 0.;
            n.phase = Phase::off;
        } else {
            n.torque = rate > p.rate_on ? -tor : tor;
            n.held_until = listing_switch_on ? 0. : t;
            n.phase = n.torque == 0. ? Phase::off : Phase::full;
        }
        return n;
    }
    if (rate > p.rate_off) {
        n.torque = -tor;
        n.held_until = t;
        n.phase = Phase::full;
    } else if (rate < -p.rate_off) {
        n.torque = tor;
        n.held_until = t;
        n.phase = Phase::full;
    } else if (t - s.held_until > p.valve_close_time || p.valve_close_time <= 0.) {
        n.torque = 0.;
        n.phase = Phase::off;
    } else {
        // The valve closes: the torque ramps down, against the rate's sign
        // (a zero rate leaves it as it was).
        if (rate > 0.) n.torque = -ramp(tor, t, s.held_until, p.valve_close_time);
        if (rate < 0.) n.torque = ramp(tor, t, s.held_until, p.valve_close_time);
        n.phase = n.torque == 0. ? Phase::off : Phase::ramp;
    }
    return n;
}

double reaction_torque_at(const ReactionControlState& s, double t, const ReactionControl& p) {
    using Phase = ReactionControlState::Phase;
    if (s.phase == Phase::off) return 0.;
    if (s.phase == Phase::full) return s.torque;
    const double sign = s.torque > 0. ? 1. : -1.;
    const double left = ramp(p.max_torque, t, s.held_until, p.valve_close_time);
    return left > 0. ? sign * std::fmin(left, p.max_torque) : 0.;
}

}  // namespace paraload
