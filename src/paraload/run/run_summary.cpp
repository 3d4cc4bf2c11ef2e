#include "paraload/run/run_summary.hpp"

#include <cmath>
#include <cstdlib>
#include <utility>

#include "paraload/math/constants.hpp"

namespace paraload {
namespace {

void update(Peak& p, double v, double t) {
    if (!std::isfinite(v)) return;
    const double a = std::abs(v);
    if (!p.observed || a > p.magnitude) {
        p.magnitude = a;
        p.value = v;
        p.time = t;
        p.observed = true;
    }
}

bool slack_leg_of(BridleConfiguration c, SlackLeg& leg) {
    switch (c) {
        case BridleConfiguration::both_legs:
            return false;
        case BridleConfiguration::at_attach_point2:
            leg = SlackLeg::leg1;
            return true;
        case BridleConfiguration::at_attach_point1:
            leg = SlackLeg::leg2;
            return true;
    }
    return false;
}

// "bridle iteration did not converge at N calls in all ..." -> N, or -1.
long count_in_message(const std::string& message) {
    static const std::string kLead = "did not converge at ";
    const std::size_t at = message.find(kLead);
    if (at == std::string::npos) return -1;
    const char* begin = message.c_str() + at + kLead.size();
    char* end = nullptr;
    const long n = std::strtol(begin, &end, 10);
    return end == begin || n < 0 ? -1 : n;
}

std::string trimmed(const std::string& s) {
    const std::size_t last = s.find_last_not_of(" \t\r\n");
    if (last == std::string::npos) return "";
    const std::size_t first = s.find_first_not_of(" \t\r\n");
    return s.substr(first, last - first + 1);
}

}  // namespace

SummaryRecorder::SummaryRecorder(const Model& model) : model_(model) {
    partial_.title = trimmed(model.input.titles.header);
    partial_.start_time = model.input.run.start_time;
}

void SummaryRecorder::on_step(double t, const State& s, const Evaluation& e) {
    ++observed_;
    last_time_ = t;
    // The listing's quantities in SI, as build_print_record() forms them (the
    // load factors in earth g's of GR); the angles of attack are converted to
    // degrees once, at the peak, in finish().
    const Acceleration& a = e.acceleration;
    const Attitudes& att = e.attitudes;
    const double g = kSeaLevelGravity;
    update(partial_.tension, e.tether.tension, t);
    update(partial_.axial_load, (a.forebody.x * att.cos_pitch + a.forebody.z * att.sin_pitch) / g,
           t);
    if (e.opening_phase >= 0) {
        // A new phase at the first state that reads it; its start is the
        // event's own time.
        const auto phase = static_cast<OpeningPhase>(e.opening_phase);
        const bool steady = phase == OpeningPhase::steady;
        const int key = steady                                ? -2
                        : phase == OpeningPhase::deploying    ? -3
                        : phase == OpeningPhase::line_stretch ? -4
                                                              : e.opening_stage;
        if (partial_.phases.empty() || phase_key_ != key) {
            phase_key_ = key;
            const bool last =
                model_.opening &&
                e.opening_stage + 1 == static_cast<int>(model_.opening->canopy.stages.size());
            // Before the first stage a phase starts at its first state.
            std::string name = "reefed stage " + std::to_string(e.opening_stage + 1);
            double start = e.opening_stage_start;
            if (phase == OpeningPhase::deploying || phase == OpeningPhase::line_stretch) {
                name = phase == OpeningPhase::deploying ? "deploying" : "extraction";
                start = t;
            } else if (steady || last) {
                name = steady ? "steady" : "full open";
            }
            partial_.phases.push_back({name, start, {}, {}, {}});
        }
        // The snatch: from the first state past line stretch.
        if (deploying_ && phase != OpeningPhase::deploying)
            snatch_.start(e.opening_line_stretch_time);
        deploying_ = phase == OpeningPhase::deploying;
        snatch_.observe(t, e.tether.tension);
        PhaseSummary& p = partial_.phases.back();
        update(p.tension, e.tether.tension, t);
        update(p.axial_load, (a.forebody.x * att.cos_pitch + a.forebody.z * att.sin_pitch) / g, t);
        update(p.decel_axial_load,
               (a.decelerator.x * att.cos_decel_pitch + a.decelerator.z * att.sin_decel_pitch) / g,
               t);
    }
    update(partial_.normal_load, (a.forebody.z * att.cos_pitch - a.forebody.x * att.sin_pitch) / g,
           t);
    update(partial_.decel_axial_load,
           (a.decelerator.x * att.cos_decel_pitch + a.decelerator.z * att.sin_decel_pitch) / g, t);
    update(partial_.decel_normal_load,
           (a.decelerator.z * att.cos_decel_pitch - a.decelerator.x * att.sin_decel_pitch) / g, t);
    update(partial_.dynamic_pressure, e.forebody.dynamic_pressure, t);
    update(partial_.decel_dynamic_pressure, e.decelerator.dynamic_pressure, t);
    update(partial_.alpha, e.forebody.alpha, t);
    update(partial_.decel_alpha, e.decelerator.alpha, t);
    if (!e.tether.converged) ++partial_.not_converged_observed;

    if (std::isfinite(s.forebody.z) && std::isfinite(s.forebody.x)) {
        have_last_finite_ = true;
        last_finite_time_ = t;
        last_finite_altitude_ = s.forebody.z;
        last_finite_range_ = s.forebody.x;
    }

    // Bridle: a change of configuration closes the open interval and, if a
    // leg is slack now, opens one (leg 1 -> leg 2 directly does both).
    SlackLeg leg{};
    const bool slack = slack_leg_of(e.tether.configuration, leg);
    if (bridle_open_ && (!slack || partial_.bridle_slack.back().leg != leg)) {
        partial_.bridle_slack.back().end = t;
        bridle_open_ = false;
    }
    if (slack && !bridle_open_) {
        partial_.bridle_slack.push_back({t, t, leg, false});
        bridle_open_ = true;
    }

    const bool riser_slack = e.tether.riser.LT < e.tether.unstretched_length;
    if (riser_open_ && !riser_slack) {
        partial_.riser_slack.back().end = t;
        riser_open_ = false;
    } else if (!riser_open_ && riser_slack) {
        partial_.riser_slack.push_back({t, t, false});
        riser_open_ = true;
    }
}

StepObserver SummaryRecorder::observer() {
    return StepObserver{
        [this](double t, const State& s, const Evaluation& e) { on_step(t, s, e); }};
}

RunSummary SummaryRecorder::finish(const RunResult& result, double wall_time_s) const {
    RunSummary out = partial_;
    out.run_number = result.run_number;
    const double deg = model_.k.degrees_per_radian;
    for (Peak* p : {&out.alpha, &out.decel_alpha}) {
        p->value *= deg;
        p->magnitude = std::abs(p->value);
    }
    if (bridle_open_) {
        out.bridle_slack.back().end = last_time_;
        out.bridle_slack.back().open_at_end = true;
    }
    if (riser_open_) {
        out.riser_slack.back().end = last_time_;
        out.riser_slack.back().open_at_end = true;
    }

    // The run lists the first few non-converged calls one by one, then adds
    // one diagnostic with the total.
    long listed = 0;
    bool have_total = false;
    long total = -1;
    for (const Diagnostic& d : result.diagnostics) {
        if (d.code == "bridle-not-converged") ++listed;
        if (d.code == "bridle-not-converged-count") {
            have_total = true;
            total = count_in_message(d.message);
        }
    }
    out.not_converged_all_calls = have_total ? total : listed;

    // The run's own peak tension: under dopri5 and ros34pw2 each maximum
    // that may be the peak is located on the dense output, and the printed
    // rows and event states count too; the accepted states seen here are a
    // subset of what it covers.
    if (result.peak_tension > out.tension.magnitude || !out.tension.observed) {
        if (std::isfinite(result.peak_tension) && result.peak_tension > 0.)
            out.tension = {result.peak_tension, result.peak_tension, result.peak_tension_time,
                           true};
    }
    out.end_reason = result.end_reason;
    if (result.final_block >= 0) {
        out.end_time = result.final_time;
        out.end_altitude = result.final_altitude;
        out.end_range = result.final_range;
    } else if (have_last_finite_) {
        out.end_time = last_finite_time_;
        out.end_altitude = last_finite_altitude_;
        out.end_range = last_finite_range_;
    } else if (!result.blocks.empty()) {
        out.end_time = result.blocks.back().time;
        out.end_altitude = result.blocks.back().altitude;
        out.end_range = result.blocks.back().range;
    }
    out.failure_time = 0;
    if (result.end_reason == EndReason::numerical_failure) {
        out.failure_time = out.end_time;
        for (const Diagnostic& d : result.diagnostics)
            if (d.severity == Diagnostic::Severity::fatal) out.failure_time = d.time;
    }

    out.steps = result.steps;
    out.rhs_evaluations = result.rhs_evaluations;
    out.print_evaluations = result.stats.print_evaluations;
    out.observed_states = observed_;
    out.wall_time = wall_time_s;
    out.diagnostics = result.diagnostics;
    out.events = result.events;
    if (snatch_.started())
        out.snatch = {true, snatch_.line_stretch_time(), snatch_.peak(), snatch_.time()};
    return out;
}

StepObserver combine_observers(std::vector<StepObserver> observers) {
    std::erase_if(observers, [](const StepObserver& o) { return !o.on_step; });
    return StepObserver{
        [all = std::move(observers)](double t, const State& s, const Evaluation& e) {
            for (const StepObserver& o : all) o.on_step(t, s, e);
        }};
}

std::string_view end_reason_name(EndReason reason) {
    switch (reason) {
        case EndReason::end_time:
            return "end_time";
        case EndReason::end_altitude:
            return "end_altitude";
        case EndReason::numerical_failure:
            return "numerical_failure";
        case EndReason::interrupted:
            return "interrupted";
        case EndReason::released:
            return "released";
    }
    return "unknown";
}

std::string_view slack_leg_name(SlackLeg leg) {
    return leg == SlackLeg::leg1 ? "LH1" : "LH2";
}

}  // namespace paraload
