#include "paraload/aero/aerodynamic_coefficients.hpp"

#include <cmath>

#include "paraload/math/interpolation.hpp"

namespace paraload {
namespace {

// A table located on its own grid; its out-of-range flags are added to `flags`.
double own_grid_lookup(const Table2D& t, double mach, double abs_alpha, Coefficients& flags) {
    const Segment m = locate(t.mach, mach);
    const Segment a = locate(t.alpha, abs_alpha);
    flags.mach_out_of_range = flags.mach_out_of_range || m.out_of_range;
    flags.alpha_out_of_range = flags.alpha_out_of_range || a.out_of_range;
    return bilinear(t, m, a);
}

}  // namespace

bool tables_share_grid(const AeroTables& t) {
    for (const Table2D* other : {&t.normal, &t.moment, &t.damping_moment})
        if (other->mach != t.axial.mach || other->alpha != t.axial.alpha) return false;
    return true;
}

Coefficients aerodynamic_coefficients(const AeroTables& t, double mach, double alpha,
                                      double moment_transfer) {
    return aerodynamic_coefficients(t, tables_share_grid(t), mach, alpha, moment_transfer);
}

Coefficients aerodynamic_coefficients(const AeroTables& t, bool shared_grid, double mach,
                                      double alpha, double moment_transfer) {
    Coefficients c{};
    const double abs_alpha = std::fabs(alpha);
    if (shared_grid) {
        const Segment m = locate(t.axial.mach, mach);
        const Segment a = locate(t.axial.alpha, abs_alpha);
        const GridCell cell = grid_cell(t.axial.alpha.size(), m, a);
        c.axial = bilinear(t.axial, cell);
        c.normal = bilinear(t.normal, cell);
        c.moment = bilinear(t.moment, cell);
        c.damping_moment = bilinear(t.damping_moment, cell);
        c.mach_out_of_range = m.out_of_range;
        c.alpha_out_of_range = a.out_of_range;
    } else {
        c.axial = own_grid_lookup(t.axial, mach, abs_alpha, c);
        c.normal = own_grid_lookup(t.normal, mach, abs_alpha, c);
        c.moment = own_grid_lookup(t.moment, mach, abs_alpha, c);
        c.damping_moment = own_grid_lookup(t.damping_moment, mach, abs_alpha, c);
    }
    c.moment = c.moment + moment_transfer * c.normal;
    if (alpha < 0.) {
        c.normal = -c.normal;
        c.moment = -c.moment;
    }
    return c;
}

}  // namespace paraload
