#include "paraload/tether/converged_bridle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "paraload/math/interpolation.hpp"
#include "paraload/tether/anderson_acceleration.hpp"
#include "paraload/tether/bridle_vector_form.hpp"
#include "paraload/tether/riser_configuration.hpp"
#include "paraload/tether/spring_law.hpp"
#include "paraload/tether/stretch_newton_step.hpp"

namespace paraload {
namespace {

// The Newton iteration's passes before the plain one takes over: well
// above what the Newton steps need when they converge, so that only a
// solve that does not converge quadratically falls back.
constexpr int kNewtonPasses = 12;

// The unknowns of the converged solve: the stretch of leg 1, leg 2, and of
// suspension lines 1, 2 [m].
using Stretch = Eigen::Matrix<double, 4, 1>;

// K of a configuration, as apply_configuration() sets it (eqs. 136-138).
double configuration_stiffness(const TetherParams& p, BridleConfiguration choice, double ks,
                               double kphi) {
    const double inf = std::numeric_limits<double>::infinity();
    if (choice == BridleConfiguration::at_attach_point1)
        return system_stiffness(ks, p.rigid_legs ? inf : p.bridle.leg1_stiffness);
    if (choice == BridleConfiguration::at_attach_point2)
        return system_stiffness(ks, p.rigid_legs ? inf : p.bridle.leg2_stiffness);
    return system_stiffness(ks, kphi);
}

// KS does not depend on the tension (one value, or all equal): K is then
// known before the tension and T = K (LT - LT0) needs no substitution.
bool is_constant(const Table1D& t) {
    for (double y : t.y)
        if (y != t.y.front()) return false;
    return true;
}

// Where lookup() would flag x as out of range (NaN included).
bool outside_table(const Table1D& t, double x) {
    if (t.x.size() <= 1) return false;
    return !(x >= t.x.front() && x <= t.x.back());
}

// The riser tension at riser length `lt`: T = K (LT - LT0), zero while
// slack, with K from KS(T). Sets `ks` and `k`. For a table against tension
// that varies, by substitution from `guess` (K depends on T only through
// KS, weakly).
double consistent_tension(const TetherParams& p, BridleConfiguration choice, double kphi, double lt,
                          double lt0, double guess, bool constant_ks, double& ks, double& k,
                          bool& out_of_table) {
    if (constant_ks) {
        ks = p.line_stiffness.y.front();
        k = configuration_stiffness(p, choice, ks, kphi);
        const double t = lt < lt0 ? 0. : k * (lt - lt0);
        out_of_table = out_of_table || outside_table(p.line_stiffness, t);
        return t;
    }
    double t = guess;
    for (int i = 0; i < 50; ++i) {
        const Lookup1D l = lookup(p.line_stiffness, t);
        out_of_table = out_of_table || l.out_of_range;
        ks = l.value;
        k = configuration_stiffness(p, choice, ks, kphi);
        const double next = lt < lt0 ? 0. : k * (lt - lt0);
        if (std::fabs(next - t) <= 1e-13 * std::fabs(next) + 1e-9) return next;
        t = next;
    }
    return t;
}

// What the passes of one solve share.
struct SolveContext {
    const TetherParams& p;
    const State& s;
    const Attitudes& att;
    const UnstretchedBridle* start;  // the unstretched bridle, if build_model()'s is current
    BridleFrame frame;
    DeceleratorEnd end;  // fixed with rigid suspension lines
    Vector2 end_in_forebody_axes;
    bool constant_ks;
    double inv_two_ks;  // 1 / (2 KS) with a constant KS: the riser's compliance
    double inv_kh1, inv_kh2;
    BridleCompliance unstretched_compliance;  // 1 / KBT, 1 / KBL of the unstretched bridle
};

// An earth-axes vector (a riser's decelerator end) in the forebody's axes.
Vector2 in_forebody_axes(const DeceleratorEnd& e, const Attitudes& att) {
    return {e.x * att.cos_pitch + e.z * att.sin_pitch, -e.x * att.sin_pitch + e.z * att.cos_pitch};
}

// One evaluation of the fixed-point map: geometry from the stretch `u`,
// configuration from the pull's direction, tension, and the stretch that
// tension produces. In vector form (bridle_vector_form.hpp): no angle is
// formed inside the iteration, and SUBR's variables in the memory are set
// once, from the last pass (settle()).
struct MapResult {
    Stretch next;
    BridleLegs legs;
    PullAngles pull;  // of the pull on the two-leg bridle
    BridleConfiguration configuration;
    bool behind_bridle;
    double bridle_compliance;  // 1 / K_phi (eq. 135), both legs taut; 0 for rigid legs
    double ks;                 // KS
    double stiffness;          // K
    double tension;
    DeceleratorEnd end;      // the decelerator's end less the forebody's c.g., earth axes
    double length;           // LT from the forebody's end in use, in forebody axes
    bool legs_stretch;       // both legs taut and elastic, riser taut
    double share1, share2;   // each leg's tension per unit riser tension
    Vector2 pull_direction;  // unit, along the riser from the confluence point
    double inv_length;       // 1 / LT (both legs)
    double inv_sin_sig12;    // 1 / sin(sigma1 + sigma2) (both legs, elastic)
};

// K_phi of a pass (infinite for rigid legs; unused with a leg slack).
double pull_off_stiffness_of(const TetherParams& p, const MapResult& g) {
    if (p.rigid_legs || g.configuration != BridleConfiguration::both_legs)
        return std::numeric_limits<double>::infinity();
    return 1. / g.bridle_compliance;
}

// The riser in earth axes from the pass's forebody end (the confluence
// point or the attach point in use), as riser_kinematics() forms it.
RiserKinematics earth_riser(const SolveContext& c, const MapResult& g) {
    RiserKinematics r{};
    Vector2 at = g.legs.confluence;
    if (g.configuration == BridleConfiguration::at_attach_point1) at = c.frame.attach1;
    if (g.configuration == BridleConfiguration::at_attach_point2) at = c.frame.attach2;
    riser_from(r, g.end, c.att, at.x(), at.y());
    return r;
}

// Writes every member of `out` (a pass's result, reused from pass to pass).
// With elastic suspension lines it also moves the decelerator's confluence
// point in `m`.
void stretch_map(const SolveContext& c, TetherMemory& m, const Stretch& u, double tension_guess,
                 bool& out_of_table, MapResult& out) {
    const TetherParams& p = c.p;
    const Bridle& b = p.bridle;
    const SuspensionLines& sl = p.suspension;
    out.next = Stretch::Zero();
    out.legs_stretch = false;
    out.share1 = out.share2 = 0.;
    const double r1 = b.leg1_length + u[0], r2 = b.leg2_length + u[1];
    // The first pass starts from the unstretched bridle, the same for every
    // solve: its legs (a square root and two divisions) and 1 / |C| (one
    // more of each) are formed once, by build_model().
    const bool unstretched = c.start != nullptr && u[0] == 0. && u[1] == 0.;
    if (unstretched)
        out.legs = c.start->legs;
    else
        out.legs = bridle_legs(c.frame, r1, r2);
    if (p.elastic_suspension) {
        m.suspension =
            suspension_geometry(sl.line1_length + u[2], sl.line2_length + u[3], sl.skirt_span, p.k);
        m.ends.APBAR = m.suspension.APBAR;
        m.ends.BPBAR = m.suspension.BPBAR;
        m.ends.NUP = m.suspension.NUP;
    }
    // The pull from the two-leg confluence point decides the configuration:
    // inside the cone of the legs both are taut; otherwise the side of the
    // cone's axis it falls on says which leg is slack (the boundaries are
    // the legs' lines, shared with the slack configurations).
    // The riser in forebody axes: the decelerator's end turned into them
    // once per solve (with rigid lines), so a pass forms the riser by a
    // difference and a length. The earth-axes riser the rest of the right-
    // hand side and the located slack events read is formed once, from the
    // last pass, as riser_kinematics() forms it (earth_riser()); its LT
    // differs from the pass's by a rounding at most.
    out.end = p.elastic_suspension ? decelerator_end(c.s, c.att, m.ends) : c.end;
    const Vector2 riser_end =
        p.elastic_suspension ? in_forebody_axes(out.end, c.att) : c.end_in_forebody_axes;
    const Vector2 riser = riser_end - out.legs.confluence;
    out.length = riser.norm();
    out.inv_length = 1. / out.length;
    const Vector2 pull = out.pull_direction = riser * out.inv_length;
    const PullAngles& pa = out.pull = unstretched
                                          ? pull_angles(out.legs, pull, c.start->inv_ray_length)
                                          : pull_angles(out.legs, pull);
    const BridleChoice bc = choose_configuration(b, r1, r2, out.legs, pa, riser_end);
    out.configuration = bc.configuration;
    out.behind_bridle = bc.behind_bridle;
    const bool both = out.configuration == BridleConfiguration::both_legs;
    double inv_sin_sig12 = 0.;
    ComplianceRatio compliance{0., 1.};  // 1 / K_phi
    if (both && !p.rigid_legs) {
        inv_sin_sig12 = 1. / pa.sin_sig12;
        compliance = p.stiffness_follows_stretch
                         ? stretched_compliance_ratio(out.legs, riser, c.inv_kh1, c.inv_kh2)
                         : fixed_compliance_ratio(out.legs, riser, c.unstretched_compliance);
    }
    out.bridle_compliance = compliance.numerator / compliance.denominator;
    double unstretched_length = p.riser_length;
    if (!both) {
        const bool one = out.configuration == BridleConfiguration::at_attach_point1;
        out.length = (riser_end - (one ? c.frame.attach1 : c.frame.attach2)).norm();
        unstretched_length = p.riser_length + (one ? b.leg1_length : b.leg2_length);
    }
    if (both && c.constant_ks) {
        // K = 1 / (1 / (2 KS) + 1 / K_phi), eqs. 136 and 139: the riser's
        // two lines in series with the bridle, as system_stiffness().
        out.ks = p.line_stiffness.y.front();
        out.stiffness =
            compliance.denominator / (c.inv_two_ks * compliance.denominator + compliance.numerator);
        out.tension = out.length < unstretched_length
                          ? 0.
                          : out.stiffness * (out.length - unstretched_length);
        out_of_table = out_of_table || outside_table(p.line_stiffness, out.tension);
    } else {
        out.tension = consistent_tension(p, out.configuration, pull_off_stiffness_of(p, out),
                                         out.length, unstretched_length, tension_guess,
                                         c.constant_ks, out.ks, out.stiffness, out_of_table);
    }
    if (both && !p.rigid_legs) {
        // Eqs. 115-118: each leg's tension per unit riser tension, and its stretch.
        out.share1 = pa.sin_sig2_minus_phi * inv_sin_sig12;
        out.share2 = pa.sin_sig1_plus_phi * inv_sin_sig12;
        out.next[0] = out.tension * out.share1 * c.inv_kh1;
        out.next[1] = out.tension * out.share2 * c.inv_kh2;
        out.legs_stretch = out.tension > 0.;
    }
    out.inv_sin_sig12 = inv_sin_sig12;
    if (p.elastic_suspension) {
        RiserKinematics r = earth_riser(c, out);
        riser_angles(r, c.s, m.ends, p.k, p.listing_angles);  // mu for the lines (LAM unused)
        const LineStretch d = line_stretch(out.tension, out.ks, r.MU, m.suspension);
        out.next[2] = d.line1;
        out.next[3] = d.line2;
    }
}

// A pass with both legs taut and stretching, as stretch_newton_step.hpp
// reads it.
StretchPass stretch_pass(const MapResult& g) {
    return {g.legs.confluence,
            g.legs.leg1,
            g.legs.leg2,
            g.legs.inv_leg1_length,
            g.legs.inv_leg2_length,
            g.pull_direction,
            g.inv_length,
            g.tension,
            g.stiffness,
            g.share1,
            g.share2,
            g.inv_sin_sig12,
            g.pull};
}

// How the pass's geometry moves with the confluence point (stretch_newton_step.hpp).
StretchSensitivity sensitivity(const SolveContext& c, const MapResult& g, const StretchPass& pass) {
    const CompliancePartials f =
        c.p.stiffness_follows_stretch
            ? stretched_compliance_partials(pass, g.bridle_compliance, c.inv_kh1, c.inv_kh2)
            : fixed_compliance_partials(pass, c.unstretched_compliance.transverse,
                                        c.unstretched_compliance.longitudinal);
    return stretch_sensitivity(pass, f);
}

// (sin a, cos a) turned by a small angle, to first order.
void turn(double& sin_a, double& cos_a, double by) {
    const double s = sin_a;
    sin_a += cos_a * by;
    cos_a -= s * by;
}

// The last pass, at u + du, from the pass `g` at u to first order in du
// (IterationPolicy::extrapolate_last_pass): the confluence point moved by
// dC = E^-T du, the legs, the ray and the riser turned, 1 / K_phi moved by
// its gradient (stretch_newton_step.hpp). Only what the solve reads of its
// last pass is formed: the confluence point, the legs' directions (the
// printed SIG1, SIG2 with the listing's angles), 1 / K_phi and the pull's
// sines and cosines of phi, sigma1 and sigma2; the tension and the riser
// then follow from the confluence point as after any pass. The members no
// later step reads (the pass's own tension, K, shares, riser, next stretch,
// sin(sigma1 + sigma2), 1 / |C|) are NaN. False, and `g` unchanged, if
// the update leaves the two-leg configuration or slackens the riser: the
// full pass decides those.
bool first_order_pass(MapResult& g, const StretchSensitivity& d, const Vector2& du) {
    const Vector2 dc = d.e_inv.transpose() * du;
    const double turn_ray = d.ray.dot(dc), turn1 = d.leg1.dot(dc), turn2 = d.leg2.dot(dc),
                 turn_pull = d.pull.dot(dc);
    PullAngles a = g.pull;
    // sines of sigma1 + phi and sigma2 - phi (the configuration's test) by their cosines
    const double cos_sig1_plus_phi = a.cos_sig1 * a.cos_phi - a.sin_sig1 * a.sin_phi;
    const double cos_sig2_minus_phi = a.cos_sig2 * a.cos_phi + a.sin_sig2 * a.sin_phi;
    a.sin_sig1_plus_phi += cos_sig1_plus_phi * (turn_pull - turn1);
    a.sin_sig2_minus_phi += cos_sig2_minus_phi * (turn2 - turn_pull);
    const double tension = g.tension + d.tension.dot(dc);
    if (!(a.sin_sig1_plus_phi >= 0. && a.sin_sig2_minus_phi >= 0. && tension > 0.)) return false;
    turn(a.sin_phi, a.cos_phi, turn_pull - turn_ray);
    turn(a.sin_sig1, a.cos_sig1, turn_ray - turn1);
    turn(a.sin_sig2, a.cos_sig2, turn2 - turn_ray);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    a.sin_sig12 = a.inv_ray_length = nan;
    g.pull = a;
    g.legs.confluence += dc;
    g.legs.leg1 += quarter_left(g.legs.leg1) * turn1;
    g.legs.leg2 += quarter_left(g.legs.leg2) * turn2;
    g.bridle_compliance += d.compliance.dot(dc);
    g.legs.inv_leg1_length = g.legs.inv_leg2_length = nan;
    g.tension = g.stiffness = g.share1 = g.share2 = g.length = g.inv_length = nan;
    g.inv_sin_sig12 = nan;
    g.pull_direction = Vector2(nan, nan);
    g.next.setConstant(nan);
    return true;
}

// SUBR's variables from the last pass: the confluence point, the
// configuration (ends, K, LT0, LAM, sector limits).
void settle(const TetherParams& p, TetherMemory& m, const MapResult& g) {
    m.bridle.A0BAR = g.legs.confluence.x();
    m.bridle.B0BAR = g.legs.confluence.y();
    apply_configuration(p, m, g.configuration, g.ks, pull_off_stiffness_of(p, g));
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

// When the Newton steps may stop a pass early (IterationPolicy::
// extrapolate_last_pass). Newton's convergence is quadratic: each step's
// errors are the last ones times the square of the steps' ratio theta =
// |du_k| / |du_k-1|. Two are measured at every pass: the residual |G(u) -
// u| (the stretch's) and how far the confluence point lies from where the
// last pass's first-order update put it (the geometry's). The pass at
// u_k + du_k is taken to first order instead of by the map when both,
// times theta^2, are within 1 % of the tolerance: the geometry and the
// stretch are then at least as near the fixed point as the full pass's
// test would require of them (the residuals at the sample's peak are in
// docs/numerics.md, "Speed").
class NewtonSettling {
  public:
    void reset() { have_step_ = false; }
    // Call at pass k >= 2, before stepped(): whether the update by `step`
    // may stand for pass k + 1.
    bool last_step(const MapResult& g, const Vector2& residual, const Vector2& step,
                   double tolerance) const {
        if (!have_step_ || !(last_step_norm_ > 0.)) return false;
        const double geometry_error =
            (g.legs.confluence - predicted_confluence_).template lpNorm<Eigen::Infinity>();
        const double error = std::max(residual.template lpNorm<Eigen::Infinity>(), geometry_error);
        const double theta = step.template lpNorm<Eigen::Infinity>() / last_step_norm_;
        return error * theta * theta <= 1e-2 * tolerance;
    }
    // A Newton step `step` taken from the pass `g`, whose legs give E^-1
    // (legs_inverse()).
    void stepped(const MapResult& g, const Eigen::Matrix2d& e_inv, const Vector2& step) {
        predicted_confluence_ = g.legs.confluence + e_inv.transpose() * step;
        last_step_norm_ = step.template lpNorm<Eigen::Infinity>();
        have_step_ = true;
    }

  private:
    bool have_step_ = false;
    double last_step_norm_ = 0.;
    Vector2 predicted_confluence_ = Vector2::Zero();
};

// The fixed point's iteration, from the unstretched bridle (u = 0). With
// `newton` (rigid lines) each pass with both legs taut and stretching takes
// a Newton step (stretch_newton_step.hpp; the first the linearised
// solution, the later ones exact), and once the steps have settled the last
// pass is their first-order update (first_order_pass()): the map is
// evaluated fewer times than the plain map with Anderson needs (counts in
// docs/numerics.md, "Speed"). Other passes (a leg slack, elastic lines,
// `newton` off) take the plain map accelerated by Anderson. Returns the
// last pass; `out` gets the passes and the flags.
template <int N>
MapResult iterate(const SolveContext& c, TetherMemory& m, const IterationPolicy& policy,
                  bool newton, int max_passes, TetherSolution& out) {
    const TetherParams& p = c.p;
    // With elastic suspension lines the plain map is barely contractive or
    // not at all (the lines' and legs' compliances are counted both in K and
    // in the geometry): mix by half.
    AndersonAcceleration<N> anderson(N == 2 ? 1.0 : 0.5);
    BridleConfiguration previous = BridleConfiguration::both_legs;
    Stretch last_plain = Stretch::Zero();
    bool accelerated = false;
    Stretch u = Stretch::Zero();
    double tension = 0.;
    MapResult g;  // every member written by each stretch_map() (not zeroed first: a rep stos)
    NewtonSettling settling;
    const bool extrapolate = newton && policy.extrapolate_last_pass && c.constant_ks;
    out.converged = true;
    out.last_pass_first_order = false;
    for (int pass = 1;; ++pass) {
        stretch_map(c, m, u, tension, out.tension_out_of_table, g);
        out.passes = pass;
        out.line_stiffness = g.ks;
        if (!g.next.template head<N>().allFinite() || !std::isfinite(g.tension)) {
            // An extrapolated iterate left the geometry (a leg or line
            // stretched past its triangle): step back to the last plain
            // image and go on without the acceleration's history. From a
            // plain image it is a real failure, reported by the run.
            if (!accelerated || pass >= max_passes) {
                out.converged = false;
                break;
            }
            u = last_plain;
            anderson.reset();
            settling.reset();
            accelerated = false;
            newton = false;
            continue;
        }
        tension = g.tension;
        last_plain = g.next;
        if ((g.next - u).template head<N>().template lpNorm<Eigen::Infinity>() <=
            policy.stretch_tolerance)
            break;
        if (pass >= max_passes) {
            out.converged = false;
            break;
        }
        // A change of configuration changes the map: start the
        // acceleration afresh from a plain step.
        if (pass > 1 && g.configuration != previous) anderson.reset();
        previous = g.configuration;
        if (newton && g.legs_stretch) {
            const Vector2 residual(g.next[0] - u[0], g.next[1] - u[1]);
            if (pass == 1) {
                const Vector2 step =
                    stretch_newton_step(residual, g.stiffness, g.share1, g.share2,
                                        p.bridle.leg1_stiffness, p.bridle.leg2_stiffness);
                settling.stepped(g, legs_inverse(g.legs.leg1, g.legs.leg2, g.inv_sin_sig12), step);
                u[0] += step.x();
                u[1] += step.y();
            } else {
                const StretchPass sp = stretch_pass(g);
                const StretchSensitivity d = sensitivity(c, g, sp);
                const Vector2 step = stretch_newton_step(
                    residual, stretch_map_jacobian(sp, d, c.inv_kh1, c.inv_kh2));
                const bool last =
                    extrapolate && settling.last_step(g, residual, step, policy.stretch_tolerance);
                settling.stepped(g, d.e_inv, step);
                u[0] += step.x();
                u[1] += step.y();
                if (last && first_order_pass(g, d, step)) {
                    out.last_pass_first_order = true;
                    break;
                }
            }
            anderson.reset();  // its secants are of the plain map's images only
        } else {
            settling.reset();
            u.template head<N>() = anderson.next(u.template head<N>(), g.next.template head<N>());
        }
        accelerated = u.template head<N>() != g.next.template head<N>();
    }
    out.behind_bridle = g.behind_bridle;
    return g;
}

// N = 2 unknowns (the legs) with rigid suspension lines, 4 with elastic.
template <int N>
void solve(const TetherParams& p, const State& s, const Attitudes& att, TetherMemory& m,
           const IterationPolicy& policy, TetherSolution& out) {
    // Every member of `out` is written below, not zeroed first (a clear of
    // the whole struct at every evaluation); the flags the iteration only
    // raises start lowered. TetherSolver.ConvergedSolveWritesEveryMember.
    out.tension_out_of_table = false;
    out.angles_pending = false;
    const DeceleratorEnd end = decelerator_end(s, att, m.ends);
    const bool constant_ks = is_constant(p.line_stiffness);
    const UnstretchedBridle* start =
        p.unstretched && p.unstretched->bridle == p.bridle ? &*p.unstretched : nullptr;
    const SolveContext c{
        p,
        s,
        att,
        start,
        start ? start->frame : bridle_frame(p.bridle),
        end,
        in_forebody_axes(end, att),
        constant_ks,
        constant_ks ? 1. / (2. * p.line_stiffness.y.front()) : 0.,
        1. / p.bridle.leg1_stiffness,
        1. / p.bridle.leg2_stiffness,
        {1. / p.unstretched_stiffness.transverse, 1. / p.unstretched_stiffness.longitudinal}};
    const bool newton = N == 2 && policy.newton;
    MapResult g =
        iterate<N>(c, m, policy, newton,
                   newton ? std::min(kNewtonPasses, policy.max_passes) : policy.max_passes, out);
    // Far from the unstretched bridle (loads no real case reaches) the
    // Newton steps may wander; the plain map with Anderson, as it was
    // before them, then has its full number of passes. Not when the first
    // pass (the same in both) already failed.
    if (newton && !out.converged && out.passes > 1) {
        const int spent = out.passes;
        g = iterate<N>(c, m, policy, false, policy.max_passes, out);
        out.passes += spent;
    }
    settle(p, m, g);
    RiserKinematics r = earth_riser(c, g);
    bool pending = false;
    riser_rates(r, s, att, m.ends);
    if (g.configuration == BridleConfiguration::both_legs && !p.listing_angles) {
        // What the run reads of the angles, PHI's rate; PHI and the sector
        // limits SIG1, SIG2 are kept as the last pass's sines and cosines
        // (riser_angles() would form PHI as pi/2 - THE - NU - CHI: the same
        // angle, to a rounding) and formed, with CHI, MU and NU, only where
        // they are read (complete_angles()): three of the five arctangents
        // an evaluation took.
        riser_angle_rates(r, s);
        pending = true;
    } else {
        finish_bridle_angles(p, m, g.legs);
        riser_angles(r, s, m.ends, p.k, p.listing_angles);
    }
    const RiserForce force = riser_force(r.LT, m.unstretched_length, r.LTD, m.stiffness, p.damping);
    solution_from(m, r, force, out);
    if (pending) {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        out.riser.CHI = out.riser.MU = out.riser.PHI = out.ends.LAM = nan;
        out.sector1 = out.sector2 = nan;
        out.angles_pending = true;
    }
    out.pull = g.pull;
}

}  // namespace

void complete_angles(const TetherParams& p, const State& s, TetherSolution& w) {
    if (!w.angles_pending) return;
    // As finish_bridle_angles() and riser_angles() form them, PHI and the
    // limits from the last pass's sines and cosines.
    const Vector2 c = Vector2(w.ends.ABAR, w.ends.BBAR).normalized();
    w.ends.LAM = std::atan2(c.y(), c.x());
    riser_angles(w.riser, s, w.ends, p.k, p.listing_angles);
    w.riser.PHI = pull_off_angle(w);
    w.sector1 = sector_limit1(w);
    w.sector2 = sector_limit2(w);
    w.angles_pending = false;
}

double pull_off_angle(const TetherSolution& w) {
    return w.angles_pending ? std::atan2(w.pull.sin_phi, w.pull.cos_phi) : w.riser.PHI;
}

double sector_limit1(const TetherSolution& w) {
    return w.angles_pending ? std::atan2(w.pull.sin_sig1, w.pull.cos_sig1) : w.sector1;
}

double sector_limit2(const TetherSolution& w) {
    return w.angles_pending ? std::atan2(w.pull.sin_sig2, w.pull.cos_sig2) : w.sector2;
}

void solve_converged_bridle(const TetherParams& p, const State& s, const Attitudes& att,
                            TetherMemory& m, const IterationPolicy& policy, TetherSolution& out) {
    if (p.elastic_suspension)
        solve<4>(p, s, att, m, policy, out);
    else
        solve<2>(p, s, att, m, policy, out);
}

}  // namespace paraload
