#include "paraload/tether/tether_solver.hpp"

#include <cmath>
#include <limits>

#include "paraload/math/interpolation.hpp"
#include "paraload/tether/converged_bridle.hpp"
#include "paraload/tether/riser_configuration.hpp"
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

// K_phi of eq. 135 for the bridle in memory (infinite for rigid legs).
double bridle_pull_off_stiffness(const TetherParams& p, const TetherMemory& m, double phi) {
    if (p.rigid_legs) return std::numeric_limits<double>::infinity();
    const BridleStiffness st =
        p.stiffness_follows_stretch
            ? bridle_stiffness(m.bridle.SIG1, m.bridle.SIG2, p.bridle.leg1_stiffness,
                               p.bridle.leg2_stiffness)
            : p.unstretched_stiffness;
    return pull_off_stiffness(st, phi);
}

// One pass of the listing's iteration: put the riser on the chosen
// configuration, move the confluence point under `tension` pulling at
// `phi`, and set K and LT0 to match. Returns the line stiffness KS used.
double bridle_pass(const TetherParams& p, TetherMemory& m, BridleConfiguration choice,
                   double tension, double phi, bool& out_of_table) {
    const Lookup1D ks = lookup(p.line_stiffness, tension);
    out_of_table = out_of_table || ks.out_of_range;
    if (choice == BridleConfiguration::both_legs && !p.rigid_legs) {
        const Bridle& b = p.bridle;
        const LegStretch d = leg_stretch(tension, phi, m.bridle.SIG1, m.bridle.SIG2,
                                         b.leg1_stiffness, b.leg2_stiffness);
        m.bridle = bridle_geometry(b.leg1_length + d.leg1, b.leg2_length + d.leg2, b, p.k);
    }
    apply_configuration(p, m, choice, ks.value, bridle_pull_off_stiffness(p, m, phi));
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

namespace {

TetherSolution solve_listing(const TetherParams& p, const State& s_in, const Attitudes& att,
                             TetherMemory& m, const IterationPolicy& policy,
                             BodyState* decelerator) {
    State s = s_in;
    TetherSolution out;
    RiserKinematics r = riser_kinematics(s, att, m.ends, p.k, p.listing_angles);
    double tension = r.LT < m.unstretched_length ? 0. : m.stiffness * (r.LT - m.unstretched_length);
    RiserForce force{tension, 0.};
    for (int pass = 1;; ++pass) {
        const double phi_before = r.PHI;
        const double phi = r.PHI;
        const BridleConfiguration choice = listing_choice(m, phi);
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
        // DABS(PHI-PHIB).GT..0083 (the OCR's PHID is PHIB)
        if (std::fabs(r.PHI - phi_before) <= policy.phi_tolerance) break;
    }
    solution_from(m, r, force, out);
    return out;
}

}  // namespace

void solve_tether(const TetherParams& p, const State& s, const Attitudes& att, TetherMemory& m,
                  const IterationPolicy& policy, BodyState* decelerator, TetherSolution& out) {
    if (policy.kind == IterationPolicy::Kind::converged)
        solve_converged_bridle(p, s, att, m, policy, out);
    else
        out = solve_listing(p, s, att, m, policy, decelerator);
}

TetherSolution solve_tether(const TetherParams& p, const State& s, const Attitudes& att,
                            TetherMemory& m, const IterationPolicy& policy,
                            BodyState* decelerator) {
    TetherSolution out;
    solve_tether(p, s, att, m, policy, decelerator, out);
    return out;
}

}  // namespace paraload
