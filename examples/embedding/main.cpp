// Runs the first case of a case file with paraload as a library and prints
// its peak riser tension, as `paraload run --summary` reports it.
#include <cstdio>
#include <exception>

#include "paraload/io/case/case_file.hpp"
#include "paraload/run/run_summary.hpp"

int main(int argc, char** argv) try {
    if (argc != 2) return std::fprintf(stderr, "usage: %s CASE.toml\n", argv[0]), 2;
    const paraload::CaseRun run = paraload::read_case_file(argv[1]).runs.front();
    const paraload::Model model = paraload::build_model(run.input, run.options);
    paraload::IntegratorSettings integrator = paraload::default_integrator(model.options);
    if (run.integration.method) integrator.method = *run.integration.method;
    paraload::SummaryRecorder recorder(model);
    const paraload::StepObserver observer = recorder.observer();
    const paraload::RunResult result = paraload::run_case(model, 1, integrator, &observer);
    const paraload::RunSummary summary = recorder.finish(result, 0);
    std::printf("peak riser tension %.17g N at %.17g s\n", summary.tension.magnitude,
                summary.tension.time);
} catch (const std::exception& e) {
    return std::fprintf(stderr, "%s\n", e.what()), 1;
}
