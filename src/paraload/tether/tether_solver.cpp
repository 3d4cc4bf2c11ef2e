#include "paraload/tether/tether_solver.hpp"

#include <cmath>
#include <limits>

#include "paraload/math/interpolation.hpp"
#include "paraload/tether/spring_law.hpp"

namespace paraload {

TetherMemory initial_tether_memory(const TetherParams& p, const BridleGeometry& bridle,
                                   const SuspensionGeometry& suspension, double kspkb) {
    TetherMemory m;
    m.bridle = bridle;
    m.suspension = suspension;
    m.ends = {bridle.A0BAR,     bridle.B0BAR,     bridle.NU,
              suspension.APBAR, suspension.BPBAR, suspension.NUP};
    m.stiffness = kspkb;
    m.unstretched_length = p.riser_length;
    m.sector1 = bridle.SIG1;
    m.sector2 = bridle.SIG2;
    return m;
}

namespace {

// SUBR's test: phi against the sector limits of the point in use.
BridleConfiguration listing_choice(const TetherMemory& m, double phi) {
    if (phi < -m.sector1) return BridleConfiguration::at_attach_point1;
    if (phi > m.sector2) return BridleConfiguration::at_attach_point2;
    return BridleConfiguration::both_legs;
}

// The pull's angle from the two-leg confluence point, wrapped about the
// centre of the sector in which both legs are taut. The boundaries of the
// three configurations are rays through that point (a leg's line), so this
// choice agrees with the geometry on either side of them.
double two_leg_pull_angle(const TetherParams& p, const State& s, const Attitudes& att,
                          const TetherMemory& m, const RiserKinematics& current) {
    double phi = current.PHI;
    if (m.configuration != BridleConfiguration::both_legs) {
        RiserEnds two_leg = m.ends;
        two_leg.ABAR = m.bridle.A0BAR;
        two_leg.BBAR = m.bridle.B0BAR;
        two_leg.LAM = m.bridle.NU;
        phi = riser_kinematics(s, att, two_leg, p.k, p.listing_angles).PHI;
    }
    const double centre = 0.5 * (m.bridle.SIG2 - m.bridle.SIG1);
    return centre + std::remainder(phi - centre, 2 * p.k.pi);
}

BridleConfiguration geometric_choice(const TetherMemory& m, double phi_two_leg) {
    if (phi_two_leg < -m.bridle.SIG1) return BridleConfiguration::at_attach_point1;
    if (phi_two_leg > m.bridle.SIG2) return BridleConfiguration::at_attach_point2;
    return BridleConfiguration::both_legs;
}

// One pass of the iteration: put the riser on the chosen configuration, move
// the confluence point under `tension` pulling at `phi`, and set K and LT0
// to match. Returns the line stiffness KS used.
double bridle_pass(const TetherParams& p, TetherMemory& m, BridleConfiguration choice,
                   double tension, double phi, bool& out_of_table) {
    const Lookup1D ks = lookup(p.line_stiffness, tension);
    out_of_table = out_of_table || ks.out_of_range;
    const Bridle& b = p.bridle;
    const double kh1 = p.rigid_legs ? std::numeric_limits<double>::infinity() : b.leg1_stiffness;
    const double kh2 = p.rigid_legs ? std::numeric_limits<double>::infinity() : b.leg2_stiffness;
    m.configuration = choice;
    if (choice == BridleConfiguration::at_attach_point1) {
        m.ends.ABAR = b.attach1_axial;
        m.ends.BBAR = b.attach1_lateral;
        m.unstretched_length = p.riser_length + b.leg1_length;
        m.stiffness = system_stiffness(ks.value, kh1);
        m.sector1 = m.bridle.ETA1;
        m.ends.LAM = m.bridle.LAM1;
        return ks.value;
    }
    if (choice == BridleConfiguration::at_attach_point2) {
        m.ends.ABAR = b.attach2_axial;
        m.ends.BBAR = b.attach2_lateral;
        m.unstretched_length = p.riser_length + b.leg2_length;
        m.stiffness = system_stiffness(ks.value, kh2);
        m.sector2 = m.bridle.ETA2;
        m.ends.LAM = m.bridle.LAM2;
        if (m.ends.LAM > p.k.pi) m.ends.LAM = m.bridle.LAM2 - p.k.two_pi_bridle;
        return ks.value;
    }
    double kphi = std::numeric_limits<double>::infinity();
    if (!p.rigid_legs) {
        const LegStretch d = leg_stretch(tension, phi, m.bridle.SIG1, m.bridle.SIG2, kh1, kh2);
        m.bridle = bridle_geometry(b.leg1_length + d.leg1, b.leg2_length + d.leg2, b, p.k);
        const BridleStiffness st = p.stiffness_follows_stretch
                                       ? bridle_stiffness(m.bridle.SIG1, m.bridle.SIG2, kh1, kh2)
                                       : p.unstretched_stiffness;
        kphi = pull_off_stiffness(st, phi);
    }
    m.ends.ABAR = m.bridle.A0BAR;
    m.ends.BBAR = m.bridle.B0BAR;
    m.sector1 = m.bridle.SIG1;
    m.sector2 = m.bridle.SIG2;
    m.stiffness = system_stiffness(ks.value, kphi);
    m.unstretched_length = p.riser_length;
    m.ends.LAM = m.bridle.NU;
    return ks.value;
}

// The elastic suspension lines (SUSPEN): stretch each line under the riser
// tension and move the decelerator's confluence point.
void suspension_pass(const TetherParams& p, TetherMemory& m, double tension, double ks, double mu) {
    const LineStretch d = line_stretch(tension, ks, mu, m.suspension);
    const SuspensionLines& s = p.suspension;
    m.suspension =
        suspension_geometry(s.line1_length + d.line1, s.line2_length + d.line2, s.skirt_span, p.k);
    m.ends.APBAR = m.suspension.APBAR;
    m.ends.BPBAR = m.suspension.BPBAR;
    m.ends.NUP = m.suspension.NUP;
}

// The listing's SUSPEN, after moving the confluence point, puts the
// decelerator's c.g. where that point lies LT0 + TENS/K from the forebody's
// along the riser's direction chi (sin chi, cos chi as listed, so for B < 0
// the point lands on the other side).
void move_decelerator(const State& s, const Attitudes& a, const TetherMemory& m, double tension,
                      double chi, BodyState& decelerator) {
    const RiserEnds& e = m.ends;
    const double reach = m.unstretched_length + tension / m.stiffness;
    const BodyState& f = s.forebody;
    decelerator.x = f.x + e.ABAR * a.cos_pitch - e.BBAR * a.sin_pitch -
                    e.APBAR * a.cos_decel_pitch + e.BPBAR * a.sin_decel_pitch +
                    reach * std::sin(chi);
    decelerator.z = f.z + e.ABAR * a.sin_pitch + e.BBAR * a.cos_pitch -
                    e.APBAR * a.sin_decel_pitch - e.BPBAR * a.cos_decel_pitch +
                    reach * std::cos(chi);
}

}  // namespace

TetherSolution solve_tether(const TetherParams& p, const State& s_in, const Attitudes& att,
                            TetherMemory& m, const IterationPolicy& policy,
                            BodyState* decelerator) {
    State s = s_in;
    TetherSolution out;
    RiserKinematics r = riser_kinematics(s, att, m.ends, p.k, p.listing_angles);
    double tension = r.LT < m.unstretched_length ? 0. : m.stiffness * (r.LT - m.unstretched_length);
    RiserForce force{tension, 0.};
    for (int pass = 1;; ++pass) {
        const double phi_before = r.PHI;
        const double tension_before = tension;
        double phi = r.PHI;
        BridleConfiguration choice;
        if (policy.geometric_configuration) {
            phi = two_leg_pull_angle(p, s, att, m, r);
            choice = geometric_choice(m, phi);
        } else {
            choice = listing_choice(m, phi);
        }
        const double ks = bridle_pass(p, m, choice, tension, phi, out.tension_out_of_table);
        out.line_stiffness = ks;
        if (p.elastic_suspension) {
            suspension_pass(p, m, tension, ks, r.MU);
            if (decelerator != nullptr) {
                move_decelerator(s, att, m, tension, r.CHI, *decelerator);
                s.decelerator = *decelerator;
            }
        }
        r = riser_kinematics(s, att, m.ends, p.k, p.listing_angles);
        force = riser_force(r.LT, m.unstretched_length, r.LTD, m.stiffness, p.damping);
        tension = force.tension;
        out.passes = pass;
        if (pass >= policy.max_passes) {
            out.converged = false;
            break;
        }
        const bool phi_settled = std::fabs(r.PHI - phi_before) <= policy.phi_tolerance;
        const bool tension_settled =
            !policy.check_tension || std::fabs(tension - tension_before) <=
                                         policy.tension_tolerance * std::fabs(tension) + 1e-6;
        if (phi_settled && tension_settled) break;
    }
    out.riser = r;
    out.ends = m.ends;
    out.tension = force.tension;
    out.damping_force = force.damping;
    out.stiffness = m.stiffness;
    out.unstretched_length = m.unstretched_length;
    out.sector1 = m.sector1;
    out.sector2 = m.sector2;
    out.configuration = m.configuration;
    return out;
}

}  // namespace paraload
