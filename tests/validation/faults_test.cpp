// Numerical faults: a case that provokes each one, and the diagnostic it gets.
//
// The policy (run/run_control.cpp, README "Exit codes"):
//   - stop the run (fatal Diagnostic, end_reason numerical_failure,
//     final_block -1; the command exits 3 and leaves FILE.partial):
//       non-finite        a non-finite evaluation (TENS, DAMP, LT, an
//                         acceleration) or a non-finite state after a step;
//       singular-matrix   the forebody's mass matrix has no usable pivot
//                         (IY = M (XBAR^2 + ZBAR^2); the readers refuse it,
//                         so only a Case built in code reaches the run);
//       rk4-unstable      fixed-step RK4 amplifies the riser's oscillation
//                         beyond IntegratorSettings::amplification_limit,
//                         under Rk4Stability::stop (it stops a diverging run
//                         before its state overflows, so the non-finite test
//                         turns the check off); under Rk4Stability::warn
//                         it only warns;
//   - warn and go on (warning Diagnostic, the run ends by its constraints):
//       bridle-not-converged         the confluence-point iteration ran out
//                                    of passes ("ITERATION DOES NOT
//                                    CONVERGE" in the listing);
//       table-range-forebody-alpha,  a table read beyond its range, the end
//       table-range-forebody-mach,   value held (reported once per table, at
//       table-range-inflation-time,  the first evaluation out of range)
//       ... (decelerator Mach and alpha, gust time, tension).
//
// Each test checks the diagnostic's severity, code, time (within one step of
// the first accepted state where the quantity is out of range) and that its
// message names the quantities. The command's exit code and its partial
// files for a stopping fault are in cli_test.cpp; the listing file's FATAL
// line is checked here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include "paraload/dynamics/model.hpp"
#include "paraload/input/validation.hpp"
#include "paraload/integrate/integrator_settings.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/io/output/listing_writer.hpp"
#include "paraload/run/run_control.hpp"

