#include "paraload/aero/generalized_forces.hpp"

namespace paraload {

BodyForces aerodynamic_forces(const Coefficients& c, double q, double s, double s_normal, double d,
                              double sth, double cth, double pitch_rate, double rate_speed) {
    BodyForces f;
    // QXP=-DYPRP*(SPI*CAP*CTHEP+SP*CNP*STHEP); QX=-DYPR*S*(CA*CTHE+CN*STHE)
    f.x = s == s_normal ? -q * s * (c.axial * cth + c.normal * sth)
                        : -q * (s * c.axial * cth + s_normal * c.normal * sth);
    f.z = q * s * (c.normal * cth - c.axial * sth);
    // A body at rest in the air has no damping moment (q -> 0 faster than
    // 1/V grows); the listing would divide by zero.
    const double rate_term = rate_speed > 0. ? c.damping_moment * pitch_rate * d / rate_speed : 0.;
    f.pitch = q * s * d * (c.moment + rate_term);
    return f;
}

}  // namespace paraload
