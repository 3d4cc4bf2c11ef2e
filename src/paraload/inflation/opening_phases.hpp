// The opening as a sequence of phases, stowed -> deploying -> line stretch
// -> inflating (stage k) -> steady -> released, whose transitions are
// events: a switching function of (t, state) that rises through zero when
// the transition happens, and an action on the phase state. The driver
// locates the earliest sign change on its dense output, applies that
// event's action and asks for the events armed in the new phase.
//
// This is the minimal event interface the library redesign (issue 13) will
// replace with its own: the switching functions read the model through a
// FlightSample the model computes from its state, and the actions change
// only this component's discrete state (OpeningState); the model hands the
// pack's motion to the decelerator at line stretch (deployment.hpp).
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "paraload/inflation/opening_trigger.hpp"
#include "paraload/inflation/reef_stages.hpp"

namespace paraload {

enum class OpeningPhase { stowed, deploying, line_stretch, inflating, steady, released };

struct OpeningSequence {
    CanopyInflation canopy;
    std::vector<Trigger> deploy;   // any of these: stowed -> deploying (pack released)
    double line_length = 0;        // riser and suspension lines: the payout at line stretch [m]
    double extraction_time = 0;    // line stretch -> the first stage starts (bag strip) [s]
    std::vector<Trigger> release;  // any of these: the decelerator is cut away
};

struct OpeningState {
    OpeningPhase phase = OpeningPhase::stowed;
    int stage = -1;                // inflating / steady: index into canopy.stages
    double line_stretch_time = 0;  // [s], valid from line stretch on
    StageStart stage_start{};
    StageTiming timing{};
};

enum class OpeningEventKind {
    deploy,             // stowed -> deploying
    line_stretch,       // payout reaches the line length
    canopy_extraction,  // line stretch -> inflating (stage 0, or the first not skipped)
    disreef,            // inflating k -> inflating k+1 (or the first not skipped after it)
    drag_area_corner,   // the drag law's slope jumps (peak, end of deflation): no action
    steady,             // the full-open stage has relaxed to its steady drag area
    release,            // -> released
};

struct OpeningEvent {
    OpeningEventKind kind = OpeningEventKind::drag_area_corner;
    std::string description;
    std::function<double(double t, const FlightSample&)> switching;
    std::function<void(double t, const FlightSample&, OpeningState&)> action;  // empty: none
    bool time_only = false;  // the switching function reads only t: step to it exactly
};

// The state at the 1973 start: the riser stretched, the first stage
// starting (the extraction time is a deployment's).
OpeningState start_at_line_stretch(const OpeningSequence& sequence, double t,
                                   const FlightSample& sample);

// The pack just released: deploying to line stretch.
OpeningState start_at_pack_release();

// The events armed in `state`'s phase. They refer to `sequence`, which must
// outlive them.
std::vector<OpeningEvent> armed_events(const OpeningSequence& sequence, const OpeningState& state);

// The decelerator's drag area in `state` at t: 0 before the canopy leaves
// the bag and after release, the initial drag area between line stretch and
// the first stage.
DragAreaSample opening_drag_area(const OpeningSequence& sequence, const OpeningState& state,
                                 double t);

std::string_view phase_name(OpeningPhase phase);

// Problems with the inputs (the canopy's included), each naming its field.
std::vector<std::string> check_opening_sequence(const OpeningSequence& sequence);

}  // namespace paraload
