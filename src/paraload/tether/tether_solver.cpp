#include "paraload/tether/tether_solver.hpp"

#include <cmath>
#include <limits>

#include "paraload/math/interpolation.hpp"
#include "paraload/tether/anderson_acceleration.hpp"
#include "paraload/tether/bridle_vector_form.hpp"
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

// Puts the riser on a configuration: its end on the forebody, LAM, LT0, K
// and the sector limits the listing prints as PHI1, PHI2 (the sigmas with
// both legs taut, the eta of the slack side otherwise).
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

TetherSolution solution_from(const TetherMemory& m, const RiserKinematics& r,
                             const RiserForce& force, TetherSolution out) {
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
    return solution_from(m, r, force, out);
}

// The unknowns of the converged solve: the stretch of leg 1, leg 2, and of
// suspension lines 1, 2 [m].
using Stretch = Eigen::Matrix<double, 4, 1>;

// The riser tension at riser length r.LT: T = K (LT - LT0) with K from
// KS(T) (the spring table is against tension), solved by substitution
// (K depends on T only through KS, weakly); zero while slack.
double consistent_tension(const TetherParams& p, TetherMemory& m, const RiserKinematics& r,
                          double kphi, double guess, double& ks, bool& out_of_table) {
    double t = guess;
    for (int i = 0; i < 50; ++i) {
        const Lookup1D k = lookup(p.line_stiffness, t);
        out_of_table = out_of_table || k.out_of_range;
        ks = k.value;
        apply_configuration(p, m, m.configuration, ks, kphi);
        const double next =
            r.LT < m.unstretched_length ? 0. : m.stiffness * (r.LT - m.unstretched_length);
        if (std::fabs(next - t) <= 1e-13 * std::fabs(next) + 1e-9) return next;
        t = next;
    }
    return t;
}

// One evaluation of the fixed-point map: geometry from the stretch `u`,
// configuration from the pull's direction, tension, and the stretch that
// tension produces. In vector form (bridle_vector_form.hpp): no angle is
// formed inside the iteration.
struct MapResult {
    Stretch next;
    RiserKinematics riser;  // A, B, LT and rates (angles filled at the end)
    BridleLegs legs;
    double tension;
    double ks;
    double sin_phi, cos_phi;  // of the pull on the two-leg bridle
    bool behind_bridle;
};

MapResult stretch_map(const TetherParams& p, const State& s, const Attitudes& att, TetherMemory& m,
                      const Stretch& u, double tension_guess, bool& out_of_table) {
    const Bridle& b = p.bridle;
    const SuspensionLines& sl = p.suspension;
    MapResult out{};
    out.next = Stretch::Zero();
    out.legs = bridle_legs(b, b.leg1_length + u[0], b.leg2_length + u[1]);
    if (p.elastic_suspension) {
        m.suspension =
            suspension_geometry(sl.line1_length + u[2], sl.line2_length + u[3], sl.skirt_span, p.k);
        m.ends.APBAR = m.suspension.APBAR;
        m.ends.BPBAR = m.suspension.BPBAR;
        m.ends.NUP = m.suspension.NUP;
    }
    // The pull from the two-leg confluence point, in forebody axes, decides
    // the configuration: inside the cone of the legs both are taut;
    // otherwise the side of the cone's axis it falls on says which leg is
    // slack (the boundaries are the legs' lines, shared with the slack
    // configurations).
    RiserEnds two_leg = m.ends;
    two_leg.ABAR = out.legs.confluence.x();
    two_leg.BBAR = out.legs.confluence.y();
    const RiserKinematics r2 = riser_vector(s, att, two_leg);
    const Vector2 pull((r2.A * att.cos_pitch + r2.B * att.sin_pitch) / r2.LT,
                       (-r2.A * att.sin_pitch + r2.B * att.cos_pitch) / r2.LT);
    const PullAngles pa = pull_angles(out.legs, pull);
    out.sin_phi = pa.sin_phi;
    out.cos_phi = pa.cos_phi;
    const Vector2 riser_end = out.legs.confluence + r2.LT * pull;  // forebody axes
    const BridleChoice bc = choose_configuration(b, b.leg1_length + u[0], b.leg2_length + u[1],
                                                 out.legs, pa, riser_end);
    const BridleConfiguration choice = bc.configuration;
    out.behind_bridle = bc.behind_bridle;
    double kphi = std::numeric_limits<double>::infinity();
    if (!p.rigid_legs) {
        const BridleStiffness st =
            p.stiffness_follows_stretch
                ? bridle_stiffness(pa.sin_sig1, pa.cos_sig1, pa.sin_sig2, pa.cos_sig2, pa.sin_sig12,
                                   b.leg1_stiffness, b.leg2_stiffness)
                : p.unstretched_stiffness;
        kphi = pull_off_stiffness(st, pa.sin_phi, pa.cos_phi);
    }
    m.bridle.A0BAR = out.legs.confluence.x();
    m.bridle.B0BAR = out.legs.confluence.y();
    apply_configuration(p, m, choice, p.line_stiffness.y.front(), kphi);
    out.riser = choice == BridleConfiguration::both_legs ? r2 : riser_vector(s, att, m.ends);
    out.tension = consistent_tension(p, m, out.riser, kphi, tension_guess, out.ks, out_of_table);
    if (choice == BridleConfiguration::both_legs && !p.rigid_legs) {
        const LegStretch d =
            leg_stretch_from_shares(out.tension, pa.sin_sig2_minus_phi, pa.sin_sig1_plus_phi,
                                    pa.sin_sig12, b.leg1_stiffness, b.leg2_stiffness);
        out.next[0] = d.leg1;
        out.next[1] = d.leg2;
    }
    if (p.elastic_suspension) {
        riser_angles(out.riser, s, m.ends, p.k, p.listing_angles);  // mu for the lines
        const LineStretch d = line_stretch(out.tension, out.ks, out.riser.MU, m.suspension);
        out.next[2] = d.line1;
        out.next[3] = d.line2;
    }
    return out;
}

