// The static libraries linked into a loadable module (tests/packaging/
// shared_object_probe.cpp, as a Python module would link them) load with
// dlopen and run a case to the same bits as the library linked in here.
#include <gtest/gtest.h>

#include <dlfcn.h>

#include <string>

#include "paraload/io/case/case_file.hpp"
#include "paraload/run/run_summary.hpp"

namespace paraload {
namespace {

TEST(SharedObject, ModuleRunsTheSampleToTheSameBits) {
#ifndef PARALOAD_SHARED_OBJECT_PROBE
    GTEST_SKIP() << "no shared_object_probe in sanitizer builds (tests/CMakeLists.txt)";
#else
    void* module = dlopen(PARALOAD_SHARED_OBJECT_PROBE, RTLD_NOW | RTLD_LOCAL);
    ASSERT_NE(module, nullptr) << dlerror();
    using PeakTension = double (*)(const char*);
    const auto peak_tension =
        reinterpret_cast<PeakTension>(dlsym(module, "paraload_probe_peak_tension"));
    ASSERT_NE(peak_tension, nullptr) << dlerror();

    const std::string file = std::string(PARALOAD_TEST_DATA) + "/../examples/sample.toml";
    const CaseRun run = read_case_file(file).runs.front();
    const Model model = build_model(run.input, run.options);
    SummaryRecorder recorder(model);
    const StepObserver observer = recorder.observer();
    const RunResult result = run_case(model, 1, default_integrator(model.options), &observer);
    const double here = recorder.finish(result, 0).tension.magnitude;

    EXPECT_GT(here, 0.);
    EXPECT_EQ(peak_tension(file.c_str()), here);
    dlclose(module);
#endif
}

}  // namespace
}  // namespace paraload
