// The events a run reports (integrate/events.hpp), each declared once with
// its switching function and the Event it makes: the riser's slack/taut
// switch, the bridle configuration, the reaction control's phase, the
// ends (Z = HHH, T = TTT), and the known times (table corners, TDTC). Both
// drivers use these declarations; they differ only in how they find the
// instant: the adaptive run locates it on its dense output, the fixed-step
// run reports the first step that shows it (`located` false).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "paraload/control/reaction_control.hpp"
#include "paraload/dynamics/equations_of_motion.hpp"
#include "paraload/dynamics/model.hpp"
#include "paraload/integrate/events.hpp"
#include "paraload/run/run_result.hpp"

namespace paraload::run_internal {

// LT - LT0: negative when the riser is slack (inline: both drivers ask at
// every step).
inline double riser_stretch(const Evaluation& e) {
    // While the pack deploys the riser is paying out, not in the model: its
    // end is the opening's line-stretch event, not a sign change here.
    if (e.deployment.active) return -1.;
    return e.tether.riser.LT - e.tether.unstretched_length;
}
inline bool riser_slack(const Evaluation& e) {
    return riser_stretch(e) < 0.;
}

Event riser_event(double t, bool slack, bool located);
Event bridle_event(double t, BridleConfiguration to, bool located);

// The tether's discrete state at an evaluation: what its events switch.
struct TetherMode {
    bool riser_slack = false;
    BridleConfiguration configuration = BridleConfiguration::both_legs;
};
TetherMode tether_mode(const Evaluation& e);
// The riser's and then the bridle's event from `from` to `to` at time t,
// appended to `events`; whether there was any.
bool tether_events(const TetherMode& from, const TetherMode& to, double t, bool located,
                   std::vector<Event>& events);
// The bridle's switching function for a change of configuration from
// `from` to `to`: the distance of the pull angle PHI from the sector limit
// crossed (-PHI1 or PHI2), positive while in `from`, never below 1e-300 in
// magnitude. The riser's is riser_stretch().
double bridle_switching(const Evaluation& e, BridleConfiguration from, BridleConfiguration to);

// The run's end: the altitude's switching function HHH - Z (positive past
// the ground: a state is past the ground where it is > 0), and the end's
// Event ("Z = HHH" located, "Z < HHH" at a step; "T = TTT", "T > TTT").
inline double end_altitude_switching(const RunControl& rc, double altitude) {
    return rc.end_altitude - altitude;
}
Event end_event(EndReason why, double t, const RunControl& rc, bool located);
// The event a change of the reaction control's state is, if any.
std::optional<Event> reaction_control_event(double t, const ReactionControlState& from,
                                            const ReactionControlState& to,
                                            const ReactionControl& p, bool located);

// Interior corners of a piecewise-linear table whose end values are held:
// the breakpoints (time, FORTRAN index) where any column's slope changes,
// strictly inside (lo, hi).
std::vector<std::pair<double, int>> table_corners(const std::vector<double>& x,
                                                  const std::vector<const std::vector<double>*>& ys,
                                                  double lo, double hi);

// A known time: the adaptive run steps to it exactly; a fixed-step run
// reports the first step that passes it.
struct Stop {
    double time;
    EventKind kind;
    std::string description;
};

// The inflation and gust tables' corners and TDTC inside the run, in time order.
std::vector<Stop> known_stops(const Model& m);

}  // namespace paraload::run_internal
