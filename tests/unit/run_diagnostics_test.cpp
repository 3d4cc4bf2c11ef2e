// The run's diagnostics (run/run_diagnostics.hpp): what is reported the
// first times and then counted, and that a fatal fault is the run's last
// diagnostic whatever was counted before it.
#include "paraload/run/run_diagnostics.hpp"

#include <gtest/gtest.h>

#include <string>

#include "paraload/io/deck/deck_reader.hpp"

namespace paraload {
namespace {

using run_internal::RunDiagnostics;

const char* const kDeck = PARALOAD_TEST_DATA "/validation/data/sample.deck";

Model sample_model() {
    return build_model(read_deck_file(kDeck).runs.at(0), ModelOptions::manual());
}

// A run's diagnostics, fed by hand.
struct Fixture {
    Model model = sample_model();
    RunResult result;
    RunDiagnostics diag{result, model};
};

long count_code(const RunResult& r, const std::string& code) {
    long n = 0;
    for (const Diagnostic& d : r.diagnostics) n += d.code == code ? 1 : 0;
    return n;
}

TEST(RunDiagnostics, RiserBehindTheBridleIsWarnedOnceThenCounted) {
    Fixture f;
    RunDiagnostics& diag = f.diag;
    const RunResult& r = f.result;
    Evaluation e{};
    e.tether.behind_bridle = true;
    e.tether.riser.PHI = 0.5;
    e.tether.tension = 1000.;
    for (int i = 0; i < 5; ++i) diag.check(1.0 + 0.1 * i, e);
    e.tether.behind_bridle = false;
    diag.check(2.0, e);
    ASSERT_EQ(count_code(r, "riser-behind-bridle"), 1);
    EXPECT_EQ(r.diagnostics[0].time, 1.0);
    EXPECT_NE(r.diagnostics[0].message.find("PHI = 28.6479 deg"), std::string::npos)
        << r.diagnostics[0].message;
    diag.finish();
    ASSERT_EQ(count_code(r, "riser-behind-bridle-count"), 1);
    const Diagnostic& count = r.diagnostics.back();
    EXPECT_NE(count.message.find("at 5 calls in all, the last at T = 1.4 s"), std::string::npos)
        << count.message;
    EXPECT_EQ(count.time, 1.4);
}

TEST(RunDiagnostics, NoWarningWhenTheRiserStaysInFrontOfTheBridle) {
    Fixture f;
    f.diag.check(0.0, Evaluation{});
    f.diag.finish();
    EXPECT_TRUE(f.result.diagnostics.empty());
}

TEST(RunDiagnostics, TheFatalFaultIsTheLastDiagnosticAfterTheCounts) {
    Fixture f;
    RunDiagnostics& diag = f.diag;
    const RunResult& r = f.result;
    Evaluation e{};
    e.tether.converged = false;
    e.tether.passes = 40;
    for (int i = 0; i < 25; ++i) diag.check(0.01 * i, e);
    EXPECT_EQ(count_code(r, "bridle-not-converged"), 20);  // the first 20 in full
    diag.fatal(0.3, "non-finite", "numerical failure at T = 0.3 s: XDD is not finite");
    EXPECT_EQ(count_code(r, "non-finite"), 0);  // held until the run ends
    diag.finish();
    ASSERT_EQ(count_code(r, "bridle-not-converged-count"), 1);
    EXPECT_EQ(r.diagnostics.back().code, "non-finite");
    EXPECT_EQ(r.diagnostics.back().severity, Diagnostic::Severity::fatal);
    EXPECT_EQ(diag.not_converged(), 25);
}

}  // namespace
}  // namespace paraload
