#include "paraload/io/output/summary_json.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace paraload {
namespace {

using Json = nlohmann::ordered_json;

// nlohmann writes a non-finite double as null; say so explicitly.
Json number(double v) {
    return std::isfinite(v) ? Json(v) : Json(nullptr);
}

void put_peak(Json& j, const std::string& key, const std::string& unit, const Peak& p,
              bool signed_quantity) {
    j[key + "_" + unit] = p.observed ? number(p.magnitude) : Json(nullptr);
    if (signed_quantity) j[key + "_signed_" + unit] = p.observed ? number(p.value) : Json(nullptr);
    j[key + "_time_s"] = p.observed ? number(p.time) : Json(nullptr);
}

Json run_json(const RunSummary& s) {
    Json j;
    j["run"] = s.run_number;
    j["title"] = s.title;
    j["peak_tension_N"] = number(s.tension.magnitude);
    j["peak_tension_time_s"] = number(s.tension.time);
    put_peak(j, "peak_axial_load", "g", s.axial_load, true);
    put_peak(j, "peak_normal_load", "g", s.normal_load, true);
    put_peak(j, "decelerator_peak_axial_load", "g", s.decel_axial_load, true);
    put_peak(j, "decelerator_peak_normal_load", "g", s.decel_normal_load, true);
    put_peak(j, "peak_dynamic_pressure", "Pa", s.dynamic_pressure, false);
    put_peak(j, "decelerator_peak_dynamic_pressure", "Pa", s.decel_dynamic_pressure, false);
    put_peak(j, "max_abs_alpha", "deg", s.alpha, true);
    put_peak(j, "decelerator_max_abs_alpha", "deg", s.decel_alpha, true);

    Json bridle = Json::array();
    for (const BridleSlackInterval& i : s.bridle_slack)
        bridle.push_back({{"start_s", number(i.start)},
                          {"end_s", number(i.end)},
                          {"slack_leg", std::string(slack_leg_name(i.leg))},
                          {"open_at_end", i.open_at_end}});
    j["bridle_slack_intervals"] = std::move(bridle);
    Json riser = Json::array();
    for (const RiserSlackInterval& i : s.riser_slack)
        riser.push_back({{"start_s", number(i.start)},
                         {"end_s", number(i.end)},
                         {"open_at_end", i.open_at_end}});
    j["riser_slack_intervals"] = std::move(riser);

    j["bridle_iterations_not_converged"] = s.not_converged_observed;
    j["bridle_iterations_not_converged_all_calls"] =
        s.not_converged_all_calls >= 0 ? Json(s.not_converged_all_calls) : Json(nullptr);

    j["end_reason"] = std::string(end_reason_name(s.end_reason));
    j["end_time_s"] = number(s.end_time);
    j["end_altitude_m"] = number(s.end_altitude);
    j["end_range_m"] = number(s.end_range);
    if (s.end_reason == EndReason::numerical_failure) j["failure_time_s"] = number(s.failure_time);
    j["steps"] = s.steps;
    j["rhs_evaluations"] = s.rhs_evaluations;
    j["print_evaluations"] = s.print_evaluations;
    j["observed_states"] = s.observed_states;
    j["wall_time_s"] = number(s.wall_time);

    Json diags = Json::array();
    for (const Diagnostic& d : s.diagnostics)
        diags.push_back(
            {{"severity", d.severity == Diagnostic::Severity::fatal ? "fatal" : "warning"},
             {"time_s", number(d.time)},
             {"code", d.code},
             {"message", d.message}});
    j["diagnostics"] = std::move(diags);
    Json events = Json::array();
    for (const Event& e : s.events)
        events.push_back({{"time_s", number(e.time)},
                          {"kind", std::string(event_kind_name(e.kind))},
                          {"description", e.description},
                          {"located", e.located}});
    j["events"] = std::move(events);
    if (!s.phases.empty()) {
        // Inflation by stages only: the table model's summary is as before.
        Json phases = Json::array();
        for (const PhaseSummary& p : s.phases) {
            Json ph;
            ph["name"] = p.name;
            ph["start_time_s"] = number(p.start);
            put_peak(ph, "peak_tension", "N", p.tension, false);
            put_peak(ph, "peak_axial_load", "g", p.axial_load, true);
            put_peak(ph, "decelerator_peak_axial_load", "g", p.decel_axial_load, true);
            phases.push_back(std::move(ph));
        }
        j["phases"] = std::move(phases);
    }
    if (s.snatch.present) {
        // The pack deployed: the snatch load at line stretch.
        j["snatch"] = {{"line_stretch_time_s", number(s.snatch.line_stretch_time)},
                       {"peak_tension_N", number(s.snatch.peak_tension)},
                       {"peak_tension_time_s", number(s.snatch.peak_time)}};
    }
    return j;
}

std::string format(const char* fmt, auto... args) {
    char buf[512];
    std::snprintf(buf, sizeof buf, fmt, args...);
    return buf;
}

// "3.21 g at T = 2.125 s" with the sign of the peak value.
std::string peak_text(const Peak& p, const char* value_format, const char* unit) {
    if (!p.observed) return "n/a";
    return format(value_format, p.value) + " " + unit + format(" at T = %.3f s", p.time);
}

// A located end (adaptive runs) is at T = TTT or Z = HHH; a fixed step's
// is the first step past it.
const char* end_text(EndReason r, bool located) {
    switch (r) {
        case EndReason::end_time:
            return located ? "time (T = TTT)" : "time (T > TTT)";
        case EndReason::end_altitude:
            return located ? "altitude (Z = HHH)" : "altitude (Z < HHH)";
        case EndReason::numerical_failure:
            return "numerical failure";
        case EndReason::interrupted:
            return "interruption (signal)";
        case EndReason::released:
            return "the decelerator's release";
    }
    return "?";
}

bool end_located(const RunSummary& s) {
    for (const Event& e : s.events)
        if (e.kind == EventKind::end_time || e.kind == EventKind::end_altitude ||
            e.kind == EventKind::end_release)
            return e.located;
    return false;
}

}  // namespace

