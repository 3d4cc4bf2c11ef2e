// Built as a loadable module (what a Python extension is) from the static
// libraries: the link fails if any object it pulls in is not
// position-independent. It reads, builds and runs a case, so the objects of
// every layer are pulled in.
#include <string>

#include "paraload/io/case/case_file.hpp"
#include "paraload/run/run_summary.hpp"

extern "C" double paraload_probe_peak_tension(const char* case_file) {
    const paraload::CaseRun run = paraload::read_case_file(std::string(case_file)).runs.front();
    const paraload::Model model = paraload::build_model(run.input, run.options);
    paraload::SummaryRecorder recorder(model);
    const paraload::StepObserver observer = recorder.observer();
    const paraload::RunResult result =
        paraload::run_case(model, 1, paraload::default_integrator(model.options), &observer);
    return recorder.finish(result, 0).tension.magnitude;
}
