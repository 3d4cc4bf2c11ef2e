// A full descent with the summary alone against its bare evaluations
// (docs/numerics.md, "Recorders"): the run's wall time per right-hand-side
// evaluation, summary-only (RunOutputs: no block kept, no PrintRecord), and
// the time of one evaluation at the same run's accepted states. The target
// (issue 13): the run within 10 % of its evaluations' time.
//
//   build-bench/bench/summary_only_bench --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <ctime>
#include <utility>
#include <vector>

#include "paraload/dynamics/model.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/run/recorder.hpp"
#include "paraload/run/run_control.hpp"
#include "paraload/run/run_summary.hpp"

namespace {

using namespace paraload;

Case descent() {
    Case c = read_deck_file(PARALOAD_SAMPLE_DECK).runs.at(0);
    c.run.end_time = 400.;
    c.run.end_altitude = 0.;
    return c;
}

IntegratorSettings settings_for(bool adaptive) {
    return adaptive ? default_integrator(ModelOptions::manual()) : IntegratorSettings::rk4();
}

void BM_DescentSummaryOnly(benchmark::State& state, bool adaptive) {
    const Model m = build_model(descent(), ModelOptions::manual());
    RunResult r;
    for (auto _ : state) {
        SummaryRecorder summary(m);
        RunOutputs outputs;
        outputs.recorders = {&summary};
        outputs.keep_blocks = false;
        r = run_case(m, 1, settings_for(adaptive), outputs);
        benchmark::DoNotOptimize(summary.finish(r, 0.).tension.magnitude);
    }
    state.counters["evaluations"] = static_cast<double>(r.rhs_evaluations);
    state.counters["ns_per_eval"] = benchmark::Counter(
        static_cast<double>(r.rhs_evaluations),
        benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK_CAPTURE(BM_DescentSummaryOnly, rk4, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DescentSummaryOnly, dopri5, true)->Unit(benchmark::kMillisecond);

// The same descent's accepted states, each evaluated once per iteration:
// what the run's evaluations cost without the run around them.
void BM_DescentBareEvaluations(benchmark::State& state, bool adaptive) {
    const Model m = build_model(descent(), ModelOptions::manual());
    std::vector<std::pair<double, State>> states;
    StepObserver observer{
        [&](double t, const State& s, const Evaluation&) { states.emplace_back(t, s); }};
    run_case(m, 1, settings_for(adaptive), &observer);
    Evaluation e{};
    for (auto _ : state) {
        for (const auto& [t, s] : states) {
            evaluate(m, t, s, ReactionControlState{}, e);
            benchmark::DoNotOptimize(e.acceleration);
        }
    }
    state.counters["evaluations"] = static_cast<double>(states.size());
    state.counters["ns_per_eval"] = benchmark::Counter(
        static_cast<double>(states.size()),
        benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK_CAPTURE(BM_DescentBareEvaluations, rk4, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DescentBareEvaluations, dopri5, true)->Unit(benchmark::kMillisecond);

// The two above, interleaved: each iteration times one summary-only run and
// then one pass of bare evaluations over its accepted states, so that the
// machine's drift between benchmarks (±20 % here between runs minutes
// apart) falls on both alike. `overhead` is the run's time per evaluation
// over the bare evaluation's, less one: the target is <= 0.10. Timed in the
// thread's CPU time, so that time the machine gives to others counts for
// neither.
double thread_cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void BM_DescentOverhead(benchmark::State& state, bool adaptive) {
    const Model m = build_model(descent(), ModelOptions::manual());
    std::vector<std::pair<double, State>> states;
    StepObserver observer{
        [&](double t, const State& s, const Evaluation&) { states.emplace_back(t, s); }};
    run_case(m, 1, settings_for(adaptive), &observer);
    double run_s = 0, bare_s = 0;
    long run_evaluations = 0;
    Evaluation e{};
    for (auto _ : state) {
        const double t0 = thread_cpu_seconds();
        SummaryRecorder summary(m);
        RunOutputs outputs;
        outputs.recorders = {&summary};
        outputs.keep_blocks = false;
        const RunResult r = run_case(m, 1, settings_for(adaptive), outputs);
        benchmark::DoNotOptimize(summary.finish(r, 0.).tension.magnitude);
        const double t1 = thread_cpu_seconds();
        for (const auto& [t, s] : states) {
            evaluate(m, t, s, ReactionControlState{}, e);
            benchmark::DoNotOptimize(e.acceleration);
        }
        const double t2 = thread_cpu_seconds();
        run_s += t1 - t0;
        bare_s += t2 - t1;
        run_evaluations = r.rhs_evaluations;
    }
    const double n = static_cast<double>(state.iterations());
    const double run_per_eval = run_s / n / static_cast<double>(run_evaluations);
    const double bare_per_eval = bare_s / n / static_cast<double>(states.size());
    state.counters["run_ns_per_eval"] = run_per_eval * 1e9;
    state.counters["bare_ns_per_eval"] = bare_per_eval * 1e9;
    state.counters["overhead"] = run_per_eval / bare_per_eval - 1;
}
BENCHMARK_CAPTURE(BM_DescentOverhead, rk4, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DescentOverhead, dopri5, true)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
