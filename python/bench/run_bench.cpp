// The C++ side of the Python module's speed target (docs/python.md): the
// sample case run with the summary alone, as paraload.run() does it (plan,
// build the model, run with a SummaryRecorder, write the summary JSON), N
// times; prints the median wall time of one run. run_bench.py times
// paraload.run() on the same case.
//
//   build/python/run_bench examples/sample.deck [N]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <vector>

#include "paraload/dynamics/model.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/io/output/summary_json.hpp"
#include "paraload/run/plan.hpp"
#include "paraload/run/run_control.hpp"
#include "paraload/run/run_summary.hpp"

int main(int argc, char** argv) try {
    using namespace paraload;
    if (argc < 2) return std::fprintf(stderr, "usage: %s DECK [N]\n", argv[0]), 2;
    const int n = argc > 2 ? std::atoi(argv[2]) : 50;
    const CaseRun run{read_deck_file(argv[1]).runs.at(0), ModelOptions::listing_1973(), {}, {}};
    std::vector<double> times;
    double peak = 0;
    for (int i = 0; i < n; ++i) {
        const auto start = std::chrono::steady_clock::now();
        const RunPlan p = plan(run, {});
        const Model model = build_model(run.input, p.options);
        SummaryRecorder summary(model);
        RunOutputs outputs;
        outputs.recorders = {&summary};
        outputs.keep_blocks = false;
        const RunResult result = run_case(model, 1, p.integrator, outputs);
        std::ostringstream json;
        const RunSummary s = summary.finish(result, 0);
        write_summary_json(json, {s}, {argv[1], "1973", {}});
        peak = s.tension.magnitude;
        times.push_back(
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(times.begin(), times.end());
    std::printf("C++ run, summary only: median %.4f ms of %d (min %.4f ms); peak %.17g N\n",
                1e3 * times[times.size() / 2], n, 1e3 * times.front(), peak);
} catch (const std::exception& e) {
    return std::fprintf(stderr, "%s\n", e.what()), 1;
}
