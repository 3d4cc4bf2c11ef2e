#include "paraload/study/study_report.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace paraload::study {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void check_fraction(double v, const char* what) {
    if (!(v > 0 && v < 1))
        throw std::invalid_argument(std::string(what) + " must lie strictly between 0 and 1");
}

// Pearson's correlation of two rank vectors (Spearman's of the values).
template <typename RankX>
double rank_correlation(const std::vector<RankX>& rx, const std::vector<double>& ry) {
    const std::size_t n = rx.size();
    if (n < 2) return kNaN;
    const double mean = 0.5 * static_cast<double>(n + 1);
    double sxy = 0, sxx = 0, syy = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double dx = static_cast<double>(rx[i]) - mean, dy = ry[i] - mean;
        sxy += dx * dy;
        sxx += dx * dx;
        syy += dy * dy;
    }
    if (sxx == 0 || syy == 0) return kNaN;
    return sxy / std::sqrt(sxx * syy);
}

std::string default_worst_output(const std::vector<std::string>& outputs) {
    for (const char* name : {"peak_tension_N", "peak_tension"})
        if (std::find(outputs.begin(), outputs.end(), name) != outputs.end()) return name;
    return outputs.empty() ? std::string() : outputs.front();
}

}  // namespace

std::vector<HistogramBin> histogram(std::span<const double> sorted) {
    std::vector<HistogramBin> bins;
    if (sorted.empty()) return bins;
    const double lo = sorted.front(), hi = sorted.back();
    if (!(hi > lo)) {
        bins.push_back({lo, hi, sorted.size()});
        return bins;
    }
    const double n = static_cast<double>(sorted.size());
    const double iqr = percentile(sorted, 0.75) - percentile(sorted, 0.25);
    double count = iqr > 0 ? std::ceil((hi - lo) / (2 * iqr / std::cbrt(n))) : std::sqrt(n);
    count = std::clamp(count, 10.0, 60.0);
    const auto k = static_cast<std::size_t>(count);
    const double width = (hi - lo) / static_cast<double>(k);
    bins.resize(k);
    for (std::size_t b = 0; b < k; ++b) {
        bins[b].lower = lo + static_cast<double>(b) * width;
        bins[b].upper = b + 1 == k ? hi : lo + static_cast<double>(b + 1) * width;
    }
    for (double v : sorted) {
        auto b = static_cast<std::size_t>((v - lo) / width);
        ++bins[std::min(b, k - 1)].count;
    }
    return bins;
}

std::vector<CdfPoint> empirical_cdf(std::span<const double> sorted, std::size_t points) {
    std::vector<CdfPoint> cdf;
    const std::size_t n = sorted.size();
    if (n == 0 || points == 0) return cdf;
    const std::size_t m = std::min(n, std::max<std::size_t>(points, 2));
    cdf.reserve(m);
    for (std::size_t j = 0; j < m; ++j) {
        // Evenly spaced ranks from the first to the last value.
        const std::size_t k = m == 1 ? n - 1 : j * (n - 1) / (m - 1);
        cdf.push_back({sorted[k], static_cast<double>(k + 1) / static_cast<double>(n)});
    }
    return cdf;
}

