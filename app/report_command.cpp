// paraload report: the report of a dispersion study's database
// (docs/dispersion.md, "Reading the report").
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "paraload/study/report_writers.hpp"
#include "paraload/study/study_report.hpp"

namespace paraload::app {

int report_command(const ReportArgs& a) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::is_regular_file(a.study, ec)) {
        std::cerr << "paraload report: " << a.study
                  << ": no such file (expected a study database written by paraload disperse)\n";
        return kExitBadInput;
    }
    study::ReportOptions options;
    options.confidence = a.confidence;
    options.worst_output = a.worst_output;
    options.worst_count = a.worst_count;
    options.requested_percentile = a.percentile;
    try {
        const study::StudyReport report = study::make_report(a.study, options);
        for (const std::string& f : study::write_report(report, a.output_dir, a.gnuplot))
            if (!a.quiet) std::cerr << "report: " << f << '\n';
        if (!a.quiet && !report.requirement.enough)
            std::cerr << "paraload report: warning: the " << report.requirement.percentile * 100
                      << "th percentile's bound at " << report.requirement.confidence * 100
                      << " % confidence needs " << report.requirement.cases_needed
                      << " cases; the study has " << report.requirement.cases_available << '\n';
        return kExitOk;
    } catch (const study::StudyStoreError& e) {
        std::cerr << "paraload report: " << a.study << ": " << e.what() << '\n';
        return kExitBadInput;
    } catch (const std::invalid_argument& e) {
        std::cerr << "paraload report: " << a.study << ": " << e.what() << '\n';
        return kExitUsage;
    } catch (const study::ReportWriteError& e) {
        std::cerr << "paraload report: " << e.what() << '\n';
        return kExitBadInput;
    }
}

}  // namespace paraload::app
