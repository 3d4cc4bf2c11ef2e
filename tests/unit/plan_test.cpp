// plan(): the precedence of a case's equations, switches, integrator and
// outputs against the caller's overrides (run/plan.hpp).
#include "paraload/run/plan.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace paraload {
namespace {

// A case file's run under the manual's equations with elastic suspension
// lines and reaction control off, dopri5 at rtol 1e-8.
CaseRun manual_case() {
    CaseRun run;
    run.options = ModelOptions::manual();
    run.options.elastic_suspension_lines = true;
    run.options.reaction_control = false;
    run.switches = {{"rcs", false}, {"elastic-suspension", true}};
    run.integration.method = IntegrationMethod::dopri5;
    run.integration.rtol = 1e-8;
    return run;
}

// A deck's run: the 1973 set, nothing else said.
CaseRun deck_case() {
    CaseRun run;
    run.options = ModelOptions::listing_1973();
    return run;
}

TEST(Plan, WithoutOverridesTheCaseDecides) {
    const RunPlan p = plan(manual_case(), {});
    EXPECT_EQ(p.options.equations, EquationSet::manual);
    EXPECT_TRUE(p.options.elastic_suspension_lines);
    EXPECT_FALSE(p.options.reaction_control);
    EXPECT_EQ(p.integrator.method, IntegrationMethod::dopri5);
    EXPECT_EQ(p.integrator.rtol, 1e-8);
    EXPECT_EQ(p.integrator.atol, 1e-6);  // default_integrator()'s
    const RunPlan d = plan(deck_case(), {});
    EXPECT_EQ(d.options.equations, EquationSet::listing_1973);
    EXPECT_TRUE(d.options.lagged_bridle_iteration);
    EXPECT_EQ(d.integrator.method, IntegrationMethod::rk4);
}

TEST(Plan, AnEquationSetOverrideReappliesTheCaseSwitches) {
    RunOverrides o;
    o.equations = EquationSet::listing_1973;
    o.method = IntegrationMethod::rk4;  // the case's dopri5 cannot run the 1973 sequence
    const RunPlan p = plan(manual_case(), o);
    EXPECT_EQ(p.options.equations, EquationSet::listing_1973);
    EXPECT_TRUE(p.options.lagged_bridle_iteration);
    EXPECT_TRUE(p.options.legacy_constants);
    EXPECT_TRUE(p.options.elastic_suspension_lines);  // the case's switches, again
    EXPECT_FALSE(p.options.reaction_control);
}

TEST(Plan, ReactionControlThenSwitchesComeLast) {
    RunOverrides o;
    o.reaction_control = true;
    EXPECT_TRUE(plan(manual_case(), o).options.reaction_control);
    o.switches = {{"rcs", false}, {"elastic-suspension", false}};
    const RunPlan p = plan(manual_case(), o);
    EXPECT_FALSE(p.options.reaction_control);  // the switch after --rcs
    EXPECT_FALSE(p.options.elastic_suspension_lines);
}

TEST(Plan, TheOverridesIntegratorAndTolerancesWin) {
    RunOverrides o;
    o.method = IntegrationMethod::ros34pw2;
    o.atol = 1e-4;
    RunPlan p = plan(manual_case(), o);
    EXPECT_EQ(p.integrator.method, IntegrationMethod::ros34pw2);
    EXPECT_EQ(p.integrator.rtol, 1e-8);  // the case's, not overridden
    EXPECT_EQ(p.integrator.atol, 1e-4);
    o.rtol = 1e-3;
    o.max_step = 0.5;
    o.rk4_stability = IntegratorSettings::Rk4Stability::warn;
    p = plan(manual_case(), o);
    EXPECT_EQ(p.integrator.rtol, 1e-3);
    EXPECT_EQ(p.integrator.max_step, 0.5);
    EXPECT_EQ(p.integrator.rk4_stability, IntegratorSettings::Rk4Stability::warn);
}

TEST(Plan, TheCaseIntegratorUnderOverriddenEquationsIsRefusedNamingTheCase) {
    RunOverrides o;
    o.equations = EquationSet::listing_1973;
    try {
        plan(manual_case(), o);
        FAIL() << "dopri5 under the 1973 call sequence was planned";
    } catch (const PlanError& e) {
        EXPECT_NE(std::string(e.what()).find("integration.method = \"dopri5\" in the case file"),
                  std::string::npos)
            << e.what();
    }
    // Asked by the overrides themselves: refused, without blaming the case.
    o.method = IntegrationMethod::dopri5;
    try {
        plan(deck_case(), o);
        FAIL();
    } catch (const PlanError& e) {
        EXPECT_EQ(std::string(e.what()).find("in the case file"), std::string::npos) << e.what();
    }
}

TEST(Plan, ToleranceOverridesMustBePositiveAndFinite) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    for (double bad : {nan, inf, -inf, 0.0, -1e-6}) {
        RunOverrides o;
        o.rtol = bad;
        EXPECT_THROW(plan(manual_case(), o), PlanError) << bad;
        o = {};
        o.atol = bad;
        EXPECT_THROW(plan(manual_case(), o), PlanError) << bad;
        o = {};
        o.max_step = bad;
        EXPECT_THROW(plan(manual_case(), o), PlanError) << bad;
    }
    const auto message = positive_finite_problem("rtol", 0.0);
    ASSERT_TRUE(message);
    EXPECT_EQ(*message, "rtol: expected a positive, finite number (such as 1e-6), found 0");
    EXPECT_LT(positive_finite_problem("atol", nan)->size(), 80u);
    EXPECT_FALSE(positive_finite_problem("atol", 1e-9));
}

TEST(Plan, AnUnknownSwitchIsRefused) {
    RunOverrides o;
    o.switches = {{"bogus", true}};
    EXPECT_THROW(plan(manual_case(), o), PlanError);
}

TEST(Plan, EachOutputOverrideWinsAlone) {
    const CaseOutputs from_case{"case.csv", "case.lst", "case.json", "case_plots"};
    RunOverrides o;
    o.outputs.csv = "cli.csv";
    o.outputs.plots = "cli_plots";
    const RunPlan p = plan(manual_case(), o, from_case);
    EXPECT_EQ(p.outputs.csv, "cli.csv");
    EXPECT_EQ(p.outputs.listing, "case.lst");
    EXPECT_EQ(p.outputs.summary, "case.json");
    EXPECT_EQ(p.outputs.plots, "cli_plots");
    EXPECT_EQ(plan(manual_case(), {}).outputs.csv, "");
}

}  // namespace
}  // namespace paraload
