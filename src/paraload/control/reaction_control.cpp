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

namespace paraload {
namespace {

// The sign of the rate the torque opposes: +1 for a negative torque.
double opposed_sign(const ReactionControlState& s) {
    return s.torque > 0. ? -1. : 1.;
}

}  // namespace

ReactionControlSwitches reaction_control_switches(const ReactionControlState& s) {
    using Phase = ReactionControlState::Phase;
    switch (s.phase) {
        case Phase::off:
            return {{ReactionControlSwitch::on, ReactionControlSwitch::on}, 1};
        case Phase::full:
            return {{ReactionControlSwitch::ramp, ReactionControlSwitch::ramp}, 1};
        case Phase::ramp:
            return {{ReactionControlSwitch::full_again, ReactionControlSwitch::reverse}, 2};
    }
    return {};
}

double reaction_control_switching(const ReactionControlState& s, ReactionControlSwitch w,
                                  double rate, const ReactionControl& p) {
    switch (w) {
        case ReactionControlSwitch::on:
            return std::fabs(rate) - p.rate_on;
        case ReactionControlSwitch::ramp:
            return p.rate_off - std::fabs(rate);
        case ReactionControlSwitch::full_again:
            return std::fabs(rate) - p.rate_off;
        case ReactionControlSwitch::reverse:
            return -opposed_sign(s) * rate;
    }
    return -1.;
}

bool reaction_control_due(const ReactionControlState& s, ReactionControlSwitch w, double rate,
                          const ReactionControl& p) {
    const double g = reaction_control_switching(s, w, rate, p);
    const bool strict =
        w == ReactionControlSwitch::full_again || w == ReactionControlSwitch::reverse;
    return strict ? g > 0. : g >= 0.;
}

ReactionControlState reaction_control_after(const ReactionControlState& s, ReactionControlSwitch w,
                                            double rate, double t, const ReactionControl& p) {
    using Phase = ReactionControlState::Phase;
    ReactionControlState n = s;
    const double tor = p.max_torque;
    switch (w) {
        case ReactionControlSwitch::on:
        case ReactionControlSwitch::full_again:
            n.phase = Phase::full;
            n.torque = rate > 0. ? -tor : tor;
            n.held_until = t;
            break;
        case ReactionControlSwitch::ramp:
            n.held_until = t;
            if (p.valve_close_time > 0.) {
                n.phase = Phase::ramp;  // from full torque, against the rate
                n.torque = rate > 0. ? -tor : tor;
            } else {
                n.phase = Phase::off;
                n.torque = 0.;
            }
            break;
        case ReactionControlSwitch::reverse:
            n.torque = -s.torque;
            break;
    }
    return n;
}

double reaction_control_off_time(const ReactionControlState& s, const ReactionControl& p) {
    return s.phase == ReactionControlState::Phase::ramp ? s.held_until + p.valve_close_time
                                                        : HUGE_VAL;
}

ReactionControlState reaction_control_switched_off(const ReactionControlState& s) {
    ReactionControlState n = s;
    n.phase = ReactionControlState::Phase::off;
    n.torque = 0.;
    return n;
}

}  // namespace paraload
