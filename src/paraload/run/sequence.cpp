#include "paraload/run/sequence.hpp"

#include <cmath>

namespace paraload {

Case next_phase_case(const Case& next, double time, const BodyState& f) {
    Case c = next;
    c.run.start_time = time;
    InitialConditions& i = c.initial;
    // The [initial] cards' form of the state: initial_state() rebuilds the
    // rates from the speed and the path (to the last bit or two).
    i.range = f.x;
    i.altitude = f.z;
    i.pitch = f.pitch;
    i.pitch_rate = f.pitch_rate;
    i.speed = std::hypot(f.x_rate, f.z_rate);
    i.flight_path = std::atan2(f.z_rate, f.x_rate);
    i.decel_pitch = i.flight_path;
    i.decel_flight_path = i.flight_path;
    i.decel_speed = i.speed;
    i.decel_pitch_rate = 0;
    return c;
}

}  // namespace paraload
