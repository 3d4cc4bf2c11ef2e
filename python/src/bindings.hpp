// The parts of the `paraload._paraload` extension module, each adding its
// functions and classes to the module (python/paraload/__init__.py wraps them).
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "paraload/run/run_request.hpp"

namespace paraload::python {

// A case as Python holds it: one run of a deck or case file, with the name
// of the file it came from (for the summary and messages).
struct PyCase {
    CaseRun run;
    std::string file;
};

void bind_errors(pybind11::module_& m);
void bind_case(pybind11::module_& m);
void bind_run(pybind11::module_& m);
void bind_plot(pybind11::module_& m);
void bind_study(pybind11::module_& m);

}  // namespace paraload::python
