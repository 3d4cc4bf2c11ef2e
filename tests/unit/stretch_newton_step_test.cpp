// The exact Newton step of the converged bridle solve (its Jacobian against
// the map's central differences), and what it does to the solve: the same
// fixed point as the plain iteration, in fewer passes.
#include "paraload/tether/stretch_newton_step.hpp"

#include <Eigen/LU>

#include <cmath>

#include <gtest/gtest.h>

#include "paraload/dynamics/equations_of_motion.hpp"
#include "paraload/dynamics/initial_state.hpp"
#include "paraload/dynamics/model.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/run/run_control.hpp"
#include "paraload/tether/bridle_vector_form.hpp"

namespace paraload {
namespace {

// The stretch map G(u) of the converged solve, both legs taut, formed
// from the public parts as converged_bridle.cpp forms a pass: the oracle
// the closed-form Jacobian is checked against.
struct MapAt {
    Eigen::Vector2d g;
    StretchPass pass;
    double compliance;  // 1 / K_phi
};

struct Rig {
    Bridle b;
    Eigen::Vector2d end;  // the riser's decelerator end, forebody axes
    double riser_length, ks;
    bool follows_stretch;
    BridleStiffness fixed;  // KBT, KBL when not
};

MapAt map_at(const Rig& r, const Eigen::Vector2d& u) {
    const Bridle& b = r.b;
    const BridleLegs legs = bridle_legs(b, b.leg1_length + u.x(), b.leg2_length + u.y());
    const Eigen::Vector2d riser = r.end - legs.confluence;
    const double lt = riser.norm();
    const Eigen::Vector2d w = riser / lt;
    const PullAngles a = pull_angles(legs, w);
    const double inv_s12 = 1. / a.sin_sig12;
    const ComplianceRatio c =
        r.follows_stretch
            ? stretched_compliance_ratio(legs, riser, 1. / b.leg1_stiffness, 1. / b.leg2_stiffness)
            : fixed_compliance_ratio(legs, riser,
                                     {1. / r.fixed.transverse, 1. / r.fixed.longitudinal});
    const double f = c.numerator / c.denominator;
    const double k = 1. / (1. / (2. * r.ks) + f);
    const double t = k * (lt - r.riser_length);
    const double q1 = a.sin_sig2_minus_phi * inv_s12, q2 = a.sin_sig1_plus_phi * inv_s12;
    MapAt m;
    m.g = Eigen::Vector2d(t * q1 / b.leg1_stiffness, t * q2 / b.leg2_stiffness);
    m.pass = {legs.confluence,
              legs.leg1,
              legs.leg2,
              1. / (b.leg1_length + u.x()),
              1. / (b.leg2_length + u.y()),
              w,
              1. / lt,
              t,
              k,
              q1,
              q2,
              inv_s12,
              a};
    m.compliance = f;
    return m;
}

Eigen::Matrix2d closed_form(const Rig& r, const MapAt& m) {
    const double a1 = 1. / r.b.leg1_stiffness, a2 = 1. / r.b.leg2_stiffness;
    const CompliancePartials f =
        r.follows_stretch
            ? stretched_compliance_partials(m.pass, m.compliance, a1, a2)
            : fixed_compliance_partials(m.pass, 1. / r.fixed.transverse, 1. / r.fixed.longitudinal);
    return stretch_map_jacobian(m.pass, f, a1, a2);
}

TEST(StretchNewtonStep, JacobianIsTheMapsDerivative) {
    // The sample's bridle pulled at angles across its sector and at loads
    // from light to the sample's peak (~2 MN, u of ~1.3 m), both KBT/KBL
    // laws: the closed form against central differences of the map.
    Rig r;
    r.b.leg1_length = 36.576;
    r.b.leg2_length = 6.096;
    r.b.attach1_axial = -12.192;
    r.b.attach2_axial = 24.384;
    r.b.attach1_lateral = r.b.attach2_lateral = 1.98118;
    r.b.leg1_stiffness = 1459390.;
    r.b.leg2_stiffness = 5837561.;
    r.riser_length = 60.;
    r.ks = 2.8e5;
    r.fixed = {2.1e6, 6.4e6};
    const BridleLegs rest = bridle_legs(r.b, r.b.leg1_length, r.b.leg2_length);
    const double nu = std::atan2(rest.confluence.y(), rest.confluence.x());
    int checked = 0;
    for (bool follows : {true, false}) {
        r.follows_stretch = follows;
        for (double phi : {-0.12, 0.0, 0.05}) {
            for (double stretch : {0.01, 3.5}) {
                const Eigen::Vector2d dir(std::cos(nu + phi), std::sin(nu + phi));
                r.end = rest.confluence + (r.riser_length + stretch) * dir;
                // From the unstretched bridle and from near the fixed point.
                const Eigen::Vector2d near =
                    stretch > 1. ? Eigen::Vector2d(1.28, 0.049) : Eigen::Vector2d(0.003, 1e-4);
                for (const Eigen::Vector2d& u : {Eigen::Vector2d(0., 0.), near}) {
                    const MapAt m = map_at(r, u);
                    ASSERT_GT(m.pass.tension, 0.);
                    const Eigen::Matrix2d j = closed_form(r, m);
                    const double h = 1e-6;
                    for (int col = 0; col < 2; ++col) {
                        Eigen::Vector2d du = Eigen::Vector2d::Zero();
                        du[col] = h;
                        const Eigen::Vector2d fd =
                            (map_at(r, u + du).g - map_at(r, u - du).g) / (2 * h);
                        const double scale = fd.norm() + 1e-3;
                        EXPECT_NEAR(j(0, col), fd.x(), 1e-6 * scale)
                            << follows << " " << phi << " " << stretch << " " << col;
                        EXPECT_NEAR(j(1, col), fd.y(), 1e-6 * scale)
                            << follows << " " << phi << " " << stretch << " " << col;
                        ++checked;
                    }
                    // Without the shares' and K_phi's change it would be off.
                    const Eigen::Vector2d q(m.pass.share1, m.pass.share2);
                    const Eigen::Vector2d hvec(q.x() / r.b.leg1_stiffness,
                                               q.y() / r.b.leg2_stiffness);
                    const Eigen::Matrix2d rank_one = -m.pass.stiffness * hvec * q.transpose();
                    if (stretch > 1.) {
                        EXPECT_GT((rank_one - j).norm(), 1e-3 * j.norm());
                    }
                }
            }
        }
    }
    EXPECT_EQ(checked, 48);
}

TEST(StretchNewtonStep, RankOneStepSolvesTheRankOneLinearMapInOneStep) {
    // G(u) = K (d - q . u) h with h_i = q_i / KH_i: the step from any u
    // lands on the fixed point u* = K d h / (1 + K q . h).
    const double k = 5.5e5, d = 3.2, q1 = 0.8, q2 = 0.35, kh1 = 1.46e6, kh2 = 5.84e6;
    const Eigen::Vector2d h(q1 / kh1, q2 / kh2);
    auto g = [&](const Eigen::Vector2d& u) { return (k * (d - q1 * u.x() - q2 * u.y())) * h; };
    const Eigen::Vector2d fixed = (k * d / (1. + k * (q1 * h.x() + q2 * h.y()))) * h;
    for (const Eigen::Vector2d& u : {Eigen::Vector2d(0., 0.), Eigen::Vector2d(1.3, -0.2)}) {
        const Eigen::Vector2d next = u + stretch_newton_step(g(u) - u, k, q1, q2, kh1, kh2);
        EXPECT_NEAR(next.x(), fixed.x(), 1e-14);
        EXPECT_NEAR(next.y(), fixed.y(), 1e-14);
    }
    // The plain image from zero is off by the factor 1 + K q . h.
    EXPECT_GT(g(Eigen::Vector2d::Zero()).x(), 1.2 * fixed.x());
}

TEST(StretchNewtonStep, StepSolvesALinearMapAtOnce) {
    // G(u) = G0 + J u: one step from any u lands on the fixed point.
    Eigen::Matrix2d j;
    j << -0.38, 0.001, 0.002, -0.031;
    const Eigen::Vector2d g0(1.7, 0.05);
    const Eigen::Vector2d fixed = (Eigen::Matrix2d::Identity() - j).inverse() * g0;
    for (const Eigen::Vector2d& u : {Eigen::Vector2d(0., 0.), Eigen::Vector2d(1.3, -0.2)}) {
        const Eigen::Vector2d next = u + stretch_newton_step(g0 + j * u - u, j);
        EXPECT_NEAR(next.x(), fixed.x(), 1e-14);
        EXPECT_NEAR(next.y(), fixed.y(), 1e-14);
    }
}

Model sample_manual() {
    return build_model(read_deck_file(PARALOAD_TEST_DATA "/validation/data/sample.deck").runs.at(0),
                       ModelOptions::manual());
}

Attitudes attitudes_of(const State& s) {
    return {std::sin(s.forebody.pitch), std::cos(s.forebody.pitch), std::sin(s.decelerator.pitch),
            std::cos(s.decelerator.pitch)};
}

// The sample's states at its first steps and around the peak (T = 2.1 s).
std::vector<State> sample_states(const Model& m) {
    std::vector<State> states;
    StepObserver observer;
    observer.on_step = [&](double t, const State& s, const Evaluation&) {
        if (t < 0.1 || (t > 1.9 && t < 2.3) || std::fmod(t, 1.) < 1e-9) states.push_back(s);
    };
    Case c = m.input;
    c.run.end_time = 5.;
    run_case(build_model(c, m.options), 1, &observer);
    return states;
}

TEST(ConvergedBridleNewtonStart, SameFixedPointAsThePlainIterationInFewerPasses) {
    const Model m = sample_manual();
    IterationPolicy plain = IterationPolicy::converged();
    plain.newton = false;
    const std::vector<State> states = sample_states(m);
    ASSERT_GT(states.size(), 10u);
    int passes_newton = 0, passes_plain = 0;
    for (const State& s : states) {
        TetherMemory a = m.reference, b = m.reference;
        const TetherSolution n =
            solve_tether(m.tether, s, attitudes_of(s), a, IterationPolicy::converged(), nullptr);
        const TetherSolution p = solve_tether(m.tether, s, attitudes_of(s), b, plain, nullptr);
        ASSERT_TRUE(n.converged);
        ASSERT_TRUE(p.converged);
        EXPECT_EQ(n.configuration, p.configuration);
        // Both within the 1e-9 m of the stretch's fixed point: the confluence
        // point within 2e-9 m, the riser's length too, and the tension within
        // K times that.
        EXPECT_NEAR(n.ends.ABAR, p.ends.ABAR, 2e-9);
        EXPECT_NEAR(n.ends.BBAR, p.ends.BBAR, 2e-9);
        EXPECT_NEAR(n.riser.LT, p.riser.LT, 2e-9);
        EXPECT_NEAR(n.tension, p.tension, 2e-9 * n.stiffness);
        EXPECT_NEAR(pull_off_angle(n), pull_off_angle(p), 1e-9);
        EXPECT_LE(n.passes, p.passes);
        passes_newton += n.passes;
        passes_plain += p.passes;
    }
    // 3 or 4 passes against 4 to 6.
    EXPECT_LE(passes_newton, passes_plain - static_cast<int>(states.size()) * 3 / 4);
}

int passes_at(const Model& m, const State& s, const IterationPolicy& policy) {
    TetherMemory memory = m.reference;
    return solve_tether(m.tether, s, attitudes_of(s), memory, policy, nullptr).passes;
}

TEST(ConvergedBridleNewtonStart, PassesAtTheBenchmarksStates) {
    const Model m = sample_manual();
    IterationPolicy by_the_map = IterationPolicy::converged();
    by_the_map.extrapolate_last_pass = false;
    const State start = initial_state(m);
    // T = 0: 2 passes and the last by its first-order update; 3 by the map.
    EXPECT_EQ(passes_at(m, start, IterationPolicy::converged()), 2);
    EXPECT_EQ(passes_at(m, start, by_the_map), 3);
    int most = 0, most_by_the_map = 0;
    for (const State& s : sample_states(m)) {
        most = std::max(most, passes_at(m, s, IterationPolicy::converged()));
        most_by_the_map = std::max(most_by_the_map, passes_at(m, s, by_the_map));
    }
    EXPECT_EQ(most, 3);
    EXPECT_EQ(most_by_the_map, 4);
}

// The last pass by its first-order update (IterationPolicy::
// extrapolate_last_pass) against the fixed point solved by the map to the
// last bits (the stretch to 1e-14 m): within 1e-11 m (1 % of the solve's
// tolerance), where the map's own last pass at the 1e-9 m tolerance may be
// 1e-9 m off. A wrong term of the update is off by the last step's size
// (4e-8 m at T = 0, 8e-7 m at the peak). Both forms of K_phi (eqs. 119-120
// of the stretched bridle, or its unstretched KBT, KBL), and the listing's
// angles (SIG1, SIG2 then formed from the legs at once).
TEST(ConvergedBridleNewtonStart, FirstOrderLastPassIsTheFixedPoint) {
    struct Variant {
        bool follows_stretch, listing_angles;
    };
    for (const Variant v : {Variant{true, false}, Variant{false, false}, Variant{true, true}}) {
        Model m = sample_manual();
        m.tether.stiffness_follows_stretch = v.follows_stretch;
        m.tether.listing_angles = v.listing_angles;
        IterationPolicy exact = IterationPolicy::converged();
        exact.extrapolate_last_pass = false;
        exact.stretch_tolerance = 1e-14;
        std::vector<State> states = sample_states(m);
        states.push_back(initial_state(m));
        int first_order = 0;
        for (const State& s : states) {
            TetherMemory a = m.reference, b = m.reference;
            TetherSolution n = solve_tether(m.tether, s, attitudes_of(s), a,
                                            IterationPolicy::converged(), nullptr);
            TetherSolution x = solve_tether(m.tether, s, attitudes_of(s), b, exact, nullptr);
            ASSERT_TRUE(n.converged);
            ASSERT_TRUE(x.converged);
            ASSERT_FALSE(x.last_pass_first_order);
            first_order += n.last_pass_first_order ? 1 : 0;
            EXPECT_EQ(n.configuration, x.configuration);
            EXPECT_NEAR(n.ends.ABAR, x.ends.ABAR, 1e-11);
            EXPECT_NEAR(n.ends.BBAR, x.ends.BBAR, 1e-11);
            EXPECT_NEAR(n.riser.LT, x.riser.LT, 1e-11);
            EXPECT_NEAR(n.stiffness, x.stiffness, 1e-11 * x.stiffness);
            EXPECT_NEAR(n.tension, x.tension, 1e-11 * x.stiffness);
            EXPECT_NEAR(pull_off_angle(n), pull_off_angle(x), 1e-11);
            EXPECT_NEAR(sector_limit1(n), sector_limit1(x), 1e-11);
            EXPECT_NEAR(sector_limit2(n), sector_limit2(x), 1e-11);
            complete_angles(m.tether, s, n);
            complete_angles(m.tether, s, x);
            EXPECT_NEAR(n.riser.CHI, x.riser.CHI, 1e-11);
            EXPECT_NEAR(n.riser.MU, x.riser.MU, 1e-11);
            EXPECT_NEAR(n.ends.LAM, x.ends.LAM, 1e-11);
        }
        // The update stood for the last pass at every state with both legs taut.
        EXPECT_EQ(first_order, static_cast<int>(states.size()));
    }
}

}  // namespace
}  // namespace paraload
