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
        if (it == info.outputs.end()) {
            std::string names;
            for (const std::string& o : info.outputs) names += (names.empty() ? "" : ", ") + o;
            throw std::invalid_argument("the study has no output named '" + r.worst_output +
                                        "' (expected one of: " + names + ")");
        }
        worst_column = static_cast<std::size_t>(it - info.outputs.begin());
    }

    // Pass 1: the counts, the failed cases, the worst cases (a heap of the
    // best so far) and the inputs, as columns.
    std::vector<std::vector<double>> input_values(info.inputs.size());
    std::vector<std::uint64_t> case_index;
    const auto better = [](const WorstCase& a, const WorstCase& b) {
        if (a.value != b.value) return a.value > b.value;
        return a.case_index < b.case_index;  // ties by index: independent of the order read
    };
    for_each_case(database, [&](const CaseRow& row) {
        ++r.case_rows;
        case_index.push_back(row.case_index);
        for (std::size_t i = 0; i < input_values.size(); ++i)
            input_values[i].push_back(i < row.inputs.size() ? row.inputs[i] : kNaN);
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
        if (!r.worst_output.empty() && options.worst_count > 0 &&
            worst_column < row.outputs.size() && std::isfinite(row.outputs[worst_column])) {
            WorstCase c{row.case_index, row.outputs[worst_column], row.inputs};
            if (r.worst.size() < options.worst_count) {
                r.worst.push_back(std::move(c));
                std::push_heap(r.worst.begin(), r.worst.end(), better);  // the least bad on top
            } else if (better(c, r.worst.front())) {
                std::pop_heap(r.worst.begin(), r.worst.end(), better);
                r.worst.back() = std::move(c);
                std::push_heap(r.worst.begin(), r.worst.end(), better);
            }
        }
    });
    std::sort_heap(r.worst.begin(), r.worst.end(), better);  // largest first
    const std::size_t n = case_index.size();

    // The inputs serve only the rank correlations from here: each column is
    // replaced by its ranks as floats (exact for integers and halves below
    // 2^23 cases), which keep the values' order and ties, in half the memory.
    std::vector<std::vector<float>> inputs(input_values.size());
    for (std::size_t i = 0; i < input_values.size(); ++i) {
        std::vector<double>& v = input_values[i];
        std::vector<std::size_t> finite;
        std::vector<double> x;
        for (std::size_t k = 0; k < n; ++k)
            if (std::isfinite(v[k])) finite.push_back(k), x.push_back(v[k]);
        const std::vector<double> ranks = average_ranks(x);
        inputs[i].assign(n, std::numeric_limits<float>::quiet_NaN());
        for (std::size_t m = 0; m < finite.size(); ++m)
            inputs[i][finite[m]] = static_cast<float>(ranks[m]);
        std::vector<double>().swap(v);
    }

    // Pass 2 and on: the outputs, as many columns at a time as fit in
    // options.output_memory, so that the memory does not grow with the number of outputs.
    const std::size_t group = std::max<std::size_t>(
        1, options.output_memory / (sizeof(double) * std::max<std::size_t>(n, 1)));
    std::vector<std::size_t> ranked_rows{std::numeric_limits<std::size_t>::max()};
    std::vector<std::vector<float>> input_ranks;  // over ranked_rows
    std::size_t fewest = info.outputs.empty() ? 0 : std::numeric_limits<std::size_t>::max();
    for (std::size_t first = 0; first < info.outputs.size(); first += group) {
        const std::size_t last = std::min(info.outputs.size(), first + group);
        std::vector<std::vector<double>> outputs(last - first);
        for (auto& column : outputs) column.reserve(n);
        std::size_t at = 0;
        for_each_case(database, [&](const CaseRow& row) {
            // Another process may be adding rows: refuse to mix two states.
            if (at >= n || case_index[at] != row.case_index)
                throw StudyStoreError(
                    "the study changed while it was being read (a run still "
                    "writing it?): report it when the run has finished");
            ++at;
            for (std::size_t j = first; j < last; ++j)
                outputs[j - first].push_back(j < row.outputs.size() ? row.outputs[j] : kNaN);
        });
        if (at != n)
            throw StudyStoreError(
                "the study changed while it was being read (a run still "
                "writing it?): report it when the run has finished");
        for (std::size_t j = first; j < last; ++j) {
            OutputReport out;
            out.name = info.outputs[j];
            std::vector<double>& column = outputs[j - first];
            out.summary = summarize(column);
            fewest = std::min(fewest, out.summary.count);

            std::vector<std::size_t> rows;  // the cases with a finite value
            rows.reserve(out.summary.count);
            for (std::size_t k = 0; k < column.size(); ++k)
                if (std::isfinite(column[k])) rows.push_back(k);
            std::vector<double> y;
            y.reserve(rows.size());
            for (std::size_t k : rows) y.push_back(column[k]);
            std::vector<double>().swap(column);
            {
                std::vector<double> sorted = y;
                std::sort(sorted.begin(), sorted.end());
                for (double p : options.percentiles)
                    out.percentiles.push_back(estimate_percentile(sorted, p, options.confidence));
                out.histogram = histogram(sorted);
                out.cdf = empirical_cdf(sorted, options.cdf_points);
            }
            // Spearman over the cases with a finite output (and input). The
            // inputs' ranks over these cases are kept for the next output,
            // which usually has the same cases (the successful ones).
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
                for (std::size_t m = 0; m < rows.size(); ++m) {
                    if (!std::isfinite(inputs[i][rows[m]])) continue;
                    x.push_back(inputs[i][rows[m]]);
                    yi.push_back(y[m]);
                }
                out.spearman.push_back(rank_correlation(average_ranks(x), average_ranks(yi)));
            }
            r.outputs.push_back(std::move(out));
        }
    }

    r.requirement.percentile = options.requested_percentile;
    r.requirement.confidence = options.confidence;
    r.requirement.cases_needed = cases_needed(options.requested_percentile, options.confidence);
    r.requirement.cases_available = fewest;
    r.requirement.enough = !info.outputs.empty() && fewest >= r.requirement.cases_needed;
    return r;
}

}  // namespace paraload::study
