// Benchmarks of the Rosenbrock-W integrator (ros34pw2) against dopri5 and
// RK4 on the sample (14 s, the deck's printed rows) and the full descent to
// the ground (unprinted, as in the convergence study), at the tolerances of
// docs/numerics.md, "The evaluation target". Each run reports its
// evaluations (and the Jacobian's), steps, rejected steps, the wall time per
// evaluation, and its errors in the peak tension and the ground contact
// against dopri5 at 1e-10 (which agrees with RK4 at DT = 0.0005 s to 1e-12).
//
// Names: 1em4 is a tolerance of 1e-4, dt0025 a step of 0.025 s.
//
//   build-ros/bench/rosenbrock_bench --benchmark_repetitions=7
//       --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "paraload/dynamics/model.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/run/run_control.hpp"

namespace {

using namespace paraload;

Case sample(double step = 0.) {
    Case c = read_deck_file(PARALOAD_SAMPLE_DECK).runs.at(0);
    if (step > 0.) c.run.step1 = c.run.step2 = step;
    return c;
}

Case descent(double step = 0.) {
    Case c = sample(step);
    c.run.end_time = 400.;
    c.run.end_altitude = 0.;
    c.run.print_every1 = c.run.print_every2 = 1 << 30;  // integration work only
    return c;
}

// The converged run of a case (by name), for the error counters.
const RunResult& reference(const std::string& name, const Case& c) {
    static std::map<std::string, RunResult> cache;
    auto it = cache.find(name);
    if (it == cache.end())
        it = cache
                 .emplace(name, run_case(build_model(c, ModelOptions::manual()), 1,
                                         IntegratorSettings::dopri5(1e-10, 1e-10)))
                 .first;
    return it->second;
}

void BM_Run(benchmark::State& state, const std::string& name, const Case& c,
            IntegratorSettings settings) {
    const Model m = build_model(c, ModelOptions::manual());
    const RunResult& ref = reference(name, name == "sample" ? sample() : descent());
    RunResult r;
    for (auto _ : state) {
        r = run_case(m, 1, settings);
        benchmark::DoNotOptimize(r.peak_tension);
    }
    state.counters["evaluations"] = static_cast<double>(r.rhs_evaluations);
    state.counters["jacobian_evals"] = static_cast<double>(r.stats.jacobian_evaluations);
    state.counters["steps"] = static_cast<double>(r.steps);
    state.counters["rejected"] = static_cast<double>(r.stats.rejected_steps);
    state.counters["us_per_eval"] =
        1e6 * r.stats.wall_time / static_cast<double>(std::max(1L, r.rhs_evaluations));
    state.counters["peak_err"] = std::fabs(r.peak_tension / ref.peak_tension - 1.);
    if (r.end_reason == EndReason::end_altitude)
        state.counters["ground_err"] =
            std::fabs(r.blocks.back().time / ref.blocks.back().time - 1.);
}

IntegratorSettings ros(double tol) {
    return IntegratorSettings::ros34pw2(tol, tol);
}
IntegratorSettings dp5(double tol) {
    return IntegratorSettings::dopri5(tol, tol);
}

// The sample, 14 s, with the deck's printed rows (a block every 0.05 s).
BENCHMARK_CAPTURE(BM_Run, sample_ros34pw2_1em3, "sample", sample(), ros(1e-3))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Run, sample_ros34pw2_1em4, "sample", sample(), ros(1e-4))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Run, sample_ros34pw2_1em6, "sample", sample(), ros(1e-6))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Run, sample_dopri5_1em3, "sample", sample(), dp5(1e-3))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Run, sample_dopri5_1em6, "sample", sample(), dp5(1e-6))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Run, sample_rk4_dt0025, "sample", sample(), IntegratorSettings::rk4())
    ->Unit(benchmark::kMillisecond);

// The full descent, unprinted.
BENCHMARK_CAPTURE(BM_Run, descent_ros34pw2_1em3, "descent", descent(), ros(1e-3))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Run, descent_ros34pw2_1em4, "descent", descent(), ros(1e-4))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Run, descent_ros34pw2_1em6, "descent", descent(), ros(1e-6))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Run, descent_dopri5_1em3, "descent", descent(), dp5(1e-3))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Run, descent_dopri5_1em6, "descent", descent(), dp5(1e-6))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Run, descent_rk4_dt0025, "descent", descent(), IntegratorSettings::rk4())
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Run, descent_rk4_dt009, "descent", descent(0.09), IntegratorSettings::rk4())
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
