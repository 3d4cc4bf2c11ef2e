#include "paraload/dynamics/initial_state.hpp"

#include <cmath>

#include "paraload/dynamics/deployment_phase.hpp"

namespace paraload {

State initial_state(const Model& m) {
    const InitialConditions& ic = m.input.initial;
    State s;
    BodyState& f = s.forebody;
    f.x = ic.range;
    f.z = ic.altitude;
    f.pitch = ic.pitch;
    f.pitch_rate = ic.pitch_rate;
    f.x_rate = ic.speed * std::cos(ic.flight_path);
    f.z_rate = ic.speed * std::sin(ic.flight_path);
    BodyState& d = s.decelerator;
    d.pitch = ic.decel_pitch;
    d.pitch_rate = ic.decel_pitch_rate;
    d.x_rate = ic.decel_speed * std::cos(ic.decel_flight_path);
    d.z_rate = ic.decel_speed * std::sin(ic.decel_flight_path);
    const double abar = m.bridle.A0BAR, bbar = m.bridle.B0BAR;
    const double apbar = m.suspension.APBAR, bpbar = m.suspension.BPBAR;
    const double reach = apbar + m.input.riser.length + kInitialRiserStretch;
    d.x = f.x + abar * std::cos(f.pitch) - bbar * std::sin(f.pitch) - reach * std::cos(d.pitch) +
          bpbar * std::sin(d.pitch);
    d.z = f.z + abar * std::sin(f.pitch) + bbar * std::cos(f.pitch) - reach * std::sin(d.pitch) -
          bpbar * std::cos(d.pitch);
    if (m.deployment) place_released_pack(m, s);
    return s;
}

}  // namespace paraload
