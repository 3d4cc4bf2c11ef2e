#include "paraload/inflation/opening_trigger.hpp"

#include <cmath>
#include <cstdio>

namespace paraload {

namespace {

double quantity_value(const Trigger& tr, double t, double line_stretch_time,
                      const FlightSample& s) {
    switch (tr.quantity) {
        case TriggerQuantity::time:
            return t;
        case TriggerQuantity::time_from_line_stretch:
            return t - line_stretch_time;
        case TriggerQuantity::altitude:
            return s.altitude;
        case TriggerQuantity::dynamic_pressure:
            return s.dynamic_pressure;
        case TriggerQuantity::load:
            return s.tension;
    }
    return 0.;
}

bool is_time(TriggerQuantity q) {
    return q == TriggerQuantity::time || q == TriggerQuantity::time_from_line_stretch;
}

}  // namespace

double trigger_switching(const Trigger& tr, double t, double line_stretch_time,
                         const FlightSample& s) {
    const double v = quantity_value(tr, t, line_stretch_time, s);
    if (is_time(tr.quantity) || tr.sense == TriggerSense::rises_above) return v - tr.value;
    return tr.value - v;
}

std::string describe(const Trigger& tr) {
    char buf[128];
    const char* sense = tr.sense == TriggerSense::rises_above ? "rises above" : "falls below";
    switch (tr.quantity) {
        case TriggerQuantity::time:
            std::snprintf(buf, sizeof buf, "time %g s", tr.value);
            break;
        case TriggerQuantity::time_from_line_stretch:
            std::snprintf(buf, sizeof buf, "cutter %g s after line stretch", tr.value);
            break;
        case TriggerQuantity::altitude:
            std::snprintf(buf, sizeof buf, "altitude %s %g m", sense, tr.value);
            break;
        case TriggerQuantity::dynamic_pressure:
            std::snprintf(buf, sizeof buf, "dynamic pressure %s %g Pa", sense, tr.value);
            break;
        case TriggerQuantity::load:
            std::snprintf(buf, sizeof buf, "riser load %s %g N", sense, tr.value);
            break;
    }
    return buf;
}

void check_trigger(const Trigger& tr, const std::string& where,
                   std::vector<std::string>& problems) {
    if (!std::isfinite(tr.value)) {
        problems.push_back(where + ".value: a finite number is expected");
        return;
    }
    const bool must_be_nonnegative = tr.quantity == TriggerQuantity::time_from_line_stretch ||
                                     tr.quantity == TriggerQuantity::dynamic_pressure ||
                                     tr.quantity == TriggerQuantity::load;
    if (must_be_nonnegative && tr.value < 0.)
        problems.push_back(where + ".value: must be >= 0 for this quantity");
}

}  // namespace paraload
