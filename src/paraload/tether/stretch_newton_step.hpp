// The Newton step of the converged bridle solve with both legs taut.
//
// The stretch map is G(u) = T(u) h with h_i = q_i / KH_i (q_i: leg i's
// tension per unit riser tension) and T = K (LT - LT0). Stretching leg i by
// du_i moves the confluence point so that the riser shortens by q . du
// (the pull is q1 e1 + q2 e2 along the legs' unit vectors e_i), so
// dG/du = -K h q^T: rank one, leaving out the slower change of the shares
// and of K with the geometry. Hand-written because it is two lines:
// (I - dG/du)^-1 by Sherman-Morrison turns the residual r = G(u) - u into
// the step r - K h (q . r) / (1 + K q . h). From the unstretched bridle it
// is the linearised solution T_lin = K (LT - LT0) / (1 + K sum q_i^2/KH_i).
#pragma once

#include <Eigen/Core>

namespace paraload {

inline Eigen::Vector2d stretch_newton_step(const Eigen::Vector2d& residual, double stiffness,
                                           double share1, double share2, double leg1_stiffness,
                                           double leg2_stiffness) {
    const Eigen::Vector2d h(share1 / leg1_stiffness, share2 / leg2_stiffness);
    const double q_dot_r = share1 * residual.x() + share2 * residual.y();
    const double q_dot_h = share1 * h.x() + share2 * h.y();
    return residual - (stiffness * q_dot_r / (1. + stiffness * q_dot_h)) * h;
}

}  // namespace paraload
