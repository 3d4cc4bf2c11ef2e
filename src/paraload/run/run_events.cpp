#include "paraload/run/run_events.hpp"

#include <algorithm>
#include <cmath>

#include "paraload/run/run_diagnostics.hpp"

namespace paraload::run_internal {

namespace {

const char* configuration_text(BridleConfiguration c) {
    switch (c) {
        case BridleConfiguration::both_legs:
            return "both bridle legs taut (the riser pulls from the confluence point)";
        case BridleConfiguration::at_attach_point2:
            return "bridle leg LH1 slack (PHI > PHI2): the riser and leg LH2 pull from attach "
                   "point 2";
        case BridleConfiguration::at_attach_point1:
            return "bridle leg LH2 slack (PHI < -PHI1): the riser and leg LH1 pull from attach "
                   "point 1";
    }
    return "";
}

}  // namespace

Event riser_event(double t, bool slack, bool located) {
    return {t, slack ? EventKind::riser_slack : EventKind::riser_taut,
            slack ? "riser slack (LT < LT0): no tension" : "riser taut (LT >= LT0)", located};
}

Event bridle_event(double t, BridleConfiguration to, bool located) {
    return {t, EventKind::bridle_configuration, configuration_text(to), located};
}

TetherMode tether_mode(const Evaluation& e) {
    return {riser_slack(e), e.tether.configuration};
}

bool tether_events(const TetherMode& from, const TetherMode& to, double t, bool located,
                   std::vector<Event>& events) {
    bool changed = false;
    if (from.riser_slack != to.riser_slack) {
        events.push_back(riser_event(t, to.riser_slack, located));
        changed = true;
    }
    if (from.configuration != to.configuration) {
        events.push_back(bridle_event(t, to.configuration, located));
        changed = true;
    }
    return changed;
}

double bridle_switching(const Evaluation& e, BridleConfiguration from, BridleConfiguration to) {
    // The boundary is the pull angle at -SIG1 (leg LH2 going slack) or SIG2
    // (leg LH1): that angle's distance gives the magnitude, the
    // configuration the side.
    const bool side2 = from == BridleConfiguration::at_attach_point2 ||
                       to == BridleConfiguration::at_attach_point2;
    const bool side1 = from == BridleConfiguration::at_attach_point1 ||
                       to == BridleConfiguration::at_attach_point1;
    const TetherSolution& w = e.tether;
    const double distance = side1 && side2 ? 1.
                            : side2        ? std::fabs(sector_limit2(w) - pull_off_angle(w))
                                           : std::fabs(pull_off_angle(w) + sector_limit1(w));
    const double d = std::max(distance, 1e-300);
    return e.tether.configuration == from ? d : -d;
}

Event end_event(EndReason why, double t, const RunControl& rc, bool located) {
    if (why == EndReason::released)
        return {t, EventKind::end_release, "the decelerator released: the run ends", located};
    if (why == EndReason::end_altitude)
        return {t, EventKind::end_altitude,
                std::string(located ? "Z = HHH = " : "Z < HHH = ") + fmt(rc.end_altitude) + " m",
                located};
    return {t, EventKind::end_time,
            std::string(located ? "T = TTT = " : "T > TTT = ") + fmt(rc.end_time) + " s", located};
}

// The event a change of the reaction control's state is, if any.
std::optional<Event> reaction_control_event(double t, const ReactionControlState& from,
                                            const ReactionControlState& to,
                                            const ReactionControl& p, bool located) {
    using Phase = ReactionControlState::Phase;
    if (from.phase == to.phase) {
        if (to.phase == Phase::ramp && (from.torque > 0.) != (to.torque > 0.))
            return Event{t, EventKind::reaction_control_reverse,
                         "reaction control: THED changed sign during the ramp, the torque "
                         "follows (now " +
                             fmt(to.torque) + " N m)",
                         located};
        return std::nullopt;
    }
    const double deg = 180. / 3.14159265358979323846;
    switch (to.phase) {
        case Phase::full:
            return Event{t, EventKind::reaction_control_on,
                         "reaction control on: full torque " + fmt(to.torque) +
                             " N m against THED (|THED| >= " +
                             fmt(from.phase == Phase::off ? p.rate_on * deg : p.rate_off * deg) +
                             " deg/s)",
                         located};
        case Phase::ramp:
            return Event{t, EventKind::reaction_control_ramp,
                         "reaction control ramps down: |THED| <= THEDL = " + fmt(p.rate_off * deg) +
                             " deg/s, torque to zero over DTVC = " + fmt(p.valve_close_time) + " s",
                         located};
        case Phase::off:
            return Event{t, EventKind::reaction_control_off, "reaction control off", located};
    }
    return std::nullopt;
}

// Interior corners of a piecewise-linear table whose end values are held:
// the breakpoints where any column's slope changes, strictly inside (lo, hi).
std::vector<std::pair<double, int>> table_corners(const std::vector<double>& x,
                                                  const std::vector<const std::vector<double>*>& ys,
                                                  double lo, double hi) {
    std::vector<std::pair<double, int>> out;
    const std::size_t n = x.size();
    if (n < 2) return out;
    auto slope = [&](const std::vector<double>& y, std::size_t seg) {
        // segment `seg` runs from x[seg-1] to x[seg]; 0 and n are the held ends
        if (seg == 0 || seg >= n) return 0.;
        return (y[seg] - y[seg - 1]) / (x[seg] - x[seg - 1]);
    };
    for (std::size_t i = 0; i < n; ++i) {
        if (!(x[i] > lo && x[i] < hi)) continue;
        bool corner = false;
        for (const auto* y : ys)
            if (y->size() == n && slope(*y, i) != slope(*y, i + 1)) corner = true;
        if (corner) out.emplace_back(x[i], static_cast<int>(i) + 1);
    }
    return out;
}

std::vector<Stop> known_stops(const Model& m) {
    const Case& c = m.input;
    const RunControl& rc = c.run;
    std::vector<Stop> out;
    const InflationSchedule& inf = c.decelerator.inflation;
    // Under inflation by stages the table is not read: no corners of it.
    const std::vector<double> no_table;
    for (const auto& [time, index] : table_corners(m.opening ? no_table : inf.time,
                                                   {&inf.area, &inf.added_mass, &inf.pitch_inertia},
                                                   rc.start_time, rc.end_time))
        out.push_back(
            {time, EventKind::inflation_breakpoint,
             "inflation table corner TTI(" + std::to_string(index) + ") = " + fmt(time) + " s"});
    for (const auto& [time, index] :
         table_corners(c.gust.x, {&c.gust.y}, rc.start_time, rc.end_time))
        out.push_back(
            {time, EventKind::gust_breakpoint,
             "gust table corner TTG(" + std::to_string(index) + ") = " + fmt(time) + " s"});
    if (rc.step_switch_time > rc.start_time && rc.step_switch_time < rc.end_time)
        out.push_back({rc.step_switch_time, EventKind::step_switch,
                       "T = TDTC = " + fmt(rc.step_switch_time) + " s: a block every DTP2*DT2 = " +
                           fmt(rc.print_every2 * rc.step2) + " s from here on"});
    std::stable_sort(out.begin(), out.end(),
                     [](const Stop& a, const Stop& b) { return a.time < b.time; });
    return out;
}

}  // namespace paraload::run_internal
