// The right-hand side under callgrind, and the bridle passes it takes over a
// run (docs/numerics.md, "Speed").
//
//   valgrind --tool=callgrind --instr-atstart=no build-speed/bench/rhs_profile loaded 20000
//       instructions of 20000 evaluations at the benchmark's state (start: T = 0,
//       loaded: T = 2.1 s), and nothing else: collection runs only around them
//   build-speed/bench/rhs_profile passes
//       the converged bridle's passes (the map's evaluations) at every step of
//       the sample (14 s) and of the full descent, dopri5 at its defaults,
//       under the manual's equations, and how often the last pass was the
//       first-order update (IterationPolicy::extrapolate_last_pass)
#include <valgrind/callgrind.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "paraload/dynamics/initial_state.hpp"
#include "paraload/dynamics/model.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/run/run_control.hpp"

namespace {

using namespace paraload;

Case sample() {
    return read_deck_file(PARALOAD_SAMPLE_DECK).runs.at(0);
}

// As paraload_bench: the sample's state at T = 2.1 s, near the peak.
State state_at(const Model& m, double t) {
    if (t == 0.) return initial_state(m);
    State at{};
    StepObserver observer;
    observer.on_step = [&](double ts, const State& s, const Evaluation&) {
        if (std::abs(ts - t) < 1e-9) at = s;
    };
    Case c = m.input;
    c.run.end_time = t + 0.1;
    run_case(build_model(c, m.options), 1, &observer);
    return at;
}

int profile(bool loaded, long n) {
    const Model m = build_model(sample(), ModelOptions::manual());
    const double t = loaded ? 2.1 : 0.;
    const State s = state_at(m, t);
    Evaluation e{};
    CALLGRIND_START_INSTRUMENTATION;
    for (long i = 0; i < n; ++i) evaluate(m, t, s, ReactionControlState{}, e);
    CALLGRIND_STOP_INSTRUMENTATION;
    std::printf("%ld evaluations at T = %g s: %d bridle passes, tension %.6f N\n", n, t,
                e.tether.passes, e.tether.tension);
    return 0;
}

void pass_histogram(const char* name, const Case& c) {
    const Model m = build_model(c, ModelOptions::manual());
    std::map<int, long> count;
    long total = 0, evaluations = 0, first_order = 0;
    StepObserver observer;
    observer.on_step = [&](double t, const State& s, const Evaluation&) {
        Evaluation e{};
        evaluate(m, t, s, ReactionControlState{}, e);
        ++count[e.tether.passes];
        total += e.tether.passes;
        first_order += e.tether.last_pass_first_order ? 1 : 0;
        ++evaluations;
    };
    run_case(m, 1, default_integrator(m.options), &observer);
    std::printf("%s: %ld states, %.2f passes on average;", name, evaluations,
                static_cast<double>(total) / static_cast<double>(evaluations));
    for (const auto& [passes, n] : count) std::printf(" %d: %ld", passes, n);
    std::printf("; the last pass by its first-order update at %ld\n", first_order);
}

}  // namespace

int main(int argc, char** argv) {
    const std::string what = argc > 1 ? argv[1] : "passes";
    if (what == "start" || what == "loaded")
        return profile(what == "loaded", argc > 2 ? std::atol(argv[2]) : 20000);
    Case descent = sample();
    descent.run.end_time = 400.;
    descent.run.end_altitude = 0.;
    pass_histogram("sample 14 s", sample());
    pass_histogram("full descent", descent);
    return 0;
}
