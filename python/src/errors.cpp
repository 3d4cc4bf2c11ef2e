// C++ errors as Python exceptions: an InputError (a reader's or set_input's
// refusal) becomes paraload.InputError with every problem's message in
// `problems`; a PlanError (std::invalid_argument) stays a ValueError.
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "bindings.hpp"
#include "paraload/io/case/case_file.hpp"

namespace py = pybind11;

namespace paraload::python {
namespace {

// The message of one problem; set_input()'s name no file, so no leading ':'.
std::string problem_text(const InputProblem& p, bool case_file) {
    if (case_file) return format_case_problem(p);
    std::string s = p.file;
    if (!p.location.empty()) s += (s.empty() ? "" : ":") + p.location;
    if (!p.field.empty()) s += (s.empty() ? "" : ":") + p.field;
    return s.empty() ? p.message : s + ": " + p.message;
}

void raise_input_error(const InputError& e, bool case_file) {
    py::list problems;
    std::string message;
    for (const InputProblem& p : e.problems()) {
        const std::string text = problem_text(p, case_file);
        message += (message.empty() ? "" : "\n") + text;
        problems.append(text);
    }
    // Defined in Python (paraload/_errors.py), so it subclasses ValueError
    // and carries `problems`; imported when first needed.
    const py::object type = py::module_::import("paraload._errors").attr("InputError");
    const py::object error = type(message, problems);
    PyErr_SetObject(type.ptr(), error.ptr());
}

}  // namespace

void bind_errors(py::module_&) {
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const CaseFileError& e) {
            raise_input_error(e, true);
        } catch (const InputError& e) {
            raise_input_error(e, false);
        }
    });
}

}  // namespace paraload::python
