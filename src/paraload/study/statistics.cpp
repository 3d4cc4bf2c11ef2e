#include "paraload/study/statistics.hpp"

#include <algorithm>
#include <boost/math/distributions/binomial.hpp>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace paraload::study {

namespace {

// P(Binomial(n, p) <= k).
double binomial_cdf(std::size_t n, double p, std::size_t k) {
    if (k >= n) return 1;
    return boost::math::cdf(boost::math::binomial_distribution<double>(static_cast<double>(n), p),
                            static_cast<double>(k));
}

void check_probability(double p, double confidence) {
    if (!(p > 0 && p < 1)) throw std::invalid_argument("expected 0 < p < 1");
    if (!(confidence > 0 && confidence < 1)) throw std::invalid_argument("expected 0 < c < 1");
}

}  // namespace

SampleSummary summarize(std::span<const double> values) {
    SampleSummary s;
    double mean = 0, m2 = 0;  // Welford's running moments
    for (double v : values) {
        if (!std::isfinite(v)) continue;
        if (s.count == 0) {
            s.min = s.max = v;
        } else {
            s.min = std::min(s.min, v);
            s.max = std::max(s.max, v);
        }
        ++s.count;
        const double delta = v - mean;
        mean += delta / static_cast<double>(s.count);
        m2 += delta * (v - mean);
    }
    s.mean = s.count ? mean : std::numeric_limits<double>::quiet_NaN();
    s.sigma = s.count > 1 ? std::sqrt(m2 / static_cast<double>(s.count - 1)) : 0;
    if (s.count == 0) s.min = s.max = std::numeric_limits<double>::quiet_NaN();
    return s;
}

double percentile(std::span<const double> sorted, double p) {
    if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
    if (!(p >= 0 && p <= 1)) throw std::invalid_argument("expected 0 <= p <= 1");
    const double h = static_cast<double>(sorted.size() - 1) * p;
    const auto lo = static_cast<std::size_t>(std::floor(h));
    if (lo + 1 >= sorted.size()) return sorted.back();
    return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[lo + 1] - sorted[lo]);
}

std::optional<std::size_t> upper_bound_rank(std::size_t n, double p, double confidence) {
    check_probability(p, confidence);
    if (n == 0) return std::nullopt;
    // The coverage grows with r: bisect for the smallest r in [1, n].
    if (binomial_cdf(n, p, n - 1) < confidence) return std::nullopt;
    std::size_t lo = 1, hi = n;
    while (lo < hi) {
        const std::size_t mid = lo + (hi - lo) / 2;
        if (binomial_cdf(n, p, mid - 1) >= confidence)
            hi = mid;
        else
            lo = mid + 1;
    }
    return lo;
}

std::optional<std::size_t> lower_bound_rank(std::size_t n, double p, double confidence) {
    check_probability(p, confidence);
    if (n == 0) return std::nullopt;
    // P(X(r) <= x_p) = 1 - P(B <= r - 1) falls with r: the largest r in [1, n].
    const auto coverage = [&](std::size_t r) { return 1 - binomial_cdf(n, p, r - 1); };
    if (coverage(1) < confidence) return std::nullopt;
    std::size_t lo = 1, hi = n;
    while (lo < hi) {
        const std::size_t mid = lo + (hi - lo + 1) / 2;
        if (coverage(mid) >= confidence)
            lo = mid;
        else
            hi = mid - 1;
    }
    return lo;
}

std::size_t cases_needed(double p, double confidence) {
    check_probability(p, confidence);
    // n >= ln(1 - c) / ln p, then the exact inequality settles the rounding.
    auto n = static_cast<std::size_t>(std::ceil(std::log1p(-confidence) / std::log(p)));
    const auto covers = [&](std::size_t m) {
        return -std::expm1(static_cast<double>(m) * std::log(p)) >= confidence;
    };
    while (n > 1 && covers(n - 1)) --n;
    while (!covers(n)) ++n;
    return std::max<std::size_t>(n, 1);
}

PercentileEstimate estimate_percentile(std::span<const double> sorted, double p,
                                       double confidence) {
    PercentileEstimate e;
    e.p = p;
    e.confidence = confidence;
    e.value = percentile(sorted, p);
    e.cases_needed = cases_needed(p, confidence);
    if (const auto r = upper_bound_rank(sorted.size(), p, confidence)) e.upper = sorted[*r - 1];
    if (const auto r = lower_bound_rank(sorted.size(), p, confidence)) e.lower = sorted[*r - 1];
    return e;
}

std::vector<double> average_ranks(std::span<const double> values) {
    const std::size_t n = values.size();
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
    std::vector<double> ranks(n);
    for (std::size_t i = 0; i < n;) {
        std::size_t j = i;
        while (j + 1 < n && values[order[j + 1]] == values[order[i]]) ++j;
        const double rank = 0.5 * static_cast<double>(i + j) + 1;  // ranks i+1..j+1 averaged
        for (std::size_t k = i; k <= j; ++k) ranks[order[k]] = rank;
        i = j + 1;
    }
    return ranks;
}

double spearman(std::span<const double> x, std::span<const double> y) {
    if (x.size() != y.size()) throw std::invalid_argument("samples of different sizes");
    const std::size_t n = x.size();
    if (n < 2) return std::numeric_limits<double>::quiet_NaN();
    const auto rx = average_ranks(x), ry = average_ranks(y);
    const double mean = 0.5 * static_cast<double>(n + 1);
    double sxy = 0, sxx = 0, syy = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double dx = rx[i] - mean, dy = ry[i] - mean;
        sxy += dx * dy;
        sxx += dx * dx;
        syy += dy * dy;
    }
    if (sxx == 0 || syy == 0) return std::numeric_limits<double>::quiet_NaN();
    return sxy / std::sqrt(sxx * syy);
}

}  // namespace paraload::study
