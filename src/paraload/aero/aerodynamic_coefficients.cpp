#include "paraload/aero/aerodynamic_coefficients.hpp"

#include <cmath>

#include "paraload/math/interpolation.hpp"

namespace paraload {

Coefficients aerodynamic_coefficients(const AeroTables& t, double mach, double alpha,
                                      double moment_transfer) {
    // All four tables of a body share its Mach and alpha grids.
    const Segment m = locate(t.axial.mach, mach);
    const Segment a = locate(t.axial.alpha, std::fabs(alpha));
    Coefficients c;
    c.axial = bilinear(t.axial, m, a);
    c.normal = bilinear(t.normal, m, a);
    c.moment = bilinear(t.moment, m, a);
    c.moment = c.moment + moment_transfer * c.normal;
    c.damping_moment = bilinear(t.damping_moment, m, a);
    if (alpha < 0.) {
        c.normal = -c.normal;
        c.moment = -c.moment;
    }
    c.mach_out_of_range = m.out_of_range;
    c.alpha_out_of_range = a.out_of_range;
    return c;
}

}  // namespace paraload
