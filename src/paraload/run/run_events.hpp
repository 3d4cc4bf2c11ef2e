// The events a run reports (integrate/events.hpp) and how each is told
// apart: the riser's slack/taut switch, the bridle configuration, the
// reaction control's phase, and the known times (table corners, TDTC)
// that an adaptive run steps to and a fixed-step run reports as it passes
// them. Shared by the fixed-step and the adaptive runs.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "paraload/control/reaction_control.hpp"
#include "paraload/dynamics/equations_of_motion.hpp"
#include "paraload/dynamics/model.hpp"
#include "paraload/integrate/events.hpp"

namespace paraload::run_internal {

// LT - LT0: negative when the riser is slack.
double riser_stretch(const Evaluation& e);
bool riser_slack(const Evaluation& e);

Event riser_event(double t, bool slack, bool located);
Event bridle_event(double t, BridleConfiguration to, bool located);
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
