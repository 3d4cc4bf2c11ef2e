#include "paraload/tether/bridle_vector_form.hpp"

#include <cmath>
#include <limits>

namespace paraload {

BridleFrame bridle_frame(const Bridle& b) {
    BridleFrame f;
    f.attach1 = Vector2(b.attach1_axial, b.attach1_lateral);
    f.attach2 = Vector2(b.attach2_axial, b.attach2_lateral);
    const Vector2 span = f.attach2 - f.attach1;
    f.span = span.norm();
    f.inv_two_span = 1. / (2. * f.span);
    f.axis = span / f.span;
    f.left = quarter_left(f.axis);
    return f;
}

BridleLegs bridle_legs(const BridleFrame& f, double r1, double r2) {
    const double dl = f.span;
    // Reciprocals formed once and multiplied: the solve's passes are a
    // chain of divisions and square roots, each of which waits on the last.
    const double along = (r1 * r1 - r2 * r2 + dl * dl) * f.inv_two_span;
    const double h2 = r1 * r1 - along * along;
    BridleLegs g;
    if (!(h2 >= 0.)) {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        g.confluence = g.leg1 = g.leg2 = Vector2(nan, nan);
        g.inv_leg1_length = g.inv_leg2_length = nan;
        return g;
    }
    g.confluence = f.attach1 + along * f.axis + std::sqrt(h2) * f.left;
    g.inv_leg1_length = 1. / r1;
    g.inv_leg2_length = 1. / r2;
    g.leg1 = (g.confluence - f.attach1) * g.inv_leg1_length;
    g.leg2 = (g.confluence - f.attach2) * g.inv_leg2_length;
    return g;
}

BridleLegs bridle_legs(const Bridle& b, double r1, double r2) {
    return bridle_legs(bridle_frame(b), r1, r2);
}

UnstretchedBridle unstretched_bridle(const Bridle& b) {
    UnstretchedBridle u{b, bridle_frame(b), {}, 0.};
    u.legs = bridle_legs(u.frame, b.leg1_length, b.leg2_length);
    u.inv_ray_length = 1. / u.legs.confluence.norm();
    return u;
}

PullAngles pull_angles(const BridleLegs& g, const Vector2& w) {
    return pull_angles(g, w, 1. / g.confluence.norm());
}

PullAngles pull_angles(const BridleLegs& g, const Vector2& w, double inv_ray_length) {
    PullAngles a;
    a.inv_ray_length = inv_ray_length;
    const Vector2 c = g.confluence * a.inv_ray_length;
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

ComplianceRatio stretched_compliance_ratio(const BridleLegs& g, const Vector2& v, double inv_kh1,
                                           double inv_kh2) {
    // |C| sin, |C| cos of sigma1, sigma2; |C| |v| sin, cos of phi
    const Vector2& x = g.confluence;
    const double s1 = cross(g.leg1, x), c1 = g.leg1.dot(x);
    const double s2 = cross(x, g.leg2), c2 = x.dot(g.leg2);
    const double sp = cross(x, v), cp = x.dot(v);
    const double s12 = cross(g.leg1, g.leg2);
    const double x2 = x.squaredNorm();
    return {cp * cp * (s2 * s2 * inv_kh1 + s1 * s1 * inv_kh2) +
                sp * sp * (c2 * c2 * inv_kh1 + c1 * c1 * inv_kh2),
            x2 * x2 * v.squaredNorm() * s12 * s12};
}

ComplianceRatio fixed_compliance_ratio(const BridleLegs& g, const Vector2& v,
                                       const BridleCompliance& c) {
    const Vector2& x = g.confluence;
    const double sp = cross(x, v), cp = x.dot(v);
    return {cp * cp * c.longitudinal + sp * sp * c.transverse, x.squaredNorm() * v.squaredNorm()};
}

BridleChoice choose_configuration(const Bridle& b, double r1, double r2, const BridleLegs& g,
                                  const PullAngles& pull, const Vector2& end) {
    if (pull.sin_sig1_plus_phi >= 0. && pull.sin_sig2_minus_phi >= 0.)
        return {BridleConfiguration::both_legs, false};
    (void)g;
    const Vector2 p1(b.attach1_axial, b.attach1_lateral);
    const Vector2 p2(b.attach2_axial, b.attach2_lateral);
    // With one leg slack the riser's stretch is |end - P_i| - LH_i - LTR.
    // On arc i of the lens that is the true stretch and the other side's
    // is no larger (the arc lies inside the other disc), so the larger of
    // the two picks the arc; at the lens's other corner both fall short of
    // the true stretch and the larger is the nearer, and the tension stays
    // continuous where the choice changes.
    const double reach1 = (end - p1).norm() - r1;
    const double reach2 = (end - p2).norm() - r2;
    const BridleConfiguration c = reach1 >= reach2 ? BridleConfiguration::at_attach_point1
                                                   : BridleConfiguration::at_attach_point2;
    // On an arc the point of circle i facing the riser's end is within the
    // other leg's reach; at the other corner it is not.
    const Vector2 q1 = p1 + r1 * (end - p1).normalized();
    const Vector2 q2 = p2 + r2 * (end - p2).normalized();
    const bool on_an_arc = (q1 - p2).norm() <= r2 || (q2 - p1).norm() <= r1;
    return {c, !on_an_arc};
}

}  // namespace paraload
