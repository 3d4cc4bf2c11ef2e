// The Newton step of the converged bridle solve with both legs taut.
//
// The solve seeks the fixed point u = G(u) of the legs' stretch: G(u) =
// T(u) h(u) with h_i = q_i / KH_i (q_i: leg i's tension per unit riser
// tension, eqs. 115-116) and T = K (LT - LT0) (eqs. 135-139). Its Jacobian
// is formed here in closed form, with every dependence the map has on the
// geometry: the riser's length, the legs' shares and K_phi (eq. 135), so
// the steps converge quadratically after the rank-one first step below.
// From the unstretched bridle that takes fewer passes than the rank-one
// Jacobian -K h q^T (the riser's length alone) at every step with Anderson
// acceleration, or the plain map, and fewer again with the last pass by
// its first-order update (converged_bridle.cpp; the counts are measured in
// docs/numerics.md, "Speed"). Hand-written: a 2 x 2 closed form is the
// point of the solve.
#pragma once

#include <Eigen/Core>

#include "paraload/tether/bridle_vector_form.hpp"

namespace paraload {

// One pass of the converged solve at the stretch u (both legs taut, riser
// taut), as the exact Newton step needs it.
struct StretchPass {
    Eigen::Vector2d confluence;               // C, forebody axes, from the c.g.
    Eigen::Vector2d leg1, leg2;               // e_i, unit, from attach point i to C
    double inv_leg1_length, inv_leg2_length;  // 1 / r_i, r_i = LH_i + u_i
    Eigen::Vector2d pull;                     // w, unit, from C along the riser
    double inv_riser_length;                  // 1 / LT
    double tension, stiffness;                // T = K (LT - LT0), K
    double share1, share2;                    // q: w = q1 e1 + q2 e2
    double inv_sin_sig12;                     // 1 / cross(e1, e2)
    // phi (w from the ray to C), sigma1, sigma2 and 1 / |C| (pull_angles())
    PullAngles angles;
};

// How 1 / K_phi depends on the angles, for the Jacobian below.
struct CompliancePartials {
    double phi, sig1, sig2;  // d(1/K_phi)/d(angle) [m/N/rad]
};

// Of 1 / K_phi = [cos^2 phi (sin^2 s2 / KH1 + sin^2 s1 / KH2) + sin^2 phi
// (cos^2 s2 / KH1 + cos^2 s1 / KH2)] / sin^2(s1 + s2), the stretched bridle's
// (stretched_compliance_ratio()), at value `f`.
inline CompliancePartials stretched_compliance_partials(const StretchPass& g, double f,
                                                        double inv_kh1, double inv_kh2) {
    const double r = g.inv_sin_sig12 * g.inv_sin_sig12;
    const double cos_2phi =
        g.angles.cos_phi * g.angles.cos_phi - g.angles.sin_phi * g.angles.sin_phi;
    const double cot12 =
        (g.angles.cos_sig1 * g.angles.cos_sig2 - g.angles.sin_sig1 * g.angles.sin_sig2) *
        g.inv_sin_sig12;
    return {2. * g.angles.sin_phi * g.angles.cos_phi *
                ((g.angles.cos_sig2 * g.angles.cos_sig2 - g.angles.sin_sig2 * g.angles.sin_sig2) *
                     inv_kh1 +
                 (g.angles.cos_sig1 * g.angles.cos_sig1 - g.angles.sin_sig1 * g.angles.sin_sig1) *
                     inv_kh2) *
                r,
            2. * g.angles.sin_sig1 * g.angles.cos_sig1 * inv_kh2 * cos_2phi * r - 2. * f * cot12,
            2. * g.angles.sin_sig2 * g.angles.cos_sig2 * inv_kh1 * cos_2phi * r - 2. * f * cot12};
}

// The same for KBT, KBL fixed (the unstretched bridle's): 1 / K_phi =
// cos^2 phi / KBL + sin^2 phi / KBT depends on phi alone.
inline CompliancePartials fixed_compliance_partials(const StretchPass& g, double inv_transverse,
                                                    double inv_longitudinal) {
    return {2. * g.angles.sin_phi * g.angles.cos_phi * (inv_transverse - inv_longitudinal), 0., 0.};
}

// How a pass's geometry moves with the confluence point C: stretching the
// legs by du moves C by dC = E^-T du (E = [e1 e2], e_i . dC = du_i), which
// turns the ray to C, the legs and the riser by dtheta_c = n_c . dC / |C|,
// dtheta_i = n_i . dC / r_i, dtheta_w = -n_w . dC / LT (n: a unit vector
// turned a quarter left), so that phi, sigma1 and sigma2 change by
// dtheta_w - dtheta_c, dtheta_c - dtheta_1 and dtheta_2 - dtheta_c; 1 /
// K_phi by its partials `f` times those, and the tension by dT = -K (w + T
// grad(1/K_phi)) . dC. The rows of the Jacobian below, and the last pass's
// first-order update (converged_bridle.cpp).
struct StretchSensitivity {
    Eigen::Vector2d ray, leg1, leg2, pull;  // d(theta)/dC of the ray to C, leg i, the riser
    Eigen::Vector2d compliance;             // d(1/K_phi)/dC
    Eigen::Vector2d tension;                // dT/dC
    Eigen::Matrix2d e_inv;                  // E^-1: dC = E^-T du
};

// E^-1 for the legs' unit vectors e1, e2 (E = [e1 e2], det E = sin(sigma1 + sigma2)).
inline Eigen::Matrix2d legs_inverse(const Eigen::Vector2d& leg1, const Eigen::Vector2d& leg2,
                                    double inv_sin_sig12) {
    Eigen::Matrix2d e_inv;
    e_inv << leg2.y(), -leg2.x(), -leg1.y(), leg1.x();
    return e_inv * inv_sin_sig12;
}

inline StretchSensitivity stretch_sensitivity(const StretchPass& g, const CompliancePartials& f) {
    StretchSensitivity d;
    const double inv_c = g.angles.inv_ray_length;
    d.ray = quarter_left(g.confluence) * (inv_c * inv_c);
    d.leg1 = quarter_left(g.leg1) * g.inv_leg1_length;
    d.leg2 = quarter_left(g.leg2) * g.inv_leg2_length;
    d.pull = quarter_left(g.pull) * (-g.inv_riser_length);
    d.compliance = f.phi * (d.pull - d.ray) + f.sig1 * (d.ray - d.leg1) + f.sig2 * (d.leg2 - d.ray);
    d.tension = -g.stiffness * (g.pull + g.tension * d.compliance);
    d.e_inv = legs_inverse(g.leg1, g.leg2, g.inv_sin_sig12);
    return d;
}

// dG/du of the stretch map G(u) = T(u) h(u), h_i = q_i / KH_i, exactly:
// with the sensitivities above, dq = E^-1 (dw - q1 de1 - q2 de2), and dG =
// (q dT + T dq) E^-T.
inline Eigen::Matrix2d stretch_map_jacobian(const StretchPass& g, const StretchSensitivity& d,
                                            double inv_kh1, double inv_kh2) {
    const Eigen::Matrix2d d_shares =
        d.e_inv * (quarter_left(g.pull) * d.pull.transpose() -
                   g.share1 * quarter_left(g.leg1) * d.leg1.transpose() -
                   g.share2 * quarter_left(g.leg2) * d.leg2.transpose());
    const Eigen::Vector2d q(g.share1, g.share2);
    Eigen::Matrix2d j = (q * d.tension.transpose() + g.tension * d_shares) * d.e_inv.transpose();
    j.row(0) *= inv_kh1;
    j.row(1) *= inv_kh2;
    return j;
}

inline Eigen::Matrix2d stretch_map_jacobian(const StretchPass& g, const CompliancePartials& f,
                                            double inv_kh1, double inv_kh2) {
    return stretch_map_jacobian(g, stretch_sensitivity(g, f), inv_kh1, inv_kh2);
}

// The Newton step for u = G(u): (I - dG/du) du = G(u) - u, by Cramer.
inline Eigen::Vector2d stretch_newton_step(const Eigen::Vector2d& residual,
                                           const Eigen::Matrix2d& jacobian) {
    const Eigen::Matrix2d a = Eigen::Matrix2d::Identity() - jacobian;
    const double inv_det = 1. / (a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0));
    return {(a(1, 1) * residual.x() - a(0, 1) * residual.y()) * inv_det,
            (a(0, 0) * residual.y() - a(1, 0) * residual.x()) * inv_det};
}

// The first step, from the unstretched bridle: Newton's with the rank-one
// Jacobian -K h q^T (the tension's dependence on the stretch through LT
// alone), by Sherman-Morrison: the step r - K h (q . r) / (1 + K q . h),
// i.e. the linearised solution T_lin = K (LT - LT0) / (1 + K sum q_i^2/KH_i).
// It needs no Jacobian. The exact step lands nearer the fixed point, but
// the passes that follow are as many, so the cheaper step is kept
// (docs/numerics.md, "Speed"). It is the fixed point's exact first-order
// term in the riser's reach beyond its length: a start tabulated per model
// would have to hold the higher orders to gain a pass (the same section).
inline Eigen::Vector2d stretch_newton_step(const Eigen::Vector2d& residual, double stiffness,
                                           double share1, double share2, double leg1_stiffness,
                                           double leg2_stiffness) {
    const Eigen::Vector2d h(share1 / leg1_stiffness, share2 / leg2_stiffness);
    const double q_dot_r = share1 * residual.x() + share2 * residual.y();
    const double q_dot_h = share1 * h.x() + share2 * h.y();
    return residual - (stiffness * q_dot_r / (1. + stiffness * q_dot_h)) * h;
}

}  // namespace paraload
