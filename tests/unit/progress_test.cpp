// The progress line: nothing when the stream is not a terminal; on a
// terminal (forced), after the delay, one line rewritten with '\r' and
// cleared at the end.
#include "paraload/io/output/progress.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>

#include "paraload/dynamics/model.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/run/run_control.hpp"
#include "paraload/run/run_summary.hpp"

namespace paraload {
namespace {

struct FakeClock {
    double now = 0;
    Progress::Clock clock() {
        return [this] { return now; };
    }
};

// Not a terminal: a whole line every 5 s of wall time (a long run shows it
// is alive in a log), nothing rewritten or cleared, nothing for a short run.
TEST(Progress, WholeLinesEveryFiveSecondsWhenNotATerminal) {
    std::ostringstream out;
    FakeClock clock;
    {
        Progress p(
            out, [] { return false; }, {}, clock.clock());
        p.begin_run(1, 14.0);
        for (int i = 0; i < 9; ++i) {
            clock.now += 0.5;
            p.update(0.1 * i);
        }
        EXPECT_EQ(out.str(), "") << "before 5 s";
        for (int i = 9; i < 100; ++i) {
            clock.now += 0.5;
            p.update(0.1 * i);
        }
        EXPECT_FALSE(p.active());
        EXPECT_FALSE(p.shown());
        p.finish();
    }
    const std::string text = out.str();
    EXPECT_EQ(text.find('\r'), std::string::npos);
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 10);  // at 5, 10, ... 50 s
    EXPECT_EQ(text.substr(0, text.find('\n')), "run 1: T = 0.9 / 14.0 s");
}

TEST(Progress, SilentWhenNotATerminalAndLogIntervalZero) {
    std::ostringstream out;
    FakeClock clock;
    ProgressOptions o;
    o.log_interval = 0;
    Progress p(
        out, [] { return false; }, o, clock.clock());
    p.begin_run(1, 14.0);
    for (int i = 0; i < 100; ++i) {
        clock.now += 0.5;
        p.update(0.1 * i);
    }
    EXPECT_EQ(out.str(), "");
}

TEST(Progress, WaitsAboutASecondThenRewritesOneLineAndClearsIt) {
    std::ostringstream out;
    FakeClock clock;
    Progress p(
        out, [] { return true; }, {}, clock.clock());
    p.begin_run(1, 14.0);
    clock.now = 0.5;
    p.update(3.0);
    EXPECT_EQ(out.str(), "") << "shown before the delay";
    clock.now = 1.2;
    p.update(12.3);
    EXPECT_EQ(out.str(), "\rrun 1: T = 12.3 / 14.0 s");
    EXPECT_TRUE(p.shown());
    clock.now = 1.25;  // within the interval: not redrawn
    p.update(12.4);
    EXPECT_EQ(out.str(), "\rrun 1: T = 12.3 / 14.0 s");
    clock.now = 1.4;
    p.update(13.9);
    EXPECT_EQ(out.str(), "\rrun 1: T = 12.3 / 14.0 s\rrun 1: T = 13.9 / 14.0 s");
    p.finish();
    const std::string blank(std::string("run 1: T = 13.9 / 14.0 s").size(), ' ');
    EXPECT_EQ(out.str(), "\rrun 1: T = 12.3 / 14.0 s\rrun 1: T = 13.9 / 14.0 s\r" + blank + "\r");
    EXPECT_FALSE(p.shown());
    p.finish();  // nothing more
    EXPECT_EQ(out.str().back(), '\r');
    EXPECT_EQ(out.str().size(), 2 * blank.size() + 4 + blank.size());
}

TEST(Progress, ShorterLineOverwritesTheLongerOne) {
    std::ostringstream out;
    FakeClock clock;
    Progress p(
        out, [] { return true; }, {0.0, 0.0}, clock.clock());
    p.begin_run(2, 100.0);
    p.update(99.5);
    p.update(5.0);
    EXPECT_EQ(out.str(), "\rrun 2: T = 99.5 / 100.0 s\rrun 2: T = 5.0 / 100.0 s ");
}

TEST(Progress, LaterRunsOfADeckShowAtOnceAndEachIsCleared) {
    std::ostringstream out;
    FakeClock clock;
    Progress p(
        out, [] { return true; }, {}, clock.clock());
    p.begin_run(1, 2.0);
    clock.now = 0.6;
    p.update(1.0);
    p.finish();  // run 1 took 0.6 s: never shown
    EXPECT_EQ(out.str(), "");
    p.begin_run(2, 3.0);
    clock.now = 1.1;  // the delay counts from the start of the work, not of each run
    p.update(0.5);
    EXPECT_EQ(out.str(), "\rrun 2: T = 0.5 / 3.0 s");
    p.begin_run(3, 3.0);  // clears run 2's line
    EXPECT_EQ(out.str(), "\rrun 2: T = 0.5 / 3.0 s\r" + std::string(22, ' ') + "\r");
    EXPECT_FALSE(p.shown());
}

TEST(Progress, DrivenByTheRunsObserverAndClearedAtTheEnd) {
    const Model model =
        build_model(read_deck_file(PARALOAD_TEST_DATA "/validation/data/sample.deck").runs.at(0),
                    ModelOptions::listing_1973());
    std::ostringstream out;
    FakeClock clock;
    Progress p(
        out, [] { return true; }, {}, clock.clock());
    p.begin_run(1, model.input.run.end_time);
    const StepObserver progress = p.observer();
    // Each step takes 10 ms of "wall time".
    const StepObserver tick{[&](double, const State&, const Evaluation&) { clock.now += 0.01; }};
    const StepObserver both = combine_observers({tick, progress});
    run_case(model, 1, &both);
    p.finish();
    const std::string text = out.str();
    EXPECT_NE(text.find("\rrun 1: T = "), std::string::npos);
    EXPECT_NE(text.find(" / 14.0 s"), std::string::npos);
    // Not before 1 s of wall time (100 steps of 0.025 s): T >= 2.5.
    EXPECT_EQ(text.find("T = 0."), std::string::npos);
    EXPECT_EQ(text.find("T = 1."), std::string::npos);
    // Ends with the line blanked and the cursor back at its start.
    EXPECT_EQ(text.back(), '\r');
    const std::size_t last_cr = text.find_last_of('\r', text.size() - 2);
    EXPECT_EQ(text.substr(last_cr + 1, text.size() - last_cr - 2).find_first_not_of(' '),
              std::string::npos);
}

TEST(Progress, DefaultCheckIsStderr) {
    // Under ctest stderr is a pipe or a file; either way the check must not
    // throw, and a Progress built on it follows it.
    std::ostringstream out;
    Progress p(out);
    EXPECT_EQ(p.active(), stderr_is_terminal());
}

}  // namespace
}  // namespace paraload
