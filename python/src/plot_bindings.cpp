// paraload._plot_figures: the figures `paraload run --plots` draws
// (io/output/plots.hpp), so that Result.plot() draws the same panels with
// the same labels from the one definition (python/paraload/_plot.py).
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "paraload/io/output/plots.hpp"

namespace py = pybind11;

namespace paraload::python {

void bind_plot(py::module_& m) {
    m.def(
        "_plot_figures",
        [](bool with_opening) {
            py::list figures;
            for (const PlotFigure& f : plot_figures(with_opening)) {
                py::list panels;
                for (const PlotPanel& p : f.panels)
                    panels.append(py::make_tuple(p.column, p.label));
                py::dict d;
                d["name"] = f.name;
                d["subtitle"] = f.subtitle;
                d["panels"] = panels;
                d["mark_peak"] = f.mark_peak;
                d["height_share"] = f.height_share;
                figures.append(d);
            }
            return figures;
        },
        py::arg("with_opening"));
}

}  // namespace paraload::python
