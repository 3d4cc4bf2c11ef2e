// The extension module paraload._paraload: the library's cases, inputs and
// runs for Python. No equation is repeated here; every call goes to the
// C++ library.
#include "bindings.hpp"

PYBIND11_MODULE(_paraload, m) {
    m.doc() = "paraload's C++ library for Python (use the `paraload` package, not this module)";
    paraload::python::bind_errors(m);
    paraload::python::bind_case(m);
    paraload::python::bind_run(m);
    paraload::python::bind_plot(m);
    paraload::python::bind_study(m);
}