namespace paraload {
namespace {

namespace fs = std::filesystem;
const std::string kData = std::string(PARALOAD_TEST_DATA) + "/validation/data/";

Case sample_case(const std::string& deck = "sample.deck") {
    const Deck d = read_deck_file(kData + deck);
    EXPECT_EQ(d.runs.size(), 1u);
    return d.runs.at(0);
}

std::vector<const Diagnostic*> with_code(const RunResult& r, const std::string& code) {
    std::vector<const Diagnostic*> out;
    for (const auto& d : r.diagnostics)
        if (d.code == code) out.push_back(&d);
    return out;
}

long count_fatal(const RunResult& r) {
    long n = 0;
    for (const auto& d : r.diagnostics) n += d.severity == Diagnostic::Severity::fatal;
    return n;
}

// The number after `key` in `message` ("ALPHA = 167.01 deg" -> 167.01).
std::optional<double> number_after(const std::string& message, const std::string& key) {
    const auto at = message.find(key);
    if (at == std::string::npos) return std::nullopt;
    const char* begin = message.c_str() + at + key.size();
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    if (end == begin) return std::nullopt;
    return v;
}

// A run, with the time of every accepted state and a predicate on it.
struct Watched {
    RunResult result;
    std::optional<double> first;  // first accepted time at which `when` held
};

Watched run_watching(const Model& m,
                     const std::function<bool(double, const State&, const Evaluation&)>& when,
                     const IntegratorSettings* settings = nullptr) {
    Watched w;
    StepObserver observer;
    observer.on_step = [&](double t, const State& s, const Evaluation& e) {
        if (!w.first && when(t, s, e)) w.first = t;
    };
    w.result = settings ? run_case(m, 1, *settings, &observer) : run_case(m, 1, &observer);
    return w;
}

// The step in use at time t.
double step_at(const Case& c, double t) {
    return t > c.run.step_switch_time ? c.run.step2 : c.run.step1;
}

// A warning that does not stop the run: the run ends by its constraints,
// with no fatal diagnostic, and the diagnostic appears exactly once.
const Diagnostic& single_warning(const RunResult& r, const std::string& code) {
    EXPECT_NE(r.end_reason, EndReason::numerical_failure);
    EXPECT_GE(r.final_block, 0);
    EXPECT_EQ(count_fatal(r), 0);
    const auto found = with_code(r, code);
    EXPECT_EQ(found.size(), 1u) << code;
    if (found.empty()) throw std::runtime_error("no " + code + " diagnostic");
    EXPECT_EQ(found[0]->severity, Diagnostic::Severity::warning);
    return *found[0];
}

// A table-range warning: "... (QUANTITY = value); the table's end value is
// held from here on (first at T = t s)".
void expect_table_message(const Diagnostic& d, const std::string& what,
                          const std::string& quantity) {
    EXPECT_NE(d.message.find(what), std::string::npos) << d.message;
    EXPECT_NE(d.message.find(quantity), std::string::npos) << d.message;
    EXPECT_NE(d.message.find("end value is held"), std::string::npos) << d.message;
    const auto t = number_after(d.message, "first at T = ");
    ASSERT_TRUE(t) << d.message;
    EXPECT_NEAR(*t, d.time, 1e-5 * std::max(1.0, std::abs(d.time))) << d.message;
}

std::string listing_of(const Model& m, const RunResult& r) {
    std::ostringstream out;
    write_listing(out, m.input, r);
    return out.str();
}

// ---- Faults that stop the run ----------------------------------------------

// The sample with DT1 = DT2 = 0.5 s: about the riser's spring-mass period
// (0.4 s), so RK4 diverges within a few steps. Without the stability check
// (Rk4Stability::off) the state overflows.
class NonFinite : public ::testing::TestWithParam<EquationSet> {};

TEST_P(NonFinite, LargeStepStopsTheRunWithTheLastFiniteState) {
    Case c = sample_case("sample_dt_0.5.deck");
    ASSERT_DOUBLE_EQ(c.run.step1, 0.5);
    // Under the manual equations the diverging forebody drops below HHH
    // before anything overflows, ending the run "by constraint": no floor.
    c.run.end_altitude = -1e300;
    const Model m = build_model(c, ModelOptions::for_set(GetParam()));
    const IntegratorSettings rk4 = IntegratorSettings::rk4(IntegratorSettings::Rk4Stability::off);
    double last_accepted = c.run.start_time;
    const Watched w = run_watching(
        m,
        [&](double t, const State&, const Evaluation&) {
            last_accepted = t;
            return false;
        },
        &rk4);
    const RunResult& r = w.result;
    EXPECT_EQ(r.end_reason, EndReason::numerical_failure);
    EXPECT_EQ(r.final_block, -1);
    ASSERT_EQ(count_fatal(r), 1);
    // It overflows, or first leaves the physical bounds (run/run_limits.hpp).
    auto found = with_code(r, "non-finite");
    for (const Diagnostic* b : with_code(r, "state-out-of-bounds")) found.push_back(b);
    ASSERT_EQ(found.size(), 1u);
    const Diagnostic& d = *found[0];
    EXPECT_EQ(d.severity, Diagnostic::Severity::fatal);
    // Within the step that started at the last accepted state.
    EXPECT_GE(d.time, last_accepted - 1e-9);
    EXPECT_LE(d.time, last_accepted + c.run.step1 + 1e-9);
    EXPECT_LT(d.time, c.run.end_time);  // long before TTT = 14 s
    // The time, what was not finite, and the last finite state by name.
    EXPECT_EQ(d.message.rfind("numerical failure at T = ", 0), 0u) << d.message;
    const auto t = number_after(d.message, "numerical failure at T = ");
    ASSERT_TRUE(t);
    EXPECT_NEAR(*t, d.time, 1e-5);
    EXPECT_TRUE(d.message.find(" is not finite") != std::string::npos ||
                d.message.find("the state is no longer finite") != std::string::npos ||
                d.message.find(" is beyond the physical bounds") != std::string::npos)
        << d.message;
    EXPECT_NE(d.message.find("last finite state, at T = "), std::string::npos) << d.message;
    for (const char* name : {"X=", " Z=", " THE=", " XD=", " ZD=", " THED=", " XP=", " ZP=",
                             " THEP=", " XPD=", " ZPD=", " THEPD="})
        EXPECT_NE(d.message.find(name), std::string::npos) << name << " in " << d.message;
    EXPECT_NE(d.message.find("DT1, DT2"), std::string::npos) << d.message;
    // The fatal diagnostic is the last one, and the blocks before it are kept.
    EXPECT_EQ(&r.diagnostics.back(), &d);
    EXPECT_FALSE(r.blocks.empty());
    EXPECT_LE(r.blocks.back().time, d.time + 1e-9);
    // The listing ends with it, and without "RUN ENDED BY CONSTRAINT".
    const std::string listing = listing_of(m, r);
    EXPECT_NE(listing.find("  FATAL: numerical failure at T = "), std::string::npos);
    EXPECT_EQ(listing.find("RUN ENDED BY CONSTRAINT"), std::string::npos);
}

// The same case with the stability check set to stop (Rk4Stability::stop,
// what the command uses): stopped at its first accepted state, before
// anything overflows, with the riser's mode and the steps that would do.
TEST_P(NonFinite, LargeStepIsStoppedAsUnstableFirst) {
    const Case c = sample_case("sample_dt_0.5.deck");
    const Model m = build_model(c, ModelOptions::for_set(GetParam()));
    const RunResult r =
        run_case(m, 1, IntegratorSettings::rk4(IntegratorSettings::Rk4Stability::stop));
    EXPECT_EQ(r.end_reason, EndReason::numerical_failure);
    EXPECT_EQ(r.final_block, -1);
    ASSERT_EQ(count_fatal(r), 1);
    EXPECT_TRUE(with_code(r, "non-finite").empty());
    const auto found = with_code(r, "rk4-unstable");
    ASSERT_EQ(found.size(), 1u);
    const Diagnostic& d = *found[0];
    EXPECT_EQ(d.severity, Diagnostic::Severity::fatal);
    EXPECT_GE(d.time, c.run.start_time);
    EXPECT_LE(d.time, c.run.start_time + c.run.step1 + 1e-9);
    EXPECT_EQ(d.message.rfind("numerical failure at T = ", 0), 0u) << d.message;
    for (const char* text : {"fixed-step RK4 at DT = 0.5 s is unstable for the riser", "K = ",
                             "omega = ", "omega*DT = ", "Use DT <= ", "state at T = ", " THEPD="})
        EXPECT_NE(d.message.find(text), std::string::npos) << text << " in " << d.message;
    // Announced before the run as a warning.
    const auto bound = with_code(r, "rk4-stability-bound");
    ASSERT_EQ(bound.size(), 1u);
    EXPECT_EQ(bound[0]->severity, Diagnostic::Severity::warning);
    EXPECT_DOUBLE_EQ(bound[0]->time, c.run.start_time);
    EXPECT_NE(bound[0]->message.find("DT = 0.5 s is beyond RK4's stability limit"),
              std::string::npos)
        << bound[0]->message;
}

// Rk4Stability::warn: the same "rk4-unstable" once, as a warning marked
// unreliable, and the run goes on (to the state bounds, overflow or below
// HHH).
TEST_P(NonFinite, LargeStepUnderWarnGoesOnAfterTheWarning) {
    const Case c = sample_case("sample_dt_0.5.deck");
    const Model m = build_model(c, ModelOptions::for_set(GetParam()));
    const RunResult r =
        run_case(m, 1, IntegratorSettings::rk4(IntegratorSettings::Rk4Stability::warn));
    const auto found = with_code(r, "rk4-unstable");
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0]->severity, Diagnostic::Severity::warning);
    EXPECT_TRUE(found[0]->unreliable);
    EXPECT_GT(r.steps, 1);
    for (const auto& d : r.diagnostics) {
        if (d.severity == Diagnostic::Severity::fatal) {
            EXPECT_TRUE(d.code == "non-finite" || d.code == "state-out-of-bounds") << d.code;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(BothEquationSets, NonFinite,
                         ::testing::Values(EquationSet::listing_1973, EquationSet::manual),
                         [](const auto& info) {
                             return std::string(info.param == EquationSet::listing_1973
                                                    ? "Listing1973"
                                                    : "Manual");
                         });

// IY = M (XBAR^2 + ZBAR^2): the pivot of the forebody's mass matrix (eq. 91)
// is IY - M (XBAR^2 + ZBAR^2) = 0. validate_case refuses such a case; built
// in code, the run stops at its first evaluation.
class Singular : public ::testing::TestWithParam<EquationSet> {};

TEST_P(Singular, ForebodyMassMatrixStopsTheRunAtTheStart) {
    Case c = sample_case();
    c.forebody.cg_axial = 20;
    c.forebody.cg_lateral = 1.5;
    c.forebody.pitch_inertia = c.forebody.mass * (c.forebody.cg_axial * c.forebody.cg_axial +
                                                  c.forebody.cg_lateral * c.forebody.cg_lateral);
    const auto problems = validate_case(c);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].field, "IY");
    // build_model() refuses such a case; the run's own guard is reached by
    // a model whose input is changed after it was built.
    EXPECT_THROW(build_model(c, ModelOptions::for_set(GetParam())), InputError);
    Model m = build_model(sample_case(), ModelOptions::for_set(GetParam()));
    m.input.forebody = c.forebody;
    const RunResult r = run_case(m, 1);
    EXPECT_EQ(r.end_reason, EndReason::numerical_failure);
    EXPECT_EQ(r.final_block, -1);
    EXPECT_EQ(r.steps, 0);  // the first evaluation, before any step
    ASSERT_EQ(count_fatal(r), 1);
    const auto found = with_code(r, "singular-matrix");
    ASSERT_EQ(found.size(), 1u);
    const Diagnostic& d = *found[0];
    EXPECT_EQ(d.severity, Diagnostic::Severity::fatal);
    EXPECT_DOUBLE_EQ(d.time, c.run.start_time);
    EXPECT_NE(d.message.find("numerical failure at T = 0 s"), std::string::npos) << d.message;
    EXPECT_NE(d.message.find("the forebody's mass matrix is singular"), std::string::npos)
        << d.message;
    EXPECT_NE(d.message.find("last finite state, at T = 0 s"), std::string::npos) << d.message;
    EXPECT_NE(listing_of(m, r).find("  FATAL: numerical failure at T = 0 s"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(BothEquationSets, Singular,
                         ::testing::Values(EquationSet::listing_1973, EquationSet::manual),
                         [](const auto& info) {
                             return std::string(info.param == EquationSet::listing_1973
                                                    ? "Listing1973"
                                                    : "Manual");
                         });

// ---- Faults that only warn -------------------------------------------------

// A violent start under the 1973 equations: the booster level (THE = 0)
// across its -76 deg path and pitching down at 60 deg/s, the parachute
// pointing up (THEP = 90 deg). From T = 0.49 s the lagged bridle iteration
// runs out of its 10 passes at about a hundred calls; the first 20 are
// reported in full, then a count.
TEST(BridleNotConverged, ViolentStartWarnsAndTheListingSaysSo) {
    Case c = sample_case();
    const double rad = std::numbers::pi / 180;
    c.initial.pitch = 0;
    c.initial.pitch_rate = -60 * rad;
    c.initial.decel_pitch = 90 * rad;
    ASSERT_TRUE(validate_case(c).empty());
    const Model m = build_model(c, ModelOptions::listing_1973());
    const RunResult r = run_case(m, 1);
    EXPECT_NE(r.end_reason, EndReason::numerical_failure);
    EXPECT_EQ(count_fatal(r), 0);
    const auto found = with_code(r, "bridle-not-converged");
    ASSERT_EQ(found.size(), 20u);  // the first 20 in full, then a count
    const auto count = with_code(r, "bridle-not-converged-count");
    ASSERT_EQ(count.size(), 1u);
    EXPECT_EQ(count[0]->severity, Diagnostic::Severity::warning);
    const auto calls = number_after(count[0]->message, "did not converge at ");
    ASSERT_TRUE(calls) << count[0]->message;
    EXPECT_GT(*calls, 20);
    EXPECT_NE(count[0]->message.find("calls in all (the first 20 listed)"), std::string::npos)
        << count[0]->message;
    double previous = -1;
    for (const Diagnostic* d : found) {
        EXPECT_EQ(d->severity, Diagnostic::Severity::warning);
        EXPECT_GE(d->time, c.run.start_time);
        EXPECT_LE(d->time, c.run.end_time + c.run.step2);
        EXPECT_GE(d->time, previous);
        previous = d->time;
        // "bridle iteration did not converge in N passes at T = t s (PHI =
        // p deg, TENS = f N)"
        EXPECT_NE(d->message.find("bridle iteration did not converge in 10 passes"),
                  std::string::npos)
            << d->message;
        const auto t = number_after(d->message, "at T = ");
        ASSERT_TRUE(t) << d->message;
        EXPECT_NEAR(*t, d->time, 1e-5 * std::max(1.0, d->time));
        EXPECT_TRUE(number_after(d->message, "PHI = ")) << d->message;
        EXPECT_TRUE(number_after(d->message, "TENS = ")) << d->message;
    }
    // SUBR's FORMAT 50, once for each detailed diagnostic.
    const std::string listing = listing_of(m, r);
    std::size_t lines = 0;
    for (auto at = listing.find("ITERATION DOES NOT CONVERGE"); at != std::string::npos;
         at = listing.find("ITERATION DOES NOT CONVERGE", at + 1))
        ++lines;
    EXPECT_EQ(lines, 20u);
    EXPECT_NE(listing.find("RUN ENDED BY CONSTRAINT"), std::string::npos);
}

// The forebody's angle of attack runs from 166.0 deg at T = 0 to 167.4 deg
// near T = 0.95 s: an alpha grid that ends at 167 deg (its last column
// interpolated there between 135 and 180 deg, so nothing changes below 167
// deg) is left mid-run.
TEST(TableRange, ForebodyAlphaBeyondTheGridWarnsOnceWithTheAngleAndTime) {
    Case c = sample_case();
    auto& a = c.forebody.aero;
    const double end = 167 * std::numbers::pi / 180;
    for (Table2D* t : {&a.axial, &a.normal, &a.moment, &a.damping_moment}) {
        const std::size_t na = t->alpha.size();
        ASSERT_NEAR(t->alpha[na - 1], std::numbers::pi, 1e-12);
        const double f = (end - t->alpha[na - 2]) / (t->alpha[na - 1] - t->alpha[na - 2]);
        for (std::size_t i = 0; i < t->mach.size(); ++i) {
            double* row = &t->values[i * na];
            row[na - 1] = row[na - 2] + f * (row[na - 1] - row[na - 2]);
        }
        t->alpha[na - 1] = end;
    }
    ASSERT_TRUE(validate_case(c).empty());
    const Model m = build_model(c, ModelOptions::listing_1973());
    const double deg = m.k.degrees_per_radian;
    const Watched w = run_watching(m, [&](double, const State&, const Evaluation& e) {
        return std::abs(e.forebody.alpha) * deg > 167;
    });
    ASSERT_TRUE(w.first);
    EXPECT_GT(*w.first, 0.3);  // mid-run, not at the start
    const Diagnostic& d = single_warning(w.result, "table-range-forebody-alpha");
    EXPECT_LE(d.time, *w.first + 1e-9);
    EXPECT_GE(d.time, *w.first - step_at(c, *w.first) - 1e-9);
    expect_table_message(d, "forebody |alpha| outside AALP", "ALPHA = ");
    const auto alpha = number_after(d.message, "ALPHA = ");
    ASSERT_TRUE(alpha);
    EXPECT_GT(*alpha, 167);
    EXPECT_LT(*alpha, 167.1);  // just past the grid's end when first seen
    EXPECT_NE(d.message.find(" deg)"), std::string::npos) << d.message;
}

// The forebody's Mach number rises from 0.593 to 0.5995 near T = 0.65 s
// (then falls to 0.26): a Mach grid 0, 0.595 is left shortly after the start.
TEST(TableRange, ForebodyMachBeyondTheGridWarnsOnceWithTheMachNumberAndTime) {
    Case c = sample_case();
    auto& a = c.forebody.aero;
    for (Table2D* t : {&a.axial, &a.normal, &a.moment, &a.damping_moment}) {
        ASSERT_EQ(t->mach.size(), 2u);
        t->mach.back() = 0.595;
    }
    ASSERT_TRUE(validate_case(c).empty());
    const Model m = build_model(c, ModelOptions::manual());
    const Watched w = run_watching(
        m, [&](double, const State&, const Evaluation& e) { return e.forebody.mach > 0.595; });
    ASSERT_TRUE(w.first);
    EXPECT_GT(*w.first, 0);
    const Diagnostic& d = single_warning(w.result, "table-range-forebody-mach");
    EXPECT_LE(d.time, *w.first + 1e-9);
    EXPECT_GE(d.time, *w.first - step_at(c, *w.first) - 1e-9);
    expect_table_message(d, "forebody Mach number outside AAM", "AM = ");
    const auto mach = number_after(d.message, "AM = ");
    ASSERT_TRUE(mach);
    EXPECT_GT(*mach, 0.595);
    EXPECT_LT(*mach, 0.596);
}

// The inflation schedule cut after TTI = 10 s (its first three points) while
// the run goes on to TTT = 14 s.
TEST(TableRange, TimeBeyondTheInflationTableWarnsOnceWithTheTime) {
    Case c = sample_case();
    auto& inf = c.decelerator.inflation;
    ASSERT_GE(inf.time.size(), 3u);
    ASSERT_DOUBLE_EQ(inf.time[2], 10);
    for (auto* v : {&inf.time, &inf.area, &inf.added_mass, &inf.pitch_inertia}) v->resize(3);
    ASSERT_GT(c.run.end_time, 10);
    ASSERT_TRUE(validate_case(c).empty());
    const Model m = build_model(c, ModelOptions::listing_1973());
    const Watched w =
        run_watching(m, [&](double t, const State&, const Evaluation&) { return t > 10; });
    ASSERT_TRUE(w.first);
    const Diagnostic& d = single_warning(w.result, "table-range-inflation-time");
    EXPECT_GT(d.time, 10);
    EXPECT_LE(d.time, *w.first + 1e-9);
    EXPECT_GE(d.time, *w.first - step_at(c, *w.first) - 1e-9);
    expect_table_message(d, "time outside the inflation table TTI", "(T = ");
    const auto t = number_after(d.message, "(T = ");
    ASSERT_TRUE(t);
    EXPECT_NEAR(*t, d.time, 1e-5 * d.time);
    EXPECT_NE(d.message.find(" s)"), std::string::npos) << d.message;
    // The warning is in the listing, after the block it follows.
    EXPECT_NE(listing_of(m, w.result).find("  WARNING: time outside the inflation table TTI"),
              std::string::npos);
}

// ---- The command ------------------------------------------------------------

// cli_test.cpp checks exit 3, FILE.partial for the CSV and the FATAL line on
// standard output; here the listing written to a file.
TEST(FaultsCli, StoppingFaultLeavesTheListingAsPartialWithItsFatalLine) {
    const fs::path dir =
        fs::temp_directory_path() / ("paraload-faults-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string listing = (dir / "s.lst").string();
    const std::string err = (dir / "stderr.txt").string();
    const std::string cmd = std::string(PARALOAD_EXECUTABLE) + " run " + kData +
                            "sample_dt_0.5.deck --listing " + listing + " >" +
                            (dir / "stdout.txt").string() + " 2>" + err;
    const int raw = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(raw));
    EXPECT_EQ(WEXITSTATUS(raw), 3);
    EXPECT_FALSE(fs::exists(listing));
    ASSERT_TRUE(fs::exists(listing + ".partial"));
    std::ifstream in(listing + ".partial");
    std::string line, fatal;
    while (std::getline(in, line))
        if (line.rfind("  FATAL: ", 0) == 0) fatal = line;
    EXPECT_EQ(fatal.rfind("  FATAL: numerical failure at T = ", 0), 0u) << fatal;
    EXPECT_NE(fatal.find("The run stops here"), std::string::npos) << fatal;
    std::ifstream e(err);
    std::stringstream ss;
    ss << e.rdbuf();
    EXPECT_NE(ss.str().find("incomplete output left in " + listing + ".partial"), std::string::npos)
        << ss.str();
    // The same message on standard error as in the listing.
    EXPECT_NE(ss.str().find(fatal.substr(9)), std::string::npos) << ss.str();
    fs::remove_all(dir);
}

}  // namespace
}  // namespace paraload