void write_summary_json(std::ostream& out, const std::vector<RunSummary>& runs,
                        const SummaryJsonInfo& info) {
    Json doc;
    doc["program"] = "paraload";
    doc["file"] = info.file;
    doc["equations"] = info.equations;
    doc["interval_resolution"] =
        "one step: an interval opens at the first step start observed in the new condition and "
        "closes at the first observed out of it";
    doc["bridle_iterations_not_converged_counted_at"] =
        "bridle_iterations_not_converged: evaluations at the observed states (each step's first "
        "call and the final block); _all_calls: every call, from the run's diagnostics";
    Json list = Json::array();
    for (const RunSummary& s : runs) list.push_back(run_json(s));
    doc["runs"] = std::move(list);
    if (!info.sequence.empty()) {
        // One entry per phase of the flight that ran, from its run.
        Json phases = Json::array();
        for (std::size_t i = 0; i < runs.size() && i < info.sequence.size(); ++i) {
            const RunSummary& s = runs[i];
            Json p;
            p["name"] = info.sequence[i];
            p["run"] = s.run_number;
            p["start_time_s"] = number(s.start_time);
            p["end_time_s"] = number(s.end_time);
            p["end_reason"] = std::string(end_reason_name(s.end_reason));
            put_peak(p, "peak_tension", "N", s.tension, false);
            put_peak(p, "peak_axial_load", "g", s.axial_load, true);
            put_peak(p, "peak_normal_load", "g", s.normal_load, true);
            put_peak(p, "decelerator_peak_axial_load", "g", s.decel_axial_load, true);
            put_peak(p, "decelerator_peak_normal_load", "g", s.decel_normal_load, true);
            if (s.snatch.present)
                p["snatch"] = {{"line_stretch_time_s", number(s.snatch.line_stretch_time)},
                               {"peak_tension_N", number(s.snatch.peak_tension)},
                               {"peak_tension_time_s", number(s.snatch.peak_time)}};
            phases.push_back(std::move(p));
        }
        doc["phases"] = std::move(phases);
    }
    out << doc.dump(2) << '\n';
}

