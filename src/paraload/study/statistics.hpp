// Statistics of a study's outputs: summary moments, percentiles,
// distribution-free confidence bounds on a percentile from order statistics,
// the number of cases a bound needs, and Spearman rank correlation.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace paraload::study {

struct SampleSummary {
    std::size_t count = 0;
    double mean = 0;
    double sigma = 0;  // sample standard deviation (divisor n - 1); 0 for one value
    double min = 0, max = 0;
};

// Of the finite values (NaN and infinities, from failed cases, are left out).
SampleSummary summarize(std::span<const double> values);

// The p-quantile (0 <= p <= 1) of sorted values by linear interpolation
// between order statistics, Hyndman and Fan's definition 7 (R's and NumPy's
// default): h = (n - 1) p, x[floor h] + (h - floor h) (x[floor h + 1] - x[floor h]).
double percentile(std::span<const double> sorted, double p);

// Distribution-free one-sided bounds on the p-quantile x_p of a continuous
// distribution from n samples: the order statistic X(r) (1-based) with
// P(X(r) >= x_p) = P(Binomial(n, p) <= r - 1) >= confidence for the upper
// bound (the smallest such r), and P(X(r) <= x_p) >= confidence for the
// lower (the largest such r). nullopt when n is too small for any.
std::optional<std::size_t> upper_bound_rank(std::size_t n, double p, double confidence);
std::optional<std::size_t> lower_bound_rank(std::size_t n, double p, double confidence);

// The fewest cases for which the largest one bounds x_p from above at
// `confidence`: the smallest n with 1 - p^n >= confidence (1 705 for the
// 99.865th percentile at 90 %).
std::size_t cases_needed(double p, double confidence);

// A percentile with its distribution-free bounds, for a report.
struct PercentileEstimate {
    double p = 0, confidence = 0;
    double value = 0;  // percentile(sorted, p)
    std::optional<double> lower,
        upper;                     // X(r) of lower_ / upper_bound_rank; nullopt: too few cases
    std::size_t cases_needed = 0;  // for an upper bound at this confidence
};
PercentileEstimate estimate_percentile(std::span<const double> sorted, double p, double confidence);

// Spearman's rank correlation: Pearson's of the ranks, ties given their
// average rank. NaN when either sample is constant or n < 2.
double spearman(std::span<const double> x, std::span<const double> y);

// Ranks 1..n, ties averaged.
std::vector<double> average_ranks(std::span<const double> values);

}  // namespace paraload::study
