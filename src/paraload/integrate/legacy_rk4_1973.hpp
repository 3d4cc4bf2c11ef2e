// The 1973 main program's Runge-Kutta step, with its bookkeeping as listed.
//
// It is classical fourth-order Runge-Kutta for the second-order system
// q'' = f(q, q', t), written as increments on the state in place: stage 1 at
// t, stages 2 and 3 at t + dt/2 (T advances by dt/2 after stages 1 and 3),
// stage 4 at t + dt. It is kept literally rather than replaced by a textbook
// RK4 because the 1973 right-hand side is not pure: each call updates SUBR's
// memory, and with elastic suspension lines SUSPEN moves the decelerator
// inside the call, a move these in-place increments carry into the result.
// (Read with the OCR repaired: DO 76 I=4,6 and XP=XP-DT*(...).)
//
// Unlike the other steppers it stays bound to the named State, on purpose:
// it exists to reproduce the 1973 program's sequence bit for bit, which
// only the 1973 model has (IntegratorSettings refuses the listing's call
// sequence with any other integrator, and a component that adds states is
// not part of that program); its increments are those of the second-order
// form q'' = f over the six coordinates, which a component's first-order
// states would not have; and it moves the State the call itself moves.
#pragma once

#include <array>

#include "paraload/dynamics/state.hpp"

namespace paraload {

namespace detail {
inline constexpr int kCoordinates = 6;  // X, Z, theta, Xp, Zp, theta_p
inline std::array<double*, kCoordinates> positions(State& s) {
    return {&s.forebody.x,    &s.forebody.z,    &s.forebody.pitch,
            &s.decelerator.x, &s.decelerator.z, &s.decelerator.pitch};
}
inline std::array<double*, kCoordinates> rates(State& s) {
    return {&s.forebody.x_rate,    &s.forebody.z_rate,    &s.forebody.pitch_rate,
            &s.decelerator.x_rate, &s.decelerator.z_rate, &s.decelerator.pitch_rate};
}
inline std::array<double, kCoordinates> as_array(const Acceleration& a) {
    return {a.forebody.x,    a.forebody.z,    a.forebody.pitch,
            a.decelerator.x, a.decelerator.z, a.decelerator.pitch};
}
}  // namespace detail

// `call(state, t)` returns the accelerations and may change `state`.
template <typename Call>
void legacy_rk4_1973_step(State& s, double& t, double dt, Call&& call) {
    std::array<std::array<double, detail::kCoordinates>, 4> aa{};  // AA(I,J) = acceleration * DT
    const auto x = detail::positions(s);
    const auto v = detail::rates(s);
    for (int j = 0; j < 4; ++j) {
        const auto acc = detail::as_array(call(s, t));
        for (int i = 0; i < detail::kCoordinates; ++i) aa[j][i] = acc[i] * dt;
        for (int i = 0; i < detail::kCoordinates; ++i) {
            double& xi = *x[i];
            double& vi = *v[i];
            switch (j) {
                case 0:
                    xi = xi + vi * dt / 2.;
                    vi = vi + aa[0][i] / 2.;
                    break;
                case 1:
                    xi = xi + aa[0][i] * dt / 4.;
                    vi = vi - aa[0][i] / 2. + aa[1][i] / 2.;
                    break;
                case 2:
                    xi = xi + dt * (vi / 2. - aa[0][i] / 4. + aa[1][i] / 4.);
                    vi = vi - aa[1][i] / 2. + aa[2][i];
                    break;
                default:
                    break;
            }
        }
        if (j == 0 || j == 2) t = t + dt / 2.;
    }
    for (int i = 0; i < detail::kCoordinates; ++i) {
        double& xi = *x[i];
        double& vi = *v[i];
        vi = vi - aa[2][i];
        xi = xi - dt * (vi + aa[1][i] / 2.);
        xi = xi + vi * dt + (aa[0][i] + aa[1][i] + aa[2][i]) * dt / 6.;
        vi = vi + (aa[0][i] + 2. * (aa[1][i] + aa[2][i]) + aa[3][i]) / 6.;
    }
}

}  // namespace paraload
