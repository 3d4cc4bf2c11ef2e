// The named state of the two bodies: the six generalized coordinates of the
// manual (X, Z, theta, Xp, Zp, theta_p) and their rates. Only
// dynamics/packed_state.hpp packs it into the integrator's array.
#pragma once

namespace paraload {

struct BodyState {
    double x = 0;           // X  [m], horizontal
    double z = 0;           // Z  [m], altitude
    double pitch = 0;       // theta [rad]
    double x_rate = 0;      // [m/s]
    double z_rate = 0;      // [m/s]
    double pitch_rate = 0;  // [rad/s]
};

struct State {
    BodyState forebody;
    BodyState decelerator;
};

// Second derivatives of the coordinates (eqs. 92-93).
struct BodyAcceleration {
    double x = 0;
    double z = 0;
    double pitch = 0;
};

struct Acceleration {
    BodyAcceleration forebody;
    BodyAcceleration decelerator;
};

}  // namespace paraload
