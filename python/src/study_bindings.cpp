// paraload._StudySetup and the study functions behind paraload.disperse
// (python/paraload/_study.py): a study set up as `paraload disperse` sets it
// up (study/study_setup.hpp), run on threads into its database, or its cases
// run in batches elsewhere (a Dask worker) as rows that the caller stores.
// Its report and a case rerun as the commands make them. The GIL is
// released while cases run.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "paraload/io/read_input_file.hpp"
#include "paraload/study/report_writers.hpp"
#include "paraload/study/rerun_case.hpp"
#include "paraload/study/study_report.hpp"
#include "paraload/study/study_setup.hpp"

namespace py = pybind11;

namespace paraload::python {
namespace {

using study::CaseRow;

// A row as Python pickles it between processes: (case_index, status,
// message, inputs, outputs); floats keep every bit.
using RowTuple =
    std::tuple<std::uint64_t, std::string, std::string, std::vector<double>, std::vector<double>>;

RowTuple to_tuple(const CaseRow& r) {
    return {r.case_index, std::string(study::status_name(r.status)), r.message, r.inputs,
            r.outputs};
}

CaseRow from_tuple(const RowTuple& t, const study::StudyInfo& info) {
    CaseRow r;
    r.case_index = std::get<0>(t);
    const auto status = study::status_from_name(std::get<1>(t));
    if (!status) throw py::value_error("a study row with status " + std::get<1>(t));
    r.status = *status;
    r.message = std::get<2>(t);
    r.inputs = std::get<3>(t);
    r.outputs = std::get<4>(t);
    if (r.inputs.size() != info.inputs.size() || r.outputs.size() != info.outputs.size() ||
        r.case_index >= info.case_count)
        throw py::value_error("a study row that is not of this study (case " +
                              std::to_string(r.case_index) + ")");
    return r;
}

py::dict info_dict(const study::StudyInfo& info) {
    py::dict d;
    d["case_text"] = py::bytes(info.case_text);
    d["options"] = info.options;
    d["version"] = info.version;
    d["seed"] = info.seed;
    d["case_count"] = info.case_count;
    d["sampling"] = info.sampling;
    d["inputs"] = info.inputs;
    d["outputs"] = info.outputs;
    d["shard"] = info.shard;
    return d;
}

study::StudySetup set_up(const std::string& text, const std::string& file, std::uint64_t cases,
                         std::optional<std::uint64_t> seed, const std::string& sampling) {
    if (cases == 0) throw py::value_error("n: expected a positive number of cases, found 0");
    return study::set_up_study(text, file, {cases, seed, sampling, 0, 0});
}

py::dict progress_dict(const study::StudyProgress& p, std::uint64_t rows) {
    py::dict d;
    d["done"] = p.done;
    d["failed"] = p.failed;
    d["rows"] = rows;
    return d;
}

}  // namespace

void bind_study(py::module_& m) {
    static py::exception<study::StudyStoreError> study_error(m, "StudyError", PyExc_RuntimeError);
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const study::StudyStoreError& e) {
            PyErr_SetString(study_error.ptr(), e.what());
        } catch (const study::RerunError& e) {
            PyErr_SetString(study_error.ptr(), e.what());
        } catch (const study::ReportWriteError& e) {
            PyErr_SetString(study_error.ptr(), e.what());
        }
    });

    m.def(
        "_read_case_file",
        [](const std::string& path) {
            std::string why;
            const auto text = read_input_file(path, why);
            if (!text) throw py::value_error(path + ": " + why);
            return py::bytes(*text);
        },
        "The case file's bytes, read as `paraload disperse` reads them.");

    py::class_<study::StudySetup>(m, "_StudySetup")
        .def(py::init(&set_up), py::arg("text"), py::arg("file"), py::arg("cases"),
             py::arg("seed") = std::nullopt, py::arg("sampling") = "")
        .def_property_readonly("info", [](const study::StudySetup& s) { return info_dict(s.info); })
        .def(
            "run",
            [](const study::StudySetup& s, const std::string& db, unsigned threads) {
                study::StudyProgress p;
                std::uint64_t rows = 0;
                {
                    py::gil_scoped_release release;
                    study::StudyStore store(db, s.info);
                    study::StudyRunOptions options;
                    options.threads = threads;
                    p = study::run_set_up_study(store, s, options);
                    rows = store.row_count();
                }
                return progress_dict(p, rows);
            },
            py::arg("db"), py::arg("threads") = 1,
            "Runs the cases the database `db` is missing (creating it) on `threads` threads.")
        .def(
            "missing",
            [](const study::StudySetup& s, const std::string& db) {
                const study::StudyStore store(db, s.info);
                return store.missing(s.range.first, s.range.second);
            },
            py::arg("db"), "The case indices `db` has no row for (creating it), ascending.")
        .def(
            "rows",
            [](const study::StudySetup& s, const std::vector<std::uint64_t>& indices) {
                std::vector<CaseRow> rows;
                {
                    py::gil_scoped_release release;
                    const study::DispersionSampler sampler = study::study_sampler(s);
                    const study::StudyCaseRunner runner = study::study_case_runner(s);
                    const study::CaseRunner run =
                        [&](std::uint64_t, std::span<const double> draws) { return runner(draws); };
                    for (const std::uint64_t i : indices) {
                        if (i >= s.info.case_count)
                            throw std::out_of_range("case " + std::to_string(i) +
                                                    " is not in the study");
                        rows.push_back(study::run_case(i, sampler, run, s.info.outputs.size()));
                    }
                }
                std::vector<RowTuple> out;
                for (const CaseRow& r : rows) out.push_back(to_tuple(r));
                return out;
            },
            py::arg("indices"),
            "Runs the cases `indices` as the study's threads do; their rows as tuples.")
        .def(
            "store",
            [](const study::StudySetup& s, const std::string& db,
               const std::vector<RowTuple>& tuples) {
                std::vector<CaseRow> rows;
                for (const RowTuple& t : tuples) rows.push_back(from_tuple(t, s.info));
                py::gil_scoped_release release;
                study::StudyStore store(db, s.info);
                for (CaseRow& r : rows) store.add(std::move(r));
                store.commit();
                return store.row_count();
            },
            py::arg("db"), py::arg("rows"), "Writes rows() tuples into `db`; its row count.");

    m.def(
        "_study_info", [](const std::string& db) { return info_dict(study::read_study_info(db)); },
        py::arg("db"));

    m.def(
        "_report",
        [](const std::string& db, const std::string& dir) {
            std::vector<std::string> files;
            study::StudyReport report;
            {
                py::gil_scoped_release release;
                report = study::make_report(db);
                files = study::write_report(report, dir);
            }
            py::dict d;
            d["files"] = files;
            d["enough"] = report.requirement.enough;
            d["percentile"] = report.requirement.percentile;
            d["confidence"] = report.requirement.confidence;
            d["cases_needed"] = report.requirement.cases_needed;
            d["cases_available"] = report.requirement.cases_available;
            return d;
        },
        py::arg("db"), py::arg("dir"));

    m.def(
        "_rerun",
        [](const std::string& db, std::uint64_t index) {
            const study::StudyInfo info = study::read_study_info(db);
            if (index >= info.case_count)
                throw py::index_error("case: expected a case index of the study, 0 to " +
                                      std::to_string(info.case_count - 1) + ", found " +
                                      std::to_string(index));
            const auto row = study::read_case(db, index);
            if (!row)
                throw py::key_error(db + ": case " + std::to_string(index) +
                                    " has no row: the study has not run it yet");
            const study::RerunCase rerun = study::rerun_case(info, *row, db);
            return py::make_tuple(rerun.toml, rerun.draws_match_sampler);
        },
        py::arg("db"), py::arg("index"));
}

}  // namespace paraload::python
