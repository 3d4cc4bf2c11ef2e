// The report of a dispersion study (docs/dispersion.md, "Reading the
// report"): per output its summary, percentiles with distribution-free
// bounds, a histogram and an empirical CDF; the Spearman sensitivity of
// each output to each input; the worst cases with their inputs; the failed
// cases. Computed from the study database alone, streaming over its rows:
// never whole rows, only columns: the inputs' ranks (4 bytes a value, 8
// for the ranks over the cases with an output), the outputs read a few at a
// time within ReportOptions::output_memory (docs/dispersion.md).
// No files are written here (report_writers.hpp writes them).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "paraload/study/statistics.hpp"
#include "paraload/study/study_store.hpp"

namespace paraload::study {

struct ReportOptions {
    double confidence = 0.90;  // of the percentile bounds
    std::vector<double> percentiles{0.50, 0.90, 0.95, 0.99, 0.99865};
    // The percentile whose needed case count the report states.
    double requested_percentile = 0.99865;
    // The output the worst cases are the largest of; "" = peak_tension_N
    // (or peak_tension) when the study has it, else the first output.
    std::string worst_output;
    std::size_t worst_count = 10;
    std::size_t failed_listed = 1000;  // failed cases listed (all are counted)
    std::size_t cdf_points = 1000;     // the empirical CDF drawn at most at so many points
    // The output columns are read in passes over the store, as many at a
    // time as fit in this many bytes (at least one).
    std::size_t output_memory = std::size_t{32} << 20;
};

struct HistogramBin {
    double lower = 0, upper = 0;
    std::uint64_t count = 0;
};

struct CdfPoint {
    double value = 0, probability = 0;
};

struct OutputReport {
    std::string name;
    SampleSummary summary;  // of the finite values
    std::vector<PercentileEstimate> percentiles;
    std::vector<double> spearman;  // per input (StudyInfo::inputs' order); NaN: undefined
    std::vector<HistogramBin> histogram;
    std::vector<CdfPoint> cdf;  // ascending
};

struct WorstCase {
    std::uint64_t case_index = 0;
    double value = 0;            // of ReportOptions::worst_output
    std::vector<double> inputs;  // in StudyInfo::inputs' order
};

struct FailedCase {
    std::uint64_t case_index = 0;
    CaseStatus status = CaseStatus::failed;
    std::string message;
    std::vector<double> inputs;  // in StudyInfo::inputs' order
};

// How many cases the requested percentile's bound needs, and whether the
// study has that many cases with the output.
struct Requirement {
    double percentile = 0, confidence = 0;
    std::size_t cases_needed = 0;
    std::size_t cases_available = 0;  // the fewest finite values of any output
    bool enough = false;
};

struct StudyReport {
    StudyInfo info;
    ReportOptions options;
    std::string source;  // the database's path
    std::uint64_t case_rows = 0, ok_cases = 0, failed_cases = 0, numerical_failures = 0;
    Requirement requirement;
    std::vector<OutputReport> outputs;
    std::string worst_output;        // the column the worst cases are ranked by; "" if none
    std::vector<WorstCase> worst;    // largest first
    std::vector<FailedCase> failed;  // by case index, at most options.failed_listed
};

// Throws StudyStoreError (not a study, unreadable) or std::invalid_argument
// (a confidence or percentile outside (0, 1), an unknown worst output).
StudyReport make_report(const std::string& database, const ReportOptions& options = {});

// Bins of equal width over [min, max] of the finite values: the
// Freedman-Diaconis width, between 10 and 60 bins.
std::vector<HistogramBin> histogram(std::span<const double> sorted);
// At most `points` points of the empirical CDF of sorted values, always the
// first and the last: (x(k), (k + 1) / n).
std::vector<CdfPoint> empirical_cdf(std::span<const double> sorted, std::size_t points);

}  // namespace paraload::study
