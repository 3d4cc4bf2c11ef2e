// The two pieces of the equations of motion that the riser's axial mode
// (dynamics/riser_mode.hpp) is also made of, written once for both: the
// forebody's mass matrix of eq. 91 with its solve, and the moment arms
// through which the riser's pull turns each body.
#pragma once

#include <cmath>

#include "paraload/case.hpp"
#include "paraload/dynamics/state.hpp"
#include "paraload/tether/riser_kinematics.hpp"

namespace paraload {

// Eq. 91's matrix: D11 = D22 = m, D12 = 0, D13 and D23 from the c.g.
// offset at the pitch, D33 the pitch inertia.
struct ForebodyMassMatrix {
    double mass = 0, d13 = 0, d23 = 0, pitch_inertia = 0;
};

inline ForebodyMassMatrix forebody_mass_matrix(const Forebody& fb, const Attitudes& att) {
    const double mass = fb.mass;
    return {mass, -mass * (fb.cg_lateral * att.cos_pitch + fb.cg_axial * att.sin_pitch),
            -mass * (fb.cg_lateral * att.sin_pitch - fb.cg_axial * att.cos_pitch),
            fb.pitch_inertia};
}

// M a = e solved by eliminating X'' and Z'' from the theta equation (the
// Schur complement): with D11 = D22 = m and D12 = 0 that is the whole of
// Crout's reduction, hand-written because the pivot is the quantity to
// check. Refused (false, `a` untouched) when the pivot has no usable size:
// CROUT's EPS = 1e-12, relative to the inertia here. (The matrix's entries
// as scalars: the right-hand side's hot path keeps them in registers.)
inline bool solve_forebody(double mass, double d13, double d23, double inertia, const double e[3],
                           BodyAcceleration& a) {
    const double pivot = inertia - (d13 * d13 + d23 * d23) / mass;
    if (!(std::fabs(pivot) > 1e-12 * std::fabs(inertia))) return false;
    a.pitch = (e[2] - d13 * e[0] / mass - d23 * e[1] / mass) / pivot;
    a.x = (e[0] - d13 * a.pitch) / mass;
    a.z = (e[1] - d23 * a.pitch) / mass;
    return true;
}
inline bool solve_forebody(const ForebodyMassMatrix& m, const double e[3], BodyAcceleration& a) {
    return solve_forebody(m.mass, m.d13, m.d23, m.pitch_inertia, e, a);
}

// The same without the check: a near-zero pivot gives huge or non-finite
// values.
inline void solve_forebody_unchecked(const ForebodyMassMatrix& m, const double e[3],
                                     BodyAcceleration& a) {
    const double mass = m.mass, d13 = m.d13, d23 = m.d23;
    const double pivot = m.pitch_inertia - (d13 * d13 + d23 * d23) / mass;
    a.pitch = (e[2] - d13 * e[0] / mass - d23 * e[1] / mass) / pivot;
    a.x = (e[0] - d13 * a.pitch) / mass;
    a.z = (e[1] - d23 * a.pitch) / mass;
}

// d(LT)/d(theta) and d(LT)/d(theta_p), times LT: the riser's pull P turns
// the forebody by -P arm.forebody / LT and the decelerator by
// -P arm.decelerator / LT.
struct RiserArms {
    double forebody = 0, decelerator = 0;
};

inline RiserArms riser_arms(const RiserKinematics& r, const RiserLever& lever) {
    return {r.A * lever.DADTHE + r.B * lever.DBDTHE, r.A * lever.DADTHP + r.B * lever.DBDTHP};
}

}  // namespace paraload
