// paraload._run: plans a case's run (run/plan.hpp, the command line's
// precedence), runs it with the recorders asked for and hands back the
// summary JSON, the series (the CSV's columns, run/time_series_recorder.hpp),
// the listing and any numerical failure (python/paraload/_result.py makes
// the Result). The GIL is released from the plan to the end of the run, so
// Python threads run cases in parallel: nothing in there touches a Python
// object.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "paraload/dynamics/model.hpp"
#include "paraload/io/output/csv_writer.hpp"
#include "paraload/io/output/listing_writer.hpp"
#include "paraload/io/output/summary_json.hpp"
#include "paraload/run/plan.hpp"
#include "paraload/run/run_control.hpp"
#include "paraload/run/run_summary.hpp"
#include "paraload/run/sequence.hpp"
#include "paraload/run/time_series_recorder.hpp"

namespace py = pybind11;

namespace paraload::python {
namespace {

struct RunArgs {
    RunOverrides overrides;
    std::string record = "summary";  // "summary", "print", "every_step", "times"
    std::vector<double> times;
    bool listing = false;
};

struct RunOut {
    std::string summary_json;
    std::optional<TimeSeriesRecorder> series;
    std::string listing;
    bool failed = false;
    std::string failure_message;
    double failure_time = 0;
    EndStateRecorder last;  // the last accepted state, for a failure's report
    bool opening = false;   // inflation by stages: `--plots` draws the opening figure
};

RunOut run_released(const PyCase& c, const RunArgs& a) {
    RunOut out;
    out.opening = c.run.input.decelerator.opening.has_value();
    const RunPlan p = plan(c.run, a.overrides);
    const Model model = build_model(c.run.input, p.options);
    SummaryRecorder summary(model);
    std::ostringstream listing;
    std::optional<ListingRecorder> pages;
    RunOutputs outputs;
    outputs.keep_blocks = false;
    outputs.recorders.push_back(&summary);
    outputs.recorders.push_back(&out.last);
    if (a.record == "print") out.series.emplace(TimeSeriesRecorder::every_row(model));
    if (a.record == "every_step") out.series.emplace(TimeSeriesRecorder::every_step(model));
    if (a.record == "times") out.series.emplace(TimeSeriesRecorder::at_times(model, a.times));
    if (out.series) outputs.recorders.push_back(&*out.series);
    if (a.listing) outputs.recorders.push_back(&pages.emplace(model, listing));
    const int run_number = c.run.input.origin.run_number;
    const auto start = std::chrono::steady_clock::now();
    const RunResult result = run_case(model, run_number, p.integrator, outputs);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::ostringstream json;
    write_summary_json(json, {summary.finish(result, wall)},
                       {c.file, std::string(equation_set_name(model.options.equations)), {}});
    out.summary_json = json.str();
    out.listing = listing.str();
    for (const Diagnostic& d : result.diagnostics) {
        if (d.severity != Diagnostic::Severity::fatal || out.failed) continue;
        out.failed = true;
        out.failure_message = d.message;
        out.failure_time = d.time;
    }
    return out;
}

py::dict body_dict(const BodyState& b) {
    py::dict d;
    d["x"] = b.x;
    d["z"] = b.z;
    d["pitch"] = b.pitch;
    d["x_rate"] = b.x_rate;
    d["z_rate"] = b.z_rate;
    d["pitch_rate"] = b.pitch_rate;
    return d;
}

py::dict to_python(const RunOut& r, bool listing) {
    py::dict d;
    d["summary_json"] = r.summary_json;
    py::dict series, units;
    // The CSV's columns, names and units as its header has them; only for
    // a run that recorded a series (record="summary" builds none).
    if (r.series) {
        for (std::size_t i = 0; i < kSeriesColumns; ++i) {
            const PrintColumn& col = kPrintColumnTable[i];
            const std::vector<double>& v = r.series->column(i);
            const py::str name(col.name.data(), col.name.size());
            series[name] = py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
            units[name] = csv_column_unit(col);
        }
    }
    d["series"] = series;
    d["units"] = units;
    d["listing"] = listing ? py::object(py::str(r.listing)) : py::none();
    d["opening"] = r.opening;
    if (r.failed) {
        py::dict f;
        f["message"] = r.failure_message;
        f["time"] = r.failure_time;
        py::dict state;
        state["time"] = r.last.time();
        state["forebody"] = body_dict(r.last.state().forebody);
        state["decelerator"] = body_dict(r.last.state().decelerator);
        f["state"] = r.last.seen() ? py::object(state) : py::none();
        d["failure"] = f;
    } else {
        d["failure"] = py::none();
    }
    return d;
}

std::optional<IntegrationMethod> method_of(const std::optional<std::string>& name) {
    if (!name) return std::nullopt;
    const auto m = parse_method(*name);
    if (!m)
        throw py::value_error("integrator: expected \"rk4\", \"dopri5\" or \"ros34pw2\", found \"" +
                              *name + "\"");
    return m;
}

}  // namespace

void bind_run(py::module_& m) {
    m.def(
        "_run",
        [](const PyCase& c, const std::optional<std::string>& equations,
           const std::optional<std::string>& integrator, std::optional<double> rtol,
           std::optional<double> atol, std::optional<double> max_step,
           const std::vector<std::pair<std::string, bool>>& switches, const std::string& record,
           const std::vector<double>& times, bool listing) {
            RunArgs a;
            if (equations) {
                if (*equations != "1973" && *equations != "manual")
                    throw py::value_error("equations: expected \"1973\" or \"manual\", found \"" +
                                          *equations + "\"");
                a.overrides.equations =
                    *equations == "1973" ? EquationSet::listing_1973 : EquationSet::manual;
            }
            a.overrides.method = method_of(integrator);
            a.overrides.rtol = rtol;
            a.overrides.atol = atol;
            a.overrides.max_step = max_step;
            a.overrides.switches = switches;
            if (record != "summary" && record != "print" && record != "every_step" &&
                record != "times")
                throw py::value_error(
                    "record: expected \"summary\", \"print\" or \"every_step\" "
                    "(or times=[...]), found \"" +
                    record + "\"");
            a.record = record;
            a.times = times;
            a.listing = listing;
            // A copy taken under the GIL: another thread may set an input of
            // `c` while this one runs without it.
            const PyCase own = c;
            const RunOut out = [&] {
                py::gil_scoped_release release;
                return run_released(own, a);
            }();
            return to_python(out, listing);
        },
        py::arg("case"), py::arg("equations"), py::arg("integrator"), py::arg("rtol"),
        py::arg("atol"), py::arg("max_step"), py::arg("switches"), py::arg("record"),
        py::arg("times"), py::arg("listing"));
}

}  // namespace paraload::python
