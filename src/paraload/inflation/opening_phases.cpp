#include "paraload/inflation/opening_phases.hpp"

#include <cmath>
#include <cstdio>

namespace paraload {

namespace {

// Enter `stage`, or the first stage from it that is not skipped; a skipped
// stage takes no time, so its successor starts from the same conditions.
void enter_stage(const OpeningSequence& seq, OpeningState& s, int stage, double t, double drag_area,
                 double airspeed) {
    const int last = static_cast<int>(seq.canopy.stages.size()) - 1;
    while (stage < last && seq.canopy.stages[stage].skipped) ++stage;
    s.phase = OpeningPhase::inflating;
    s.stage = stage;
    s.stage_start = {t, drag_area, airspeed};
    s.timing = stage_timing(seq.canopy, stage, s.stage_start);
    if (stage == last && s.timing.end_time <= 0.) s.phase = OpeningPhase::steady;
}

void extract_canopy(const OpeningSequence& seq, OpeningState& s, double t,
                    const FlightSample& sample) {
    enter_stage(seq, s, 0, t, seq.canopy.initial_drag_area, sample.airspeed);
}

void add_triggers(std::vector<OpeningEvent>& out, const std::vector<Trigger>& triggers,
                  OpeningEventKind kind, const std::string& what, double line_stretch_time,
                  const std::function<void(double, const FlightSample&, OpeningState&)>& action) {
    for (const Trigger& tr : triggers) {
        OpeningEvent e;
        e.kind = kind;
        e.description = what + " (" + describe(tr) + ")";
        e.switching = [tr, line_stretch_time](double t, const FlightSample& f) {
            return trigger_switching(tr, t, line_stretch_time, f);
        };
        e.action = action;
        e.time_only = tr.quantity == TriggerQuantity::time ||
                      tr.quantity == TriggerQuantity::time_from_line_stretch;
        out.push_back(std::move(e));
    }
}

OpeningEvent at_time(OpeningEventKind kind, std::string description, double when) {
    OpeningEvent e;
    e.kind = kind;
    e.description = std::move(description);
    e.switching = [when](double t, const FlightSample&) { return t - when; };
    e.time_only = true;
    return e;
}

}  // namespace

OpeningState start_at_line_stretch(const OpeningSequence& seq, double t,
                                   const FlightSample& sample) {
    OpeningState s;
    s.line_stretch_time = t;
    extract_canopy(seq, s, t, sample);
    return s;
}

OpeningState start_at_pack_release() {
    OpeningState s;
    s.phase = OpeningPhase::deploying;
    return s;
}

std::vector<OpeningEvent> armed_events(const OpeningSequence& seq, const OpeningState& state) {
    std::vector<OpeningEvent> out;
    const double t_ls = state.line_stretch_time;
    auto release = [](double, const FlightSample&, OpeningState& s) {
        s.phase = OpeningPhase::released;
    };
    switch (state.phase) {
        case OpeningPhase::stowed:
            add_triggers(out, seq.deploy, OpeningEventKind::deploy, "deploy", t_ls,
                         [](double, const FlightSample&, OpeningState& s) {
                             s.phase = OpeningPhase::deploying;
                         });
            break;
        case OpeningPhase::deploying: {
            OpeningEvent e;
            e.kind = OpeningEventKind::line_stretch;
            e.description = "line stretch";
            const double length = seq.line_length;
            e.switching = [length](double, const FlightSample& f) {
                return f.payout_length - length;
            };
            e.action = [&seq](double t, const FlightSample& f, OpeningState& s) {
                s.phase = OpeningPhase::line_stretch;
                s.line_stretch_time = t;
                if (seq.extraction_time <= 0.) extract_canopy(seq, s, t, f);
            };
            out.push_back(std::move(e));
            break;
        }
        case OpeningPhase::line_stretch: {
            OpeningEvent e = at_time(OpeningEventKind::canopy_extraction, "canopy extraction",
                                     t_ls + seq.extraction_time);
            e.action = [&seq](double t, const FlightSample& f, OpeningState& s) {
                extract_canopy(seq, s, t, f);
            };
            out.push_back(std::move(e));
            break;
        }
        case OpeningPhase::inflating: {
            const int k = state.stage;
            const int last = static_cast<int>(seq.canopy.stages.size()) - 1;
            const double t0 = state.stage_start.time;
            const StageTiming& tm = state.timing;
            char what[64];
            if (tm.peak_time > 0. && tm.peak_time < tm.end_time && std::isfinite(tm.peak_time)) {
                std::snprintf(what, sizeof what, "stage %d overinflation peak", k + 1);
                out.push_back(at_time(OpeningEventKind::drag_area_corner, what, t0 + tm.peak_time));
            }
            if (k < last) {
                if (tm.end_time > 0. && std::isfinite(tm.end_time)) {
                    std::snprintf(what, sizeof what, "stage %d steady", k + 1);
                    out.push_back(
                        at_time(OpeningEventKind::drag_area_corner, what, t0 + tm.end_time));
                }
                std::snprintf(what, sizeof what, "disreef %d", k + 1);
                const OpeningState snapshot = state;
                add_triggers(
                    out, seq.canopy.stages[k].disreef, OpeningEventKind::disreef, what, t_ls,
                    [&seq, snapshot](double t, const FlightSample& f, OpeningState& s) {
                        const double reached = opening_drag_area(seq, snapshot, t).drag_area;
                        enter_stage(seq, s, snapshot.stage + 1, t, reached, f.airspeed);
                    });
            } else if (std::isfinite(tm.end_time)) {
                OpeningEvent e =
                    at_time(OpeningEventKind::steady, "full open, steady", t0 + tm.end_time);
                e.action = [](double, const FlightSample&, OpeningState& s) {
                    s.phase = OpeningPhase::steady;
                };
                out.push_back(std::move(e));
            }
            add_triggers(out, seq.release, OpeningEventKind::release, "release", t_ls, release);
            break;
        }
        case OpeningPhase::steady:
            add_triggers(out, seq.release, OpeningEventKind::release, "release", t_ls, release);
            break;
        case OpeningPhase::released:
            break;
    }
    return out;
}

DragAreaSample opening_drag_area(const OpeningSequence& seq, const OpeningState& s, double t) {
    switch (s.phase) {
        case OpeningPhase::stowed:
        case OpeningPhase::deploying:
        case OpeningPhase::released:
            return {0., 0.};
        case OpeningPhase::line_stretch:
            return {seq.canopy.initial_drag_area, 0.};
        case OpeningPhase::steady:
            return {seq.canopy.stages[s.stage].drag_area, 0.};
        case OpeningPhase::inflating:
            return stage_drag_area(seq.canopy, s.stage, s.stage_start, s.timing,
                                   t - s.stage_start.time);
    }
    return {0., 0.};
}

std::string_view phase_name(OpeningPhase p) {
    switch (p) {
        case OpeningPhase::stowed:
            return "stowed";
        case OpeningPhase::deploying:
            return "deploying";
        case OpeningPhase::line_stretch:
            return "line-stretch";
        case OpeningPhase::inflating:
            return "inflating";
        case OpeningPhase::steady:
            return "steady";
        case OpeningPhase::released:
            return "released";
    }
    return "?";
}

std::vector<std::string> check_opening_sequence(const OpeningSequence& seq) {
    std::vector<std::string> p;
    for (const std::string& m : check_canopy_inflation(seq.canopy)) p.push_back("canopy." + m);
    if (!(std::isfinite(seq.line_length) && seq.line_length >= 0.))
        p.push_back("line_length: a length >= 0 m is expected");
    if (!(std::isfinite(seq.extraction_time) && seq.extraction_time >= 0.))
        p.push_back("extraction_time: a time >= 0 s is expected");
    for (std::size_t i = 0; i < seq.deploy.size(); ++i)
        check_trigger(seq.deploy[i], "deploy[" + std::to_string(i) + "]", p);
    for (std::size_t i = 0; i < seq.release.size(); ++i)
        check_trigger(seq.release[i], "release[" + std::to_string(i) + "]", p);
    return p;
}

}  // namespace paraload
