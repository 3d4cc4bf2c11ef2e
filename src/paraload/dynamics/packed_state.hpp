// The one place where the named state becomes the integrator's array, and
// the layout of that array: the six coordinates (positions and angles: the
// origin of X and Z is arbitrary, so absolute tolerance only), then their
// six rates. A component that adds states appends them after index 11 and
// its layout block to model_state_layout() (math/state_layout.hpp).
#pragma once

#include <array>

#include "paraload/dynamics/state.hpp"
#include "paraload/math/state_layout.hpp"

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

// The layout of pack()'s array, in its order; every scale 1 (m, rad, m/s,
// rad/s: the tolerances are given in SI units).
inline StateLayout make_model_state_layout() {
    StateLayout l;
    for (const char* body : {"forebody.", "decelerator."})
        for (const char* q : {"x", "z", "pitch"})
            l.append(std::string(body) + q, StateKind::position);
    for (const char* body : {"forebody.", "decelerator."})
        for (const char* q : {"x_rate", "z_rate", "pitch_rate"})
            l.append(std::string(body) + q, StateKind::rate);
    return l;
}

inline const StateLayout& model_state_layout() {
    static const StateLayout layout = make_model_state_layout();
    return layout;
}

}  // namespace paraload
