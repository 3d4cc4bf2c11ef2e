// The converged bridle solve leaves the angles the right-hand side does not
// read (CHI, MU, LAM, PHI and the sector limits) to complete_angles(): what
// it forms is what the solve formed at every evaluation before, exactly,
// PHI is the same angle as the listing's formula gives, and the sector
// limits are the stretched bridle's SIG1, SIG2.
#include <cmath>

#include <gtest/gtest.h>

#include "paraload/dynamics/equations_of_motion.hpp"
#include "paraload/dynamics/model.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/run/print_record_builder.hpp"
#include "paraload/run/run_control.hpp"
#include "paraload/tether/bridle_vector_form.hpp"

namespace paraload {
namespace {

Model sample_model(const ModelOptions& o) {
    return build_model(read_deck_file(PARALOAD_TEST_DATA "/validation/data/sample.deck").runs.at(0),
                       o);
}

// (t, state) at the sample's steps: the start, the peak and after.
std::vector<std::pair<double, State>> some_states(const Model& m) {
    std::vector<std::pair<double, State>> out;
    StepObserver observer;
    observer.on_step = [&](double t, const State& s, const Evaluation&) {
        if (t < 0.06 || std::fabs(t - 2.1) < 1e-9 || std::fabs(t - 6.5) < 1e-9)
            out.emplace_back(t, s);
    };
    Case c = m.input;
    c.run.end_time = 6.6;
    run_case(build_model(c, m.options), 1, IntegratorSettings::rk4(), &observer);
    return out;
}

TEST(PrintedTetherAngles, OnDemandAnglesAreTheOnesFormedAtEveryEvaluationBefore) {
    const Model m = sample_model(ModelOptions::manual());
    const auto states = some_states(m);
    ASSERT_GE(states.size(), 4u);
    for (const auto& [t, s] : states) {
        Evaluation e{};
        evaluate(m, t, s, ReactionControlState{}, e);
        const TetherSolution& w = e.tether;
        ASSERT_EQ(w.configuration, BridleConfiguration::both_legs) << t;
        ASSERT_TRUE(w.angles_pending) << t;
        EXPECT_TRUE(std::isnan(w.riser.CHI));
        EXPECT_TRUE(std::isnan(w.riser.MU));
        EXPECT_TRUE(std::isnan(w.ends.LAM));
        EXPECT_TRUE(std::isnan(w.riser.PHI));
        EXPECT_TRUE(std::isnan(w.sector1));
        EXPECT_TRUE(std::isnan(w.sector2));
        TetherSolution c = w;
        complete_angles(m.tether, s, c);
        EXPECT_FALSE(c.angles_pending);
        // As the solve formed them: NU from the unit vector to the
        // confluence point, CHI = atan2(A, B), MU and PHI wrapped.
        const Vector2 u = Vector2(w.ends.ABAR, w.ends.BBAR).normalized();
        const double nu = std::atan2(u.y(), u.x());
        const double chi = std::atan2(w.riser.A, w.riser.B);
        const double pi = m.k.pi;
        EXPECT_EQ(c.ends.LAM, nu) << t;
        EXPECT_EQ(c.riser.CHI, chi) << t;
        EXPECT_EQ(c.riser.MU,
                  std::remainder(-m.k.half_pi - s.decelerator.pitch - w.ends.NUP - chi, 2 * pi));
        // PHI from the pull's sine and cosine: the same angle to a rounding.
        EXPECT_NEAR(c.riser.PHI, std::remainder(m.k.half_pi - s.forebody.pitch - nu - chi, 2 * pi),
                    4e-15)
            << t;
        EXPECT_EQ(c.riser.PHI, std::atan2(w.pull.sin_phi, w.pull.cos_phi));
        EXPECT_EQ(c.riser.PHI, pull_off_angle(w));
        EXPECT_EQ(pull_off_angle(c), c.riser.PHI);
        EXPECT_EQ(c.riser.CHID, w.riser.CHID);
        EXPECT_EQ(c.riser.MUD, w.riser.MUD);
        EXPECT_EQ(c.riser.PHID, w.riser.PHID);
        EXPECT_EQ(c.sector1, sector_limit1(w));
        EXPECT_EQ(c.sector2, sector_limit2(w));
        EXPECT_EQ(sector_limit1(c), c.sector1);
        EXPECT_EQ(sector_limit2(c), c.sector2);
        // The limits are eqs. 110-111 of the bridle stretched to where the
        // legs meet at the confluence point.
        const Bridle& b = m.tether.bridle;
        const Vector2 confluence(w.ends.ABAR, w.ends.BBAR);
        const BridleGeometry stretched = bridle_geometry(
            (confluence - Vector2(b.attach1_axial, b.attach1_lateral)).norm(),
            (confluence - Vector2(b.attach2_axial, b.attach2_lateral)).norm(), b, m.k);
        EXPECT_NEAR(c.sector1, stretched.SIG1, 1e-12) << t;
        EXPECT_NEAR(c.sector2, stretched.SIG2, 1e-12) << t;
        EXPECT_GE(c.riser.PHI, -c.sector1);
        EXPECT_LE(c.riser.PHI, c.sector2);
        // A second call changes nothing; the printed row has them.
        TetherSolution again = c;
        complete_angles(m.tether, s, again);
        EXPECT_EQ(again.riser.CHI, c.riser.CHI);
        const PrintRecord p = build_print_record(m, t, s, e);
        const double deg = m.k.degrees_per_radian;
        EXPECT_EQ(p.riser_direction_deg, chi * deg);
        EXPECT_EQ(p.riser_angle_deg, c.riser.MU * deg);
        EXPECT_EQ(p.confluence_angle_deg, nu * deg);
        EXPECT_EQ(p.pull_off_angle_deg, c.riser.PHI * deg);
        EXPECT_EQ(p.sector_limit1_deg, c.sector1 * deg);
        EXPECT_EQ(p.sector_limit2_deg, c.sector2 * deg);
    }
}

TEST(PrintedTetherAngles, TheListingsCallFormsEveryAngle) {
    const Model m = sample_model(ModelOptions::listing_1973());
    CallMemory memory = initial_call_memory(m);
    State s = some_states(m).front().second;
    Evaluation e{};
    evaluate_listing_call(m, 0., s, memory, e);
    EXPECT_FALSE(e.tether.angles_pending);
    EXPECT_TRUE(std::isfinite(e.tether.riser.CHI));
    EXPECT_TRUE(std::isfinite(e.tether.riser.MU));
    EXPECT_TRUE(std::isfinite(e.tether.ends.LAM));
}

}  // namespace
}  // namespace paraload