// The printed angles of the converged bridle (NU, SIG1, SIG2 and, with a
// leg slack, the listing's sector limit ETA of that side), formed once.
void finish_bridle_angles(const TetherParams& p, TetherMemory& m, const BridleLegs& g) {
    const Vector2 c = g.confluence.normalized();
    m.bridle.NU = std::atan2(c.y(), c.x());
    m.bridle.SIG1 = std::atan2(cross(g.leg1, c), g.leg1.dot(c));
    m.bridle.SIG2 = std::atan2(cross(c, g.leg2), c.dot(g.leg2));
    if (m.configuration == BridleConfiguration::both_legs) {
        m.ends.LAM = m.bridle.NU;
        m.sector1 = m.bridle.SIG1;
        m.sector2 = m.bridle.SIG2;
    } else {
        // ETA1 = pi - BET1 - EPS1 (eq. 104): from the full geometry, once.
        const Bridle& b = p.bridle;
        const double r1 = (g.confluence - Vector2(b.attach1_axial, b.attach1_lateral)).norm();
        const double r2 = (g.confluence - Vector2(b.attach2_axial, b.attach2_lateral)).norm();
        const BridleGeometry full = bridle_geometry(r1, r2, b, p.k);
        m.bridle.ETA1 = full.ETA1;
        m.bridle.ETA2 = full.ETA2;
        if (m.configuration == BridleConfiguration::at_attach_point1) m.sector1 = full.ETA1;
        if (m.configuration == BridleConfiguration::at_attach_point2) m.sector2 = full.ETA2;
    }
}

// N = 2 unknowns (the legs) with rigid suspension lines, 4 with elastic.
template <int N>
TetherSolution solve_converged(const TetherParams& p, const State& s, const Attitudes& att,
                               TetherMemory& m, const IterationPolicy& policy) {
    TetherSolution out;
    // With elastic suspension lines the plain map is barely contractive or
    // not at all (the lines' and legs' compliances are counted both in K and
    // in the geometry): mix by half.
    AndersonAcceleration<N> anderson(N == 2 ? 1.0 : 0.5);
    BridleConfiguration previous = BridleConfiguration::both_legs;
    Stretch last_plain = Stretch::Zero();
    bool accelerated = false;
    Stretch u = Stretch::Zero();
    double tension = 0.;
    MapResult g{};
    for (int pass = 1;; ++pass) {
        g = stretch_map(p, s, att, m, u, tension, out.tension_out_of_table);
        out.passes = pass;
        out.line_stiffness = g.ks;
        if (!g.next.allFinite() || !std::isfinite(g.tension)) {
            // An extrapolated iterate left the geometry (a leg or line
            // stretched past its triangle): step back to the last plain
            // image and go on without the acceleration's history. From a
            // plain image it is a real failure, reported by the run.
            if (!accelerated || pass >= policy.max_passes) {
                out.converged = false;
                break;
            }
            u = last_plain;
            anderson.reset();
            accelerated = false;
            continue;
        }
        tension = g.tension;
        last_plain = g.next;
        if ((g.next - u).template lpNorm<Eigen::Infinity>() <= policy.stretch_tolerance) break;
        if (pass >= policy.max_passes) {
            out.converged = false;
            break;
        }
        // A change of configuration changes the map: start the
        // acceleration afresh from a plain step.
        if (pass > 1 && m.configuration != previous) anderson.reset();
        previous = m.configuration;
        u.template head<N>() = anderson.next(u.template head<N>(), g.next.template head<N>());
        accelerated = u != g.next;
    }
    out.behind_bridle = g.behind_bridle;
    finish_bridle_angles(p, m, g.legs);
    riser_angles(g.riser, s, m.ends, p.k, p.listing_angles);
    const RiserForce force =
        riser_force(g.riser.LT, m.unstretched_length, g.riser.LTD, m.stiffness, p.damping);
    return solution_from(m, g.riser, force, out);
}

}  // namespace

TetherSolution solve_tether(const TetherParams& p, const State& s, const Attitudes& att,
                            TetherMemory& m, const IterationPolicy& policy,
                            BodyState* decelerator) {
    if (policy.kind == IterationPolicy::Kind::converged)
        return p.elastic_suspension ? solve_converged<4>(p, s, att, m, policy)
                                    : solve_converged<2>(p, s, att, m, policy);
    return solve_listing(p, s, att, m, policy, decelerator);
}

}  // namespace paraload
