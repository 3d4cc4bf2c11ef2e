// A condition that ends a phase of the opening: a reefing cutter's time, an
// altitude, a dynamic pressure or a riser load. Each is a switching function
// that rises through zero when the trigger fires, so the integrator can
// locate the instant on its dense output like any other state event.
#pragma once

#include <string>
#include <vector>

namespace paraload {

enum class TriggerQuantity {
    time,                    // t [s], absolute
    time_from_line_stretch,  // t - t_line_stretch [s]: a reefing-line cutter
    altitude,                // [m]
    dynamic_pressure,        // q of the decelerator [Pa]
    load,                    // riser tension [N]
};

enum class TriggerSense {
    rises_above,  // fires when the quantity rises through the value
    falls_below,  // fires when it falls through the value
};

struct Trigger {
    TriggerQuantity quantity = TriggerQuantity::time_from_line_stretch;
    TriggerSense sense = TriggerSense::rises_above;  // times only rise; the sense is not read
    double value = 0;                                // [s], [m], [Pa] or [N] as the quantity
};

// What the opening reads from the model at (t, state): the model computes
// it from its own state, so this component needs no view of the state's layout.
struct FlightSample {
    double altitude = 0;          // of the decelerator (the pack while deploying) [m]
    double airspeed = 0;          // of the decelerator [m/s]
    double dynamic_pressure = 0;  // of the decelerator [Pa]
    double tension = 0;           // riser tension at the forebody [N]
    double payout_length = 0;     // attach point to pack while deploying [m]
};

// The trigger's switching function: negative before it fires, rising
// through zero when it does. A trigger fires on a crossing: one armed when
// its condition already holds (a load already below a falls-below value)
// waits until the quantity crosses back and then through the value again.
double trigger_switching(const Trigger& trigger, double t, double line_stretch_time,
                         const FlightSample& sample);

// "cutter 4 s after line stretch", "altitude falls below 3000 m", ...
std::string describe(const Trigger& trigger);

// Problems with one trigger, each naming `where` (e.g. "stages[0].disreef[1]").
void check_trigger(const Trigger& trigger, const std::string& where,
                   std::vector<std::string>& problems);

}  // namespace paraload
