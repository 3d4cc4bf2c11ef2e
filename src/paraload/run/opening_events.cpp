#include "paraload/run/opening_events.hpp"

#include <cmath>
#include <string>

#include "paraload/run/run_diagnostics.hpp"

namespace paraload::run_internal {

namespace {

EventKind kind_of(OpeningEventKind k) {
    switch (k) {
        case OpeningEventKind::drag_area_corner:
            return EventKind::opening_corner;
        case OpeningEventKind::steady:
            return EventKind::opening_steady;
        default:
            return EventKind::opening_stage;
    }
}

// "stage 2 of 3 from S = 185.8 m^2 at V = 105.7 m/s: S_i at +4 s, peak at +4 s"
std::string stage_text(const OpeningSequence& seq, const OpeningState& s) {
    if (s.phase != OpeningPhase::inflating) return {};
    const StageTiming& tm = s.timing;
    return ": stage " + std::to_string(s.stage + 1) + " of " +
           std::to_string(seq.canopy.stages.size()) + " from S = " + fmt(s.stage_start.drag_area) +
           " m^2 at V = " + fmt(s.stage_start.airspeed) +
           " m/s: S_i = " + fmt(seq.canopy.stages[s.stage].drag_area) + " m^2 at +" +
           fmt(tm.fill_time) + " s, peak at +" + fmt(tm.peak_time) + " s, steady at +" +
           fmt(tm.end_time) + " s";
}

}  // namespace

void OpeningEvents::start(double t, const State& s, std::vector<Event>& events, bool located) {
    if (!m_.opening) return;
    state_ = opening_start(m_, t, s);
    start_sample_.altitude = s.decelerator.z;
    start_sample_.airspeed = state_->stage_start.airspeed;
    const char* what = state_->phase == OpeningPhase::deploying ? "pack released at the run's start"
                                                                : "line stretch at the run's start";
    events.push_back(
        {t, EventKind::opening_stage, what + stage_text(*m_.opening, *state_), located});
    arm(t, s, nullptr, events, located);
}

void OpeningEvents::arm(double t, const State& s, const Evaluation* e, std::vector<Event>& events,
                        bool located) {
    armed_ = armed_events(*m_.opening, *state_);
    fired_.assign(armed_.size(), false);
    last_g_.assign(armed_.size(), NAN);
    for (std::size_t i = 0; i < armed_.size(); ++i)
        if (!armed_[i].time_only && e) last_g_[i] = switching(static_cast<int>(i), t, s, *e);
    // A time already passed when armed (a cutter earlier than the stage's
    // start) fires at once; so does one due now.
    for (std::size_t i = 0; i < armed_.size(); ++i) {
        if (!armed_[i].time_only || fired_[i]) continue;
        if (armed_[i].switching(t, FlightSample{}) >= 0.) {
            fire_with(static_cast<int>(i), t, e ? flight_sample(s, *e) : start_sample_, s, e,
                      events, located);
            return;  // fire_with() re-arms when the state changed
        }
    }
}

double OpeningEvents::next_time() const {
    double next = HUGE_VAL;
    for (std::size_t i = 0; i < armed_.size(); ++i) {
        if (!armed_[i].time_only || fired_[i]) continue;
        // A time event's switching function is t - its time.
        next = std::min(next, -armed_[i].switching(0., FlightSample{}));
    }
    return next;
}

std::vector<int> OpeningEvents::state_triggers() const {
    std::vector<int> out;
    for (std::size_t i = 0; i < armed_.size(); ++i)
        if (!armed_[i].time_only && !fired_[i]) out.push_back(static_cast<int>(i));
    return out;
}

double OpeningEvents::switching(int i, double t, const State& s, const Evaluation& e) const {
    return armed_[i].switching(t, flight_sample(s, e));
}

void OpeningEvents::fire(int i, double t, const State& s, const Evaluation& e,
                         std::vector<Event>& events, bool located) {
    fire_with(i, t, flight_sample(s, e), s, &e, events, located);
}

void OpeningEvents::fire_with(int i, double t, const FlightSample& f, const State& s,
                              const Evaluation* e, std::vector<Event>& events, bool located) {
    const OpeningEvent ev = armed_[i];  // arm() replaces armed_
    fired_[i] = true;
    if (!ev.action) {
        events.push_back({t, kind_of(ev.kind), ev.description, located});
        return;
    }
    ev.action(t, f, *state_);
    events.push_back(
        {t, kind_of(ev.kind), ev.description + stage_text(*m_.opening, *state_), located});
    arm(t, s, e, events, located);
}

bool OpeningEvents::apply_due(double t, const State& s, const Evaluation& e, bool state_triggers,
                              std::vector<Event>& events, bool located) {
    if (!state_) return false;
    bool changed = false;
    for (int guard = 0; guard < 1000; ++guard) {
        int due = -1;
        double earliest = HUGE_VAL;
        for (std::size_t i = 0; i < armed_.size(); ++i) {
            if (fired_[i]) continue;
            if (armed_[i].time_only) {
                const double when = t - armed_[i].switching(t, FlightSample{});
                if (armed_[i].switching(t, FlightSample{}) >= 0. && when < earliest) {
                    earliest = when;
                    due = static_cast<int>(i);
                }
            } else if (state_triggers) {
                const double g = switching(static_cast<int>(i), t, s, e);
                const bool crossed = last_g_[i] < 0. && g >= 0.;
                last_g_[i] = g;
                if (crossed && due < 0) due = static_cast<int>(i);
            }
        }
        if (due < 0) return changed;
        const bool has_action = static_cast<bool>(armed_[due].action);
        fire(due, t, s, e, events, located);
        changed = changed || has_action;
    }
    return changed;
}

}  // namespace paraload::run_internal