StudyReport make_report(const std::string& database, const ReportOptions& options) {
    check_fraction(options.confidence, "the confidence");
    check_fraction(options.requested_percentile, "the requested percentile");
    for (double p : options.percentiles) check_fraction(p, "a percentile");

    StudyReport r;
    r.options = options;
    r.source = database;
    r.info = read_study_info(database);
    const StudyInfo& info = r.info;
    r.worst_output =
        options.worst_output.empty() ? default_worst_output(info.outputs) : options.worst_output;
    std::size_t worst_column = 0;
    if (!r.worst_output.empty()) {
        const auto it = std::find(info.outputs.begin(), info.outputs.end(), r.worst_output);
        if (it == info.outputs.end())
            throw std::invalid_argument("the study has no output named '" + r.worst_output + "'");
        worst_column = static_cast<std::size_t>(it - info.outputs.begin());
    }

    // One column of doubles per input and output, filled row by row.
    std::vector<std::vector<double>> inputs(info.inputs.size()), outputs(info.outputs.size());
    std::vector<std::uint64_t> case_index;
    for_each_case(database, [&](const CaseRow& row) {
        ++r.case_rows;
        case_index.push_back(row.case_index);
        for (std::size_t i = 0; i < inputs.size(); ++i)
            inputs[i].push_back(i < row.inputs.size() ? row.inputs[i] : kNaN);
        for (std::size_t j = 0; j < outputs.size(); ++j)
            outputs[j].push_back(j < row.outputs.size() ? row.outputs[j] : kNaN);
        switch (row.status) {
            case CaseStatus::ok:
                ++r.ok_cases;
                break;
            case CaseStatus::failed:
                ++r.failed_cases;
                break;
            case CaseStatus::numerical_failure:
                ++r.numerical_failures;
                break;
        }
        if (row.status != CaseStatus::ok && r.failed.size() < options.failed_listed)
            r.failed.push_back({row.case_index, row.status, row.message, row.inputs});
    });

    std::vector<std::size_t> ranked_rows{std::numeric_limits<std::size_t>::max()};
    // Ranks (integers or halves) are exact in a float below 2^23 cases: half
    // the memory of doubles.
    std::vector<std::vector<float>> input_ranks;
    std::size_t fewest = info.outputs.empty() ? 0 : std::numeric_limits<std::size_t>::max();
    for (std::size_t j = 0; j < outputs.size(); ++j) {
        OutputReport out;
        out.name = info.outputs[j];
        const std::vector<double>& column = outputs[j];
        out.summary = summarize(column);
        fewest = std::min(fewest, out.summary.count);

        std::vector<std::size_t> rows;  // the cases with a finite value
        rows.reserve(out.summary.count);
        for (std::size_t k = 0; k < column.size(); ++k)
            if (std::isfinite(column[k])) rows.push_back(k);
        {
            std::vector<double> sorted;
            sorted.reserve(rows.size());
            for (std::size_t k : rows) sorted.push_back(column[k]);
            std::sort(sorted.begin(), sorted.end());
            for (double p : options.percentiles)
                out.percentiles.push_back(estimate_percentile(sorted, p, options.confidence));
            out.histogram = histogram(sorted);
            out.cdf = empirical_cdf(sorted, options.cdf_points);
        }
        // Spearman over the cases with a finite output (and input). The
        // inputs' ranks over these cases are kept for the next output, which
        // usually has the same cases (the successful ones): one sort per
        // input and output instead of two per pair.
        std::vector<double> y;
        y.reserve(rows.size());
        for (std::size_t k : rows) y.push_back(column[k]);
        const std::vector<double> output_ranks = average_ranks(y);
        if (rows != ranked_rows) {
            ranked_rows = rows;
            input_ranks.assign(inputs.size(), {});
            std::vector<double> x;
            for (std::size_t i = 0; i < inputs.size(); ++i) {
                x.clear();
                bool finite = true;
                for (std::size_t k : rows) {
                    finite = finite && std::isfinite(inputs[i][k]);
                    x.push_back(inputs[i][k]);
                }
                if (!finite) continue;  // ranked per pair, below
                const std::vector<double> ranks = average_ranks(x);
                input_ranks[i].assign(ranks.begin(), ranks.end());
            }
        }
        for (std::size_t i = 0; i < inputs.size(); ++i) {
            if (!input_ranks[i].empty() || rows.empty()) {
                out.spearman.push_back(rank_correlation(input_ranks[i], output_ranks));
                continue;
            }
            std::vector<double> x, yi;
            for (std::size_t k : rows) {
                if (!std::isfinite(inputs[i][k])) continue;
                x.push_back(inputs[i][k]);
                yi.push_back(column[k]);
            }
            out.spearman.push_back(rank_correlation(average_ranks(x), average_ranks(yi)));
        }
        r.outputs.push_back(std::move(out));
    }

    r.requirement.percentile = options.requested_percentile;
    r.requirement.confidence = options.confidence;
    r.requirement.cases_needed = cases_needed(options.requested_percentile, options.confidence);
    r.requirement.cases_available = fewest;
    r.requirement.enough = !info.outputs.empty() && fewest >= r.requirement.cases_needed;

    if (!r.worst_output.empty()) {
        const std::vector<double>& column = outputs[worst_column];
        std::vector<std::size_t> rows;
        for (std::size_t k = 0; k < column.size(); ++k)
            if (std::isfinite(column[k])) rows.push_back(k);
        const std::size_t count = std::min(options.worst_count, rows.size());
        // Largest first; ties by case index, so the list does not depend on the sort.
        std::partial_sort(rows.begin(), rows.begin() + static_cast<std::ptrdiff_t>(count),
                          rows.end(), [&](std::size_t a, std::size_t b) {
                              if (column[a] != column[b]) return column[a] > column[b];
                              return case_index[a] < case_index[b];
                          });
        for (std::size_t w = 0; w < count; ++w) {
            WorstCase c;
            c.case_index = case_index[rows[w]];
            c.value = column[rows[w]];
            for (const auto& in : inputs) c.inputs.push_back(in[rows[w]]);
            r.worst.push_back(std::move(c));
        }
    }
    return r;
}

}  // namespace paraload::study
