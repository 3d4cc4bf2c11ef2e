// The discontinuities a run meets, with their times: what RunResult::events
// lists. Under dopri5 each one is located (a state event bracketed on the
// dense output to IntegratorSettings::event_time_tolerance, a known time
// stepped to exactly) and the integration restarts there; under rk4 each is
// reported at the first step that sees it (`located` false).
#pragma once

#include <string>
#include <string_view>

namespace paraload {

enum class EventKind {
    riser_slack,               // LT - LT0 falls through zero: no tension
    riser_taut,                // LT - LT0 rises through zero
    bridle_configuration,      // a bridle leg goes slack or taut again (the pull leaves or
                               // enters the sector -SIG1 < PHI < SIG2)
    reaction_control_on,       // |THED| reaches THEDU: full torque
    reaction_control_ramp,     // |THED| falls to THEDL: the valve closes over DTVC
    reaction_control_off,      // T = TC + DTVC: the ramp ends
    reaction_control_reverse,  // THED changes sign during the ramp: the torque follows
    inflation_breakpoint,      // T = TTI(i): a corner of the inflation table
    gust_breakpoint,           // T = TTG(i)
    step_switch,               // T = TDTC: DT2 and DTP2 from here on
    end_time,                  // T = TTT (rk4: the first T > TTT)
    end_altitude,              // Z = HHH (rk4: the first Z < HHH)
    end_release,               // the decelerator released (decelerator.opening.release)
    // Inflation by stages (decelerator.opening): a stage starts (line
    // stretch, a disreef), the drag area's slope jumps (overinflation peak,
    // a stage steady), the full-open stage is steady.
    opening_stage,
    opening_corner,
    opening_steady,
};

struct Event {
    double time = 0;  // [s]
    EventKind kind = EventKind::end_time;
    std::string description;  // one line, e.g. "bridle leg LH2 slack (PHI < -PHI1)"
    bool located = true;      // false: step resolution (fixed-step runs)
};

// A short stable name: "riser-slack", "bridle-configuration", ...
std::string_view event_kind_name(EventKind kind);

}  // namespace paraload
