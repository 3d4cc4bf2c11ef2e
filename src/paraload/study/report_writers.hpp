// The files of a study's report (docs/dispersion.md, "Reading the report"):
//   DIR/report.json       every number of the StudyReport
//   DIR/report.html       one self-contained page (inline CSS, the SVG
//                         figures inlined, no scripts, no external links)
//   DIR/figures/NN_<output>.gp                        a gnuplot script per output
//   DIR/figures/NN_<output>_{histogram,cdf,tornado}.{svg,png}
// Here rather than in io/output/ because they depend on the study library
// (which io/ and the core must not) and are used by `paraload report` alone.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "paraload/study/study_report.hpp"

namespace paraload::study {

class ReportWriteError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

nlohmann::json report_json(const StudyReport& report);

// One figure of the report: its file stem (in figures/) and its caption.
struct ReportFigure {
    std::size_t output = 0;  // index into StudyReport::outputs
    std::string kind;        // "histogram", "cdf", "tornado"
    std::string stem;        // e.g. "01_peak_tension_N_histogram"
    std::string caption;
};

// The figures report_html() shows and write_report() draws (an output with
// no finite value has none; the tornado only where a correlation is defined).
std::vector<ReportFigure> report_figures(const StudyReport& report);

// The gnuplot script of output j's figures (single-quoted strings only for
// text from the study), writing <stem>.svg and <stem>.png in its directory.
std::string figure_script(const StudyReport& report, std::size_t output);

// The page; `svg(stem)` gives a figure's SVG text to inline.
std::string report_html(const StudyReport& report, const std::vector<ReportFigure>& figures,
                        const std::vector<std::string>& svgs);

// HTML's five special characters escaped.
std::string html_escape(std::string_view text);

// Writes every file into `dir` (created if missing): first into a scratch
// folder inside it, renamed into place only when everything is written, so
// nothing half-written ever stands at a final name. Returns the final paths.
// Throws ReportWriteError (an unwritable folder, gnuplot missing or failing).
std::vector<std::string> write_report(const StudyReport& report, const std::filesystem::path& dir,
                                      const std::string& gnuplot = "gnuplot");

}  // namespace paraload::study
