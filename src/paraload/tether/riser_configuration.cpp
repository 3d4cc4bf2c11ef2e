#include "paraload/tether/riser_configuration.hpp"

#include <limits>

namespace paraload {

void apply_configuration(const TetherParams& p, TetherMemory& m, BridleConfiguration choice,
                         double ks, double kphi) {
    const Bridle& b = p.bridle;
    const double inf = std::numeric_limits<double>::infinity();
    m.configuration = choice;
    if (choice == BridleConfiguration::at_attach_point1) {
        m.ends.ABAR = b.attach1_axial;
        m.ends.BBAR = b.attach1_lateral;
        m.unstretched_length = p.riser_length + b.leg1_length;
        m.stiffness = system_stiffness(ks, p.rigid_legs ? inf : b.leg1_stiffness);
        m.sector1 = m.bridle.ETA1;
        m.ends.LAM = m.bridle.LAM1;
    } else if (choice == BridleConfiguration::at_attach_point2) {
        m.ends.ABAR = b.attach2_axial;
        m.ends.BBAR = b.attach2_lateral;
        m.unstretched_length = p.riser_length + b.leg2_length;
        m.stiffness = system_stiffness(ks, p.rigid_legs ? inf : b.leg2_stiffness);
        m.sector2 = m.bridle.ETA2;
        m.ends.LAM = m.bridle.LAM2;
        if (m.ends.LAM > p.k.pi) m.ends.LAM = m.bridle.LAM2 - p.k.two_pi_bridle;
    } else {
        m.ends.ABAR = m.bridle.A0BAR;
        m.ends.BBAR = m.bridle.B0BAR;
        m.sector1 = m.bridle.SIG1;
        m.sector2 = m.bridle.SIG2;
        m.stiffness = system_stiffness(ks, kphi);
        m.unstretched_length = p.riser_length;
        m.ends.LAM = m.bridle.NU;
    }
}

void solution_from(const TetherMemory& m, const RiserKinematics& r, const RiserForce& force,
                   TetherSolution& out) {
    out.riser = r;
    out.ends = m.ends;
    out.tension = force.tension;
    out.damping_force = force.damping;
    out.stiffness = m.stiffness;
    out.unstretched_length = m.unstretched_length;
    out.sector1 = m.sector1;
    out.sector2 = m.sector2;
    out.configuration = m.configuration;
}

}  // namespace paraload
