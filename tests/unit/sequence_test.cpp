// The parts of a sequence of decelerators (run/sequence.hpp): a release
// ends the run on its trigger under both drivers, and the next phase's case
// starts the forebody where the last one left it.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "paraload/dynamics/initial_state.hpp"
#include "paraload/dynamics/model.hpp"
#include "paraload/io/case/case_file.hpp"
#include "paraload/run/run_control.hpp"
#include "paraload/run/sequence.hpp"
#include "text_file.hpp"

namespace paraload {
namespace {

using paraload::test::read_text;
using paraload::test::replaced;

CaseFile released_at(const std::string& trigger) {
    std::string text = read_text(std::string(PARALOAD_TEST_DATA) + "/../examples/reefed_main.toml");
    text = replaced(text, "include_enclosed_air = true\n",
                    "include_enclosed_air = true\nrelease = " + trigger + "\n");
    return parse_case_toml(text, "released.toml");
}

TEST(Sequence, AReleaseEndsTheRunOnItsTrigger) {
    const CaseFile f = released_at("{ altitude_below = \"4000 m\" }");
    const Model m = build_model(f.runs.front().input, f.runs.front().options);
    for (const IntegrationMethod method : {IntegrationMethod::dopri5, IntegrationMethod::rk4}) {
        IntegratorSettings s;
        s.method = method;
        EndStateRecorder end;
        RunOutputs outputs;
        outputs.recorders = {&end};
        outputs.keep_blocks = false;
        const RunResult r = run_case(m, 1, s, outputs);
        ASSERT_EQ(r.end_reason, EndReason::released) << method_name(method);
        ASSERT_TRUE(end.seen());
        EXPECT_EQ(r.events.back().kind, EventKind::end_release);
        // The trigger reads the decelerator's altitude: located on the dense
        // output, or the first step of 0.025 s past it (the decelerator
        // falls at ~120 m/s there: 3 m; 4 m).
        const double tol = method == IntegrationMethod::rk4 ? 4. : 1e-6;
        EXPECT_NEAR(end.state().decelerator.z, 4000., tol) << method_name(method);
        EXPECT_EQ(end.time(), r.final_time);
    }
    // A time trigger is stepped to exactly.
    const CaseFile g = released_at("{ time = \"3 s\" }");
    const Model m2 = build_model(g.runs.front().input, g.runs.front().options);
    IntegratorSettings s;
    s.method = IntegrationMethod::dopri5;
    const RunResult r = run_case(m2, 1, s, nullptr);
    EXPECT_EQ(r.end_reason, EndReason::released);
    EXPECT_EQ(r.final_time, 3.);
}

TEST(Sequence, TheNextPhaseStartsWhereTheForebodyIs) {
    const CaseFile f = released_at("{ time = \"3 s\" }");
    const Case& next = f.runs.front().input;
    BodyState fb;
    fb.x = 123.4;
    fb.z = 3456.7;
    fb.pitch = 1.3;
    fb.pitch_rate = -0.02;
    fb.x_rate = 12.5;
    fb.z_rate = -98.25;
    const Case c = next_phase_case(next, 17.5, fb);
    EXPECT_EQ(c.run.start_time, 17.5);
    const Model m = build_model(c, f.runs.front().options);
    const State s = initial_state(m);
    EXPECT_EQ(s.forebody.x, fb.x);
    EXPECT_EQ(s.forebody.z, fb.z);
    EXPECT_EQ(s.forebody.pitch, fb.pitch);
    EXPECT_EQ(s.forebody.pitch_rate, fb.pitch_rate);
    EXPECT_NEAR(s.forebody.x_rate, fb.x_rate, 1e-13 * 100.);
    EXPECT_NEAR(s.forebody.z_rate, fb.z_rate, 1e-13 * 100.);
    // The decelerator trails along the flight path at the forebody's speed.
    const double path = std::atan2(fb.z_rate, fb.x_rate);
    EXPECT_NEAR(s.decelerator.pitch, path, 1e-15);
    EXPECT_NEAR(s.decelerator.x_rate, fb.x_rate, 1e-11);
    EXPECT_NEAR(s.decelerator.z_rate, fb.z_rate, 1e-11);
    EXPECT_EQ(s.decelerator.pitch_rate, 0.);
}

}  // namespace
}  // namespace paraload
