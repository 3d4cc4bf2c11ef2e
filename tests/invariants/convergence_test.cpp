// Step-size convergence on the manual's sample deck (booster main-parachute
// deployment) under the manual's equations: the first 0.5 s, run with
// DT = 0.0025, 0.00125 and 0.000625 s.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "paraload/integrate/state_vector.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "test_cases.hpp"

namespace paraload::test {
namespace {

constexpr double kWindow = 0.5;  // [s]
constexpr std::array<double, 3> kSteps{0.0025, 0.00125, 0.000625};

struct SampleDeckRun {
    StateVector final_state{};
    double final_time = -1;
    double peak_tension = 0;  // max over the steps [N]
    double peak_time = -1;
    double min_stretch = 1e300;
    long not_two_legged = 0;
    unsigned out_of_range = 0;  // any table read outside its range
    std::size_t diagnostics = 0;
    EndReason end = EndReason::numerical_failure;
};

SampleDeckRun run_sample_deck(double step) {
    const Deck deck =
        read_deck_file(std::string(PARALOAD_TEST_DATA) + "/validation/data/sample.deck");
    Case c = deck.runs.at(0);
    c.run.step1 = c.run.step2 = step;
    c.run.end_time = kWindow;
    c.run.print_every1 = c.run.print_every2 = 1 << 30;
    const Model m = build_model(c, ModelOptions::manual());
    const Recording r = record_run(m, kWindow);
    SampleDeckRun out;
    out.end = r.result.end_reason;
    out.diagnostics = r.result.diagnostics.size();
    if (r.samples.empty()) return out;
    for (const Sample& s : r.samples) {
        const Evaluation& e = s.evaluation;
        if (e.tether.tension > out.peak_tension) {
            out.peak_tension = e.tether.tension;
            out.peak_time = s.t;
        }
        out.min_stretch = std::min(out.min_stretch, stretch(e));
        if (e.tether.configuration != BridleConfiguration::both_legs) ++out.not_two_legged;
        out.out_of_range |= e.out_of_range;
    }
    out.final_state = pack(r.samples.back().state);
    out.final_time = r.samples.back().t;
    return out;
}

const std::array<SampleDeckRun, 3>& runs() {
    static const std::array<SampleDeckRun, 3> r{
        run_sample_deck(kSteps[0]), run_sample_deck(kSteps[1]), run_sample_deck(kSteps[2])};
    return r;
}

using Block = std::array<double, 6>;

// One body's coordinates and rates from the packed state (the first six
// entries are positions, the last six rates): X, Z, THE, XD, ZD, THED for
// the forebody, the same with P for the decelerator.
Block body_block(const StateVector& v, bool decelerator) {
    const std::size_t o = decelerator ? 3 : 0;
    return {v[o], v[o + 1], v[o + 2], v[o + 6], v[o + 7], v[o + 8]};
}

// Largest component of a - b, each relative to |b| + 1 (m, m/s, rad,
// rad/s), so that Z = 6000 m weighs no more than its relative error and a
// rate near zero no more than its absolute one.
double difference(const Block& a, const Block& b) {
    double d = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        d = std::max(d, std::fabs(a[i] - b[i]) / (std::fabs(b[i]) + 1.));
    return d;
}

TEST(Convergence, SampleDeckRunIsSmooth) {
    for (std::size_t i = 0; i < kSteps.size(); ++i) {
        const SampleDeckRun& r = runs()[i];
        SCOPED_TRACE(testing::Message() << "DT = " << kSteps[i]);
        ASSERT_EQ(r.end, EndReason::end_time);
        EXPECT_NEAR(r.final_time, kWindow, 1e-12);
        // RK4's fourth order needs a smooth right-hand side: no slack riser,
        // no slack bridle leg, no table held at its end, no failed iteration.
        EXPECT_GT(r.min_stretch, 0.);
        EXPECT_EQ(r.not_two_legged, 0);
        EXPECT_EQ(r.out_of_range, 0u);
        EXPECT_EQ(r.diagnostics, 0u);
    }
}

TEST(Convergence, SampleDeckStateIsFourthOrder) {
    const auto& r = runs();
    for (bool decelerator : {false, true}) {
        const Block y0 = body_block(r[0].final_state, decelerator);
        const Block y1 = body_block(r[1].final_state, decelerator);
        const Block y2 = body_block(r[2].final_state, decelerator);
        const double d1 = difference(y0, y1), d2 = difference(y1, y2);
        const double order = std::log2(d1 / d2);
        std::printf(
            "[%s] state at 0.5 s: |y(DT)-y(DT/2)| = %.3e, |y(DT/2)-y(DT/4)| = %.3e, "
            "log2 ratio %.3f\n",
            decelerator ? "decelerator" : "forebody", d1, d2, order);
        // Richardson: y(h) - y(h/2) = C h^4 (1 - 2^-4) (1 + O(h)), so the
        // ratio of successive differences is 16, log2 = 4, up to the O(h)
        // remainder. Rounding and the bridle iteration's stopping tolerance
        // leave a floor <= 3e-14 (relative; seen at DT/8), 25x below d2 for the
        // forebody and 900x for the decelerator: they move log2 by < 0.06. The band
        // 3.5-4.5 then admits RK4 and rejects a third-order defect (a kink
        // or an impure right-hand side, log2 <= 3) with half an order to spare.
        EXPECT_GE(order, 3.5);
        EXPECT_LE(order, 4.5);
        // The differences are truncation error, not noise: d2 well above the floor.
        EXPECT_GT(d2, 1e-13);
        // And small: 0.5 s of the deployment at DT = 0.00125 s agrees with
        // DT = 0.000625 s to 1e-10 (relative) in every component.
        EXPECT_LT(d2, 1e-10);
    }
}

TEST(Convergence, SampleDeckPeakTensionConverges) {
    const auto& r = runs();
    const double d1 = std::fabs(r[0].peak_tension - r[1].peak_tension);
    const double d2 = std::fabs(r[1].peak_tension - r[2].peak_tension);
    std::printf(
        "peak riser tension %.6f, %.6f, %.6f N at t = %.6f, %.6f, %.6f s; "
        "differences %.3e, %.3e N (log2 ratio %.2f)\n",
        r[0].peak_tension, r[1].peak_tension, r[2].peak_tension, r[0].peak_time, r[1].peak_time,
        r[2].peak_time, d1, d2, std::log2(d1 / d2));
    ASSERT_GT(r[2].peak_tension, 1e5);  // the riser is loaded: ~5e5 N in the sample
    // A maximum picked from the steps converges only as h^2 when it lies
    // between steps; in this window the tension is still rising at 0.5 s,
    // so the peak is the final value, a function of the state, and follows
    // RK4. The bridle iteration stops once the tension changes by < 1e-10
    // relative (5e-5 N here), a third of d2, so log2(d1/d2) is trusted only
    // to ~0.4: ask for at least third order (d1/d2 >= 8).
    EXPECT_GE(d1, 8. * d2);
    // Converged: the two finest steps agree to 1e-9 of the peak (measured ~3e-10).
    EXPECT_LT(d2, 1e-9 * r[2].peak_tension);
    // All three runs put the peak at the same step time.
    EXPECT_NEAR(r[0].peak_time, r[2].peak_time, 1e-12);
    EXPECT_NEAR(r[1].peak_time, r[2].peak_time, 1e-12);
}

}  // namespace
}  // namespace paraload::test
