// Benchmarks: one right-hand-side evaluation, a whole sample run (14 s) and
// a full descent to the ground, fixed-step and adaptive (docs/numerics.md,
// "Speed"). Each run reports its evaluations, steps and the wall time per
// evaluation as counters.
//
//   build-speed/bench/paraload_bench --benchmark_repetitions=7
//       --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "paraload/dynamics/initial_state.hpp"
#include "paraload/dynamics/model.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/run/run_control.hpp"

namespace {

using namespace paraload;

const Case& sample() {
    static const Case c = read_deck_file(PARALOAD_SAMPLE_DECK).runs.at(0);
    return c;
}

Case descent(bool printed) {
    Case c = sample();
    c.run.end_time = 400.;
    c.run.end_altitude = 0.;
    if (!printed) c.run.print_every1 = c.run.print_every2 = 1 << 30;
    return c;
}

// The state at T = 2.1 s of the sample, near the peak tension (riser taut,
// bridle stretched): the right-hand side's typical work.
State loaded_state(const Model& m) {
    State at{};
    StepObserver observer;
    observer.on_step = [&](double t, const State& s, const Evaluation&) {
        if (std::abs(t - 2.1) < 1e-9) at = s;
    };
    Case c = m.input;
    c.run.end_time = 2.2;
    run_case(build_model(c, m.options), 1, &observer);
    return at;
}

void BM_RhsManual(benchmark::State& state, bool loaded) {
    const Model m = build_model(sample(), ModelOptions::manual());
    const State s = loaded ? loaded_state(m) : initial_state(m);
    const double t = loaded ? 2.1 : 0.;
    Evaluation e{};
    for (auto _ : state) {
        evaluate(m, t, s, ReactionControlState{}, e);
        benchmark::DoNotOptimize(e.acceleration);
    }
    state.counters["bridle_passes"] = e.tether.passes;
    state.counters["first_order_last_pass"] = e.tether.last_pass_first_order ? 1 : 0;
}
BENCHMARK_CAPTURE(BM_RhsManual, start, false);
BENCHMARK_CAPTURE(BM_RhsManual, loaded, true);

void BM_RhsListing(benchmark::State& state) {
    const Model m = build_model(sample(), ModelOptions::listing_1973());
    State s = loaded_state(m);
    CallMemory memory = initial_call_memory(m);
    Evaluation e{};
    for (auto _ : state) {
        evaluate_listing_call(m, 2.1, s, memory, e);
        benchmark::DoNotOptimize(e.acceleration);
    }
}
BENCHMARK(BM_RhsListing);

void BM_Run(benchmark::State& state, const Case& c, ModelOptions options,
            IntegratorSettings settings) {
    const Model m = build_model(c, options);
    RunResult r;
    for (auto _ : state) {
        r = run_case(m, 1, settings);
        benchmark::DoNotOptimize(r.peak_tension);
    }
    state.counters["evaluations"] = static_cast<double>(r.rhs_evaluations);
    state.counters["steps"] = static_cast<double>(r.steps);
    state.counters["rejected"] = static_cast<double>(r.stats.rejected_steps);
    // From the last run's own clock: the wall time per evaluation [us]
    // (every cost of the run divided by its evaluations).
    state.counters["us_per_eval"] =
        1e6 * r.stats.wall_time / static_cast<double>(std::max(1L, r.rhs_evaluations));
}

const IntegratorSettings kDopri5 = default_integrator(ModelOptions::manual());

BENCHMARK_CAPTURE(BM_Run, sample_1973_rk4, sample(), ModelOptions::listing_1973(),
                  IntegratorSettings::rk4())
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Run, sample_manual_rk4, sample(), ModelOptions::manual(),
                  IntegratorSettings::rk4())
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Run, sample_manual_dopri5, sample(), ModelOptions::manual(), kDopri5)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Run, descent_manual_rk4, descent(true), ModelOptions::manual(),
                  IntegratorSettings::rk4())
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Run, descent_manual_dopri5, descent(true), ModelOptions::manual(), kDopri5)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Run, descent_unprinted_rk4, descent(false), ModelOptions::manual(),
                  IntegratorSettings::rk4())
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Run, descent_unprinted_dopri5, descent(false), ModelOptions::manual(), kDopri5)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
