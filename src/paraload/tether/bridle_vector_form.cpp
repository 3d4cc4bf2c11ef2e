#include "paraload/tether/bridle_vector_form.hpp"

#include <cmath>
#include <limits>

namespace paraload {

BridleLegs bridle_legs(const Bridle& b, double r1, double r2) {
    const Vector2 p1(b.attach1_axial, b.attach1_lateral);
    const Vector2 p2(b.attach2_axial, b.attach2_lateral);
    const Vector2 span = p2 - p1;
    const double dl = span.norm();
    const Vector2 e = span / dl;
    const Vector2 left(-e.y(), e.x());
    const double along = (r1 * r1 - r2 * r2 + dl * dl) / (2. * dl);
    const double h2 = r1 * r1 - along * along;
    BridleLegs g;
    if (!(h2 >= 0.)) {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        g.confluence = g.leg1 = g.leg2 = Vector2(nan, nan);
        return g;
    }
    g.confluence = p1 + along * e + std::sqrt(h2) * left;
    g.leg1 = (g.confluence - p1) / r1;
    g.leg2 = (g.confluence - p2) / r2;
    return g;
}

PullAngles pull_angles(const BridleLegs& g, const Vector2& w) {
    const Vector2 c = g.confluence.normalized();
    PullAngles a;
    a.sin_phi = cross(c, w);
    a.cos_phi = c.dot(w);
    a.sin_sig1 = cross(g.leg1, c);
    a.cos_sig1 = g.leg1.dot(c);
    a.sin_sig2 = cross(c, g.leg2);
    a.cos_sig2 = c.dot(g.leg2);
    a.sin_sig12 = cross(g.leg1, g.leg2);
    a.sin_sig2_minus_phi = cross(w, g.leg2);
    a.sin_sig1_plus_phi = cross(g.leg1, w);
    return a;
}

}  // namespace paraload
