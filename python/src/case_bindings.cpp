// paraload.Case and the functions that make one: load(), Case.from_toml(),
// Case.from_deck(); its inputs by schema path (input/access.hpp, with the
// case file's checks and messages) and the schema itself.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "paraload/input/access.hpp"
#include "paraload/input/schema.hpp"
#include "paraload/input/units.hpp"
#include "paraload/io/case/case_file.hpp"
#include "paraload/io/case/case_writer.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/io/read_input_file.hpp"

namespace py = pybind11;

namespace paraload::python {
namespace {

// Every run of a deck runs the 1973 equations, as `paraload run` does.
std::vector<PyCase> cases_of(const Deck& deck) {
    std::vector<PyCase> cases;
    for (const Case& c : deck.runs)
        cases.push_back({{c, ModelOptions::listing_1973(), {}, {}}, deck.file});
    return cases;
}

std::vector<PyCase> cases_of(const CaseFile& f) {
    // A sequence's later phases start where the one before ended: only the
    // command chains them (run/sequence.hpp).
    if (!f.sequence.empty())
        throw InputError({{f.file,
                           {},
                           "sequence",
                           "expected a case file of independent runs, found a sequence of "
                           "phases (run it with `paraload run`; its phases' cases load one "
                           "by one from files of their own)"}});
    std::vector<PyCase> cases;
    for (const CaseRun& r : f.runs) cases.push_back({r, f.file});
    return cases;
}

bool has_extension(const std::string& path, const char* ext) {
    std::string e = std::filesystem::path(path).extension().string();
    std::transform(e.begin(), e.end(), e.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return e == ext;
}

// As `paraload run` reads its input: .toml and .deck by extension, any other
// name by its content.
std::vector<PyCase> load_all(const std::string& path) {
    if (has_extension(path, ".toml")) return cases_of(read_case_file(path));
    if (has_extension(path, ".deck")) return cases_of(read_deck_file(path));
    std::string why;
    const auto text = read_input_file(path, why);
    if (!text) return cases_of(read_deck_file(path));  // throws, saying why
    if (looks_like_toml(*text)) return cases_of(parse_case_toml(*text, path));
    return cases_of(parse_deck(*text, path));
}

PyCase pick(std::vector<PyCase> cases, int run, const std::string& name) {
    if (run < 1 || run > static_cast<int>(cases.size()))
        throw py::index_error(name + " has " + std::to_string(cases.size()) + " run" +
                              (cases.size() == 1 ? "" : "s") + "; run " + std::to_string(run) +
                              " asked for (runs count from 1)");
    return std::move(cases[static_cast<std::size_t>(run - 1)]);
}

const InputRow& row_at(const std::string& path) {
    const InputRow* row = find_input(path);
    if (row == nullptr)
        throw py::key_error("no input " + path +
                            " (paraload.schema() lists every input by its path)");
    return *row;
}

py::array_t<double> array_of(const std::vector<double>& v) {
    return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

py::object get(const PyCase& c, const std::string& path) {
    const InputRow& row = row_at(path);
    const InputValue v = get_input(c.run.input, path);
    if (const auto* d = std::get_if<double>(&v)) {
        if (row.kind == InputKind::integer) return py::int_(static_cast<long>(*d));
        return py::float_(*d);
    }
    if (const auto* s = std::get_if<std::string>(&v)) return py::str(*s);
    if (const auto* col = std::get_if<std::vector<double>>(&v)) return array_of(*col);
    const auto& rows = std::get<InputGrid>(v);
    const std::size_t n = rows.size(), m = rows.empty() ? 0 : rows.front().size();
    py::array_t<double> a({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(m)});
    auto out = a.mutable_unchecked<2>();
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < m; ++j)
            out(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(j)) = rows[i][j];
    return a;
}

// A text with its unit, a number in SI, a sequence for a column, a sequence
// of sequences (or a 2-D array) for a coefficient table.
void set(PyCase& c, const std::string& path, const py::handle& value) {
    const InputRow& row = row_at(path);
    if (py::isinstance<py::str>(value))
        return set_input(c.run.input, path, value.cast<std::string>());
    if (py::isinstance<py::bool_>(value))
        throw py::type_error(path + ": expected a number in SI or a text with its unit, found " +
                             "a bool");
    if (row.kind == InputKind::column || row.kind == InputKind::grid) {
        const auto a =
            py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
        if (!a) throw py::type_error(path + ": expected a sequence of numbers in SI");
        if (row.kind == InputKind::column && a.ndim() == 1)
            return set_input(c.run.input, path, std::vector<double>(a.data(), a.data() + a.size()));
        if (row.kind == InputKind::grid && a.ndim() == 2) {
            InputGrid rows;
            const auto r = a.unchecked<2>();
            for (py::ssize_t i = 0; i < r.shape(0); ++i) {
                rows.emplace_back();
                for (py::ssize_t j = 0; j < r.shape(1); ++j) rows.back().push_back(r(i, j));
            }
            return set_input(c.run.input, path, rows);
        }
        throw py::type_error(path + (row.kind == InputKind::column
                                         ? ": expected a 1-D sequence of numbers in SI"
                                         : ": expected a 2-D table, one row per Mach number"));
    }
    if (!PyNumber_Check(value.ptr()))
        throw py::type_error(path + ": expected a number in SI or a text with its unit, found " +
                             py::str(py::type::of(value).attr("__name__")).cast<std::string>());
    set_input(c.run.input, path, value.cast<double>());
}

std::string unit_of(const std::string& path) {
    const InputRow& row = row_at(path);
    return std::string(si_unit(row.dimension));
}

py::list schema_rows() {
    py::list rows;
    for (const InputRow& r : input_schema()) {
        py::dict d;
        d["path"] = std::string(r.path);
        d["kind"] = std::string(kind_name(r.kind));
        d["dimension"] = std::string(dimension_name(r.dimension));
        d["unit"] = std::string(si_unit(r.dimension));
        d["fortran"] = std::string(r.fortran);
        d["default"] = std::string(r.default_value);
        d["required"] = r.required();
        d["range"] = range_text(r);
        d["doc"] = std::string(r.doc);
        // A row of the opening's tables: its path has a placeholder
        // (`stages[k]`); a case's input names the entry from 1.
        d["table"] = r.table ? py::object(py::str(std::string(r.table->path))) : py::none();
        rows.append(d);
    }
    return rows;
}

}  // namespace

void bind_case(py::module_& m) {
    py::class_<PyCase>(m, "Case",
                       "One run of a deck or case file: its inputs (SI), equations and "
                       "integration settings.")
        .def_static(
            "from_toml",
            [](const std::string& text, const std::string& name, int run) {
                return pick(cases_of(parse_case_toml(text, name)), run, name);
            },
            py::arg("text"), py::arg("name") = "<string>", py::arg("run") = 1,
            "The case of a case file's text (its run `run`, from 1).")
        .def_static(
            "from_deck",
            [](const std::string& text, const std::string& name, int run) {
                return pick(cases_of(parse_deck(text, name)), run, name);
            },
            py::arg("text"), py::arg("name") = "<string>", py::arg("run") = 1,
            "The case of a 1973 card deck's text (its run `run`, from 1), under the 1973 "
            "equations.")
        .def(
            "to_toml",
            [](const PyCase& c) {
                return write_case_toml(c.run, case_toml_header(c.file.empty() ? "Python" : c.file));
            },
            "The case as a case file: Case.from_toml(case.to_toml()) gives it back.")
        .def("_get", &get)
        .def("_set", &set)
        .def(
            "scale",
            [](PyCase& c, const std::string& path, double factor) {
                row_at(path);
                scale_input(c.run.input, path, factor);
            },
            py::arg("path"), py::arg("factor"),
            "Multiplies every value of the input at `path` by `factor`, with the same checks.")
        .def_static("unit", &unit_of, py::arg("path"),
                    "The SI unit the input at `path` is read and returned in.")
        .def_static(
            "paths",
            [] {
                std::vector<std::string> p;
                for (const InputRow& r : input_schema())
                    if (r.table == nullptr) p.emplace_back(r.path);
                return p;
            },
            "The path of every input that every case has, in the order of a case file (the "
            "opening's, in [decelerator.opening] and its stages, are in schema() with their "
            "table: decelerator.opening.stages[2].fill_constant, stages from 1).")
        .def_property(
            "equations",
            [](const PyCase& c) { return std::string(equation_set_name(c.run.options.equations)); },
            [](PyCase& c, const std::string& name) {
                if (name != "1973" && name != "manual")
                    throw py::value_error("equations: expected \"1973\" or \"manual\", found \"" +
                                          name + "\"");
                c.run.options = ModelOptions::for_set(name == "1973" ? EquationSet::listing_1973
                                                                     : EquationSet::manual);
                for (const auto& [sw, on] : c.run.switches) set_switch(c.run.options, sw, on);
            },
            "The equation set: \"1973\" (the program as listed) or \"manual\".")
        .def(
            "set_switch",
            [](PyCase& c, const std::string& name, bool on) {
                if (const auto problem = set_switch(c.run.options, name, on))
                    throw py::value_error(*problem);
                auto& s = c.run.switches;
                s.erase(std::remove_if(s.begin(), s.end(),
                                       [&](const auto& p) { return p.first == name; }),
                        s.end());
                s.emplace_back(name, on);
            },
            py::arg("name"), py::arg("on"),
            "Sets a model switch (docs/deviations.md) by its name, as --switch does.")
        .def_property_readonly(
            "file", [](const PyCase& c) { return c.file; },
            "The file the case was read from, as given.")
        .def_property_readonly("run_number",
                               [](const PyCase& c) { return c.run.input.origin.run_number; })
        .def(
            "copy", [](const PyCase& c) { return c; }, "An independent copy.")
        .def("__copy__", [](const PyCase& c) { return c; })
        .def("__deepcopy__", [](const PyCase& c, py::dict) { return c; });

    m.def(
        "load", [](const std::string& path, int run) { return pick(load_all(path), run, path); },
        py::arg("path"), py::arg("run") = 1,
        "Reads a deck or case file (as `paraload run` does) and returns its run `run` "
        "(from 1).");
    m.def("load_all", &load_all, py::arg("path"), "Every run of a deck or case file.");
    m.def("schema", &schema_rows, "Every input of a case as a dict: path, kind, unit, ...");
}

}  // namespace paraload::python