// "  events                 3 located: 2 inflation-breakpoint, 1 end-time"
std::string events_text(const std::vector<Event>& events) {
    if (events.empty()) return "  events                 none\n";
    std::vector<std::pair<EventKind, long>> counts;  // in order of first appearance
    long located = 0;
    for (const Event& e : events) {
        located += e.located ? 1 : 0;
        auto it = std::find_if(counts.begin(), counts.end(),
                               [&](const auto& c) { return c.first == e.kind; });
        if (it == counts.end()) {
            counts.push_back({e.kind, 1});
        } else {
            ++it->second;
        }
    }
    std::string text = format("  events                 %zu", events.size());
    if (located == static_cast<long>(events.size()) && located > 0) {
        text += " located";
    } else if (located == 0 && !events.empty()) {
        text += " (to one step)";
    }
    for (std::size_t i = 0; i < counts.size(); ++i) {
        text += format("%s%ld ", i == 0 ? ": " : ", ", counts[i].second) +
                std::string(event_kind_name(counts[i].first));
    }
    return text + "\n";
}

void print_summary(std::ostream& out, const RunSummary& s) {
    std::string text = format("run %d", s.run_number);
    if (!s.title.empty()) text += ": " + s.title;
    text += '\n';
    if (s.end_reason == EndReason::numerical_failure)
        text += format("  ended by numerical failure at T = %.4f s; last finite state",
                       s.failure_time) +
                format(" T = %.3f s, altitude %.1f m, range %.1f m\n", s.end_time, s.end_altitude,
                       s.end_range);
    else
        text +=
            format("  ended by %s at T = %.3f s, altitude %.1f m, range %.1f m\n",
                   end_text(s.end_reason, end_located(s)), s.end_time, s.end_altitude, s.end_range);
    text += "  peak riser tension     " + peak_text(s.tension, "%.1f", "N") + "\n";
    if (s.snatch.present)
        text +=
            format("  snatch load            %.1f N at T = %.3f s (line stretch at T = %.3f s)\n",
                   s.snatch.peak_tension, s.snatch.peak_time, s.snatch.line_stretch_time);
    text += "  forebody    axial g    " + peak_text(s.axial_load, "%+.3f", "g") + ";  normal g " +
            peak_text(s.normal_load, "%+.3f", "g") + "\n";
    text += "  decelerator axial g    " + peak_text(s.decel_axial_load, "%+.3f", "g") +
            ";  normal g " + peak_text(s.decel_normal_load, "%+.3f", "g") + "\n";
    text += "  peak dynamic pressure  forebody " + peak_text(s.dynamic_pressure, "%.1f", "N/m2") +
            ";  decelerator " + peak_text(s.decel_dynamic_pressure, "%.1f", "N/m2") + "\n";
    text += "  max |alpha|            forebody " + peak_text(s.alpha, "%+.2f", "deg") +
            ";  decelerator " + peak_text(s.decel_alpha, "%+.2f", "deg") + "\n";
    long leg1 = 0, leg2 = 0;
    for (const BridleSlackInterval& i : s.bridle_slack) ++(i.leg == SlackLeg::leg1 ? leg1 : leg2);
    text += format(
        "  slack (to one step)    bridle leg: %zu interval(s) (LH1 %ld, LH2 %ld); riser: %zu "
        "interval(s)\n",
        s.bridle_slack.size(), leg1, leg2, s.riser_slack.size());
    text += format("  bridle not converged   %ld at observed states", s.not_converged_observed);
    text += s.not_converged_all_calls >= 0
                ? format(", %ld in all calls\n", s.not_converged_all_calls)
                : std::string(", total over all calls unknown\n");
    text += events_text(s.events);
    text += format("  work                   %ld steps, %ld evaluations, %.3f s wall time\n",
                   s.steps, s.rhs_evaluations, s.wall_time);
    out << text;
}

}  // namespace paraload
