// The one place where the named state becomes the integrator's array.
#pragma once

#include <array>

#include "paraload/dynamics/state.hpp"

namespace paraload {

using StateVector = std::array<double, 12>;

inline StateVector pack(const State& s) {
    const BodyState& f = s.forebody;
    const BodyState& d = s.decelerator;
    return {f.x,      f.z,      f.pitch,      d.x,      d.z,      d.pitch,
            f.x_rate, f.z_rate, f.pitch_rate, d.x_rate, d.z_rate, d.pitch_rate};
}

inline State unpack(const StateVector& v) {
    State s;
    s.forebody = {v[0], v[1], v[2], v[6], v[7], v[8]};
    s.decelerator = {v[3], v[4], v[5], v[9], v[10], v[11]};
    return s;
}

// d/dt of the packed state: the rates, then the accelerations.
inline StateVector derivative(const State& s, const Acceleration& a) {
    const BodyState& f = s.forebody;
    const BodyState& d = s.decelerator;
    return {f.x_rate,         f.z_rate,        f.pitch_rate,    d.x_rate,
            d.z_rate,         d.pitch_rate,    a.forebody.x,    a.forebody.z,
            a.forebody.pitch, a.decelerator.x, a.decelerator.z, a.decelerator.pitch};
}

}  // namespace paraload
