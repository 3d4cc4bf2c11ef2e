#include "paraload/integrate/events.hpp"

namespace paraload {

std::string_view event_kind_name(EventKind kind) {
    switch (kind) {
        case EventKind::riser_slack:
            return "riser-slack";
        case EventKind::riser_taut:
            return "riser-taut";
        case EventKind::bridle_configuration:
            return "bridle-configuration";
        case EventKind::reaction_control_on:
            return "reaction-control-on";
        case EventKind::reaction_control_ramp:
            return "reaction-control-ramp";
        case EventKind::reaction_control_off:
            return "reaction-control-off";
        case EventKind::reaction_control_reverse:
            return "reaction-control-reverse";
        case EventKind::inflation_breakpoint:
            return "inflation-breakpoint";
        case EventKind::gust_breakpoint:
            return "gust-breakpoint";
        case EventKind::step_switch:
            return "step-switch";
        case EventKind::end_time:
            return "end-time";
        case EventKind::end_altitude:
            return "end-altitude";
        case EventKind::end_release:
            return "end-release";
        case EventKind::opening_stage:
            return "opening-stage";
        case EventKind::opening_corner:
            return "opening-corner";
        case EventKind::opening_steady:
            return "opening-steady";
    }
    return "unknown";
}

}  // namespace paraload
