// The opening's events in a run (inflation by stages, Model::opening): its
// discrete state, the events armed in it, which have fired, and the run's
// Event for each. Shared by the adaptive run (which steps to the time
// events and locates the state triggers on its dense output) and the
// fixed-step run (which applies what is due at each accepted state).
#pragma once

#include <optional>
#include <vector>

#include "paraload/dynamics/equations_of_motion.hpp"
#include "paraload/dynamics/model.hpp"
#include "paraload/integrate/events.hpp"
#include "paraload/math/constants.hpp"

namespace paraload::run_internal {

class OpeningEvents {
  public:
    explicit OpeningEvents(const Model& m) : m_(m) {}

    bool active() const { return state_.has_value(); }
    // The decelerator has been released (decelerator.opening.release).
    bool released() const { return state_ && state_->phase == OpeningPhase::released; }
    // Null when the model has no opening (the table drives the inflation).
    const OpeningState* state() const { return state_ ? &*state_ : nullptr; }

    // Line stretch at the run's start (t, s): the first stage starts.
    void start(double t, const State& s, std::vector<Event>& events, bool located);

    // The earliest armed time event not yet fired; +inf when none.
    double next_time() const;

    // Fires the time events due at t (at or before it). With
    // `state_triggers`, also the state triggers whose switching function
    // rose through zero since the last accepted state (the fixed-step run's
    // step resolution). Returns whether the opening's state changed.
    bool apply_due(double t, const State& s, const Evaluation& e, bool state_triggers,
                   std::vector<Event>& events, bool located);

    // The armed state triggers (altitude, q, load), for location.
    std::vector<int> state_triggers() const;
    double switching(int i, double t, const State& s, const Evaluation& e) const;
    // Fires armed event i at (t, s, e).
    void fire(int i, double t, const State& s, const Evaluation& e, std::vector<Event>& events,
              bool located);

  private:
    // `e` null: at the start, before any evaluation (the start's sample).
    void arm(double t, const State& s, const Evaluation* e, std::vector<Event>& events,
             bool located);
    void fire_with(int i, double t, const FlightSample& f, const State& s, const Evaluation* e,
                   std::vector<Event>& events, bool located);
    FlightSample start_sample_{};
    const Model& m_;
    std::optional<OpeningState> state_;
    std::vector<OpeningEvent> armed_;
    std::vector<bool> fired_;
    std::vector<double> last_g_;  // state triggers at the last accepted state
};

}  // namespace paraload::run_internal
