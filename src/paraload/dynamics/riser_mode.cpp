#include "paraload/dynamics/riser_mode.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "paraload/dynamics/body_coupling.hpp"
#include "paraload/tether/spring_law.hpp"

namespace paraload {

double RiserMode::omega() const {
    return std::sqrt(std::max(0., stiffness * inverse_mass));
}

RiserMode riser_mode(const Model& m, const Evaluation& e) {
    const RiserKinematics& r = e.tether.riser;
    const RiserArms arms = riser_arms(r, riser_lever(e.attitudes, e.tether.ends));
    const double lt = r.LT > 0. ? r.LT : 1.;
    // dLT/dq: X, Z, theta; Xp, Zp, theta_p
    const double j[6] = {-r.A / lt, -r.B / lt, arms.forebody / lt,
                         r.A / lt,  r.B / lt,  arms.decelerator / lt};
    // J_f M_f^-1 J_f^T, with M_f y = J_f solved as the equations of motion
    // solve eq. 91
    BodyAcceleration y;
    solve_forebody_unchecked(forebody_mass_matrix(m.input.forebody, e.attitudes), j, y);
    const double forebody = j[0] * y.x + j[1] * y.z + j[2] * y.pitch;
    const double mp = e.decel_mass;
    const double decelerator =
        (j[3] * j[3] + j[4] * j[4]) / mp + j[5] * j[5] / e.inflation.pitch_inertia;
    return {e.tether.stiffness, m.input.riser.damping, forebody + decelerator};
}

RiserMode stiffest_riser_mode(const Model& m) {
    const Case& c = m.input;
    double kb = std::numeric_limits<double>::infinity();
    if (!m.options.rigid_bridle_legs)
        kb = std::max({m.bridle_stiffness.longitudinal, m.bridle_stiffness.transverse,
                       c.bridle.leg1_stiffness, c.bridle.leg2_stiffness});
    double k = 0.;
    for (double ks : c.riser.spring_constant.y) k = std::max(k, system_stiffness(ks, kb));
    double added = 0.;
    const auto& ma = c.decelerator.inflation.added_mass;
    if (!ma.empty()) added = *std::min_element(ma.begin(), ma.end());
    const double mp = c.decelerator.mass + std::max(0., added);
    return {k, c.riser.damping, 1. / c.forebody.mass + 1. / mp};
}

}  // namespace paraload
