#include "paraload/study/distribution.hpp"

#include <algorithm>
#include <boost/math/distributions/lognormal.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/triangular.hpp>
#include <boost/math/distributions/uniform.hpp>
#include <charconv>
#include <cmath>
#include <numeric>

namespace paraload::study {

namespace {

std::string number(double v) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

double standard_normal_cdf(double z) {
    return 0.5 * std::erfc(-z / std::sqrt(2.0));
}

// The normal restricted to [lower, upper]: u scaled onto [Phi(a), Phi(b)]. In
// the upper tail the CDF's values crowd towards 1 and lose their digits, so
// there the mirror image is drawn (upper tail of x = lower tail of -x).
double truncated_normal_quantile(double mean, double sigma, double lower, double upper, double u) {
    const boost::math::normal_distribution<double> standard;
    double a = (lower - mean) / sigma, b = (upper - mean) / sigma;
    const bool mirror = a > 0;
    if (mirror) {
        std::swap(a, b);
        a = -a;
        b = -b;
        u = 1 - u;
    }
    const double pa = standard_normal_cdf(a), pb = standard_normal_cdf(b);
    const double p = pa + u * (pb - pa);
    double z = p <= 0 ? a : p >= 1 ? b : boost::math::quantile(standard, p);
    z = std::clamp(z, a, b);
    return mean + sigma * (mirror ? -z : z);
}

}  // namespace

std::string_view distribution_name(DistributionKind k) {
    switch (k) {
        case DistributionKind::normal:
            return "normal";
        case DistributionKind::truncated_normal:
            return "truncated_normal";
        case DistributionKind::uniform:
            return "uniform";
        case DistributionKind::lognormal:
            return "lognormal";
        case DistributionKind::triangular:
            return "triangular";
        case DistributionKind::choice:
            return "choice";
        case DistributionKind::bernoulli:
            return "bernoulli";
    }
    return "?";
}

std::string_view application_name(Application a) {
    switch (a) {
        case Application::absolute:
            return "absolute";
        case Application::relative:
            return "relative";
        case Application::factor:
            return "factor";
    }
    return "?";
}

double Distribution::quantile(double u) const {
    switch (kind) {
        case DistributionKind::normal:
            return boost::math::quantile(boost::math::normal_distribution<double>(mean, sigma), u);
        case DistributionKind::truncated_normal:
            return truncated_normal_quantile(mean, sigma, lower, upper, u);
        case DistributionKind::uniform:
            return boost::math::quantile(boost::math::uniform_distribution<double>(lower, upper),
                                         u);
        case DistributionKind::lognormal:
            return boost::math::quantile(
                boost::math::lognormal_distribution<double>(std::log(median), log_sigma), u);
        case DistributionKind::triangular:
            return boost::math::quantile(
                boost::math::triangular_distribution<double>(lower, mode, upper), u);
        case DistributionKind::choice: {
            // The first value whose cumulative weight exceeds u * total.
            const double total = weights.empty()
                                     ? static_cast<double>(values.size())
                                     : std::accumulate(weights.begin(), weights.end(), 0.0);
            const double target = u * total;
            double cumulative = 0;
            for (std::size_t k = 0; k < values.size(); ++k) {
                cumulative += weights.empty() ? 1.0 : weights[k];
                if (target < cumulative) return values[k];
            }
            // u * total rounded up to the total: the last value of weight > 0.
            for (std::size_t k = values.size(); k-- > 0;)
                if (weights.empty() || weights[k] > 0) return values[k];
            return values.back();
        }
        case DistributionKind::bernoulli:
            // Non-decreasing in u, as every quantile here, so that Latin
            // hypercube strata and the copula keep their meaning: 1 on the
            // top `probability` of (0, 1).
            return u > 1 - probability ? 1.0 : 0.0;
    }
    return mean;
}

double Distribution::cdf(double q) const {
    switch (kind) {
        case DistributionKind::normal:
            return boost::math::cdf(boost::math::normal_distribution<double>(mean, sigma), q);
        case DistributionKind::truncated_normal: {
            if (q <= lower) return 0;
            if (q >= upper) return 1;
            const double pa = standard_normal_cdf((lower - mean) / sigma);
            const double pb = standard_normal_cdf((upper - mean) / sigma);
            return (standard_normal_cdf((q - mean) / sigma) - pa) / (pb - pa);
        }
        case DistributionKind::uniform:
            return boost::math::cdf(boost::math::uniform_distribution<double>(lower, upper), q);
        case DistributionKind::lognormal:
            if (q <= 0) return 0;
            return boost::math::cdf(
                boost::math::lognormal_distribution<double>(std::log(median), log_sigma), q);
        case DistributionKind::triangular:
            return boost::math::cdf(
                boost::math::triangular_distribution<double>(lower, mode, upper), q);
        case DistributionKind::choice: {
            double below = 0, total = 0;
            for (std::size_t k = 0; k < values.size(); ++k) {
                const double w = weights.empty() ? 1.0 : weights[k];
                total += w;
                if (values[k] <= q) below += w;
            }
            return below / total;
        }
        case DistributionKind::bernoulli:
            return q < 0 ? 0 : q < 1 ? 1 - probability : 1;
    }
    return 0;
}

double Distribution::expected_mean() const {
    switch (kind) {
        case DistributionKind::normal:
            return mean;
        case DistributionKind::truncated_normal: {
            const double a = (lower - mean) / sigma, b = (upper - mean) / sigma;
            const boost::math::normal_distribution<double> n;
            const double z = standard_normal_cdf(b) - standard_normal_cdf(a);
            return mean + sigma * (boost::math::pdf(n, a) - boost::math::pdf(n, b)) / z;
        }
        case DistributionKind::uniform:
            return 0.5 * (lower + upper);
        case DistributionKind::lognormal:
            return median * std::exp(0.5 * log_sigma * log_sigma);
        case DistributionKind::triangular:
            return (lower + mode + upper) / 3;
        case DistributionKind::choice: {
            double s = 0, total = 0;
            for (std::size_t k = 0; k < values.size(); ++k) {
                const double w = weights.empty() ? 1.0 : weights[k];
                s += w * values[k];
                total += w;
            }
            return s / total;
        }
        case DistributionKind::bernoulli:
            return probability;
    }
    return mean;
}

double Distribution::expected_sigma() const {
    switch (kind) {
        case DistributionKind::normal:
            return sigma;
        case DistributionKind::truncated_normal: {
            const double a = (lower - mean) / sigma, b = (upper - mean) / sigma;
            const boost::math::normal_distribution<double> n;
            const double z = standard_normal_cdf(b) - standard_normal_cdf(a);
            const double pa = boost::math::pdf(n, a), pb = boost::math::pdf(n, b);
            const double r = (pa - pb) / z;
            return sigma * std::sqrt(1 + (a * pa - b * pb) / z - r * r);
        }
        case DistributionKind::uniform:
            return (upper - lower) / std::sqrt(12.0);
        case DistributionKind::lognormal: {
            const double s2 = log_sigma * log_sigma;
            return median * std::exp(0.5 * s2) * std::sqrt(std::expm1(s2));
        }
        case DistributionKind::triangular: {
            const double a = lower, c = mode, b = upper;
            return std::sqrt((a * a + b * b + c * c - a * b - a * c - b * c) / 18);
        }
        case DistributionKind::choice: {
            const double m = expected_mean();
            double s = 0, total = 0;
            for (std::size_t k = 0; k < values.size(); ++k) {
                const double w = weights.empty() ? 1.0 : weights[k];
                s += w * (values[k] - m) * (values[k] - m);
                total += w;
            }
            return std::sqrt(s / total);
        }
        case DistributionKind::bernoulli:
            return std::sqrt(probability * (1 - probability));
    }
    return sigma;
}

std::string Distribution::problem() const {
    const auto finite = [](double v) { return std::isfinite(v); };
    switch (kind) {
        case DistributionKind::normal:
            if (!finite(mean)) return "expected a finite mean, found " + number(mean);
            if (!(sigma > 0) || !finite(sigma)) return "expected sigma > 0, found " + number(sigma);
            return "";
        case DistributionKind::truncated_normal:
            if (!(sigma > 0) || !finite(sigma)) return "expected sigma > 0, found " + number(sigma);
            if (!(lower < upper))
                return "expected lower < upper, found lower " + number(lower) + " and upper " +
                       number(upper);
            // The bounds must keep some probability: beyond ~37 sigma the
            // normal's CDF is 0 or 1 in double precision.
            if (std::min(std::abs(lower - mean), std::abs(upper - mean)) > 30 * sigma &&
                (mean < lower || mean > upper))
                return "expected bounds within 30 sigma of the mean, found lower " + number(lower) +
                       " and upper " + number(upper) + " for mean " + number(mean) + " and sigma " +
                       number(sigma);
            return "";
        case DistributionKind::uniform:
            if (!(lower < upper) || !finite(lower) || !finite(upper))
                return "expected lower < upper, found lower " + number(lower) + " and upper " +
                       number(upper);
            return "";
        case DistributionKind::lognormal:
            if (!(median > 0) || !finite(median))
                return "expected a median > 0, found " + number(median);
            if (!(log_sigma > 0) || !finite(log_sigma))
                return "expected log_sigma > 0, found " + number(log_sigma);
            return "";
        case DistributionKind::triangular:
            if (!(lower < upper) || !finite(lower) || !finite(upper))
                return "expected lower < upper, found lower " + number(lower) + " and upper " +
                       number(upper);
            if (!(lower <= mode && mode <= upper))
                return "expected lower <= mode <= upper, found mode " + number(mode) +
                       " outside [" + number(lower) + ", " + number(upper) + "]";
            return "";
        case DistributionKind::choice: {
            if (values.empty()) return "expected at least one value, found none";
            for (double v : values)
                if (!finite(v)) return "expected finite values, found " + number(v);
            if (!weights.empty()) {
                if (weights.size() != values.size())
                    return "expected as many weights as values (" + std::to_string(values.size()) +
                           "), found " + std::to_string(weights.size());
                double total = 0;
                for (double w : weights) {
                    if (!(w >= 0) || !finite(w)) return "expected weights >= 0, found " + number(w);
                    total += w;
                }
                if (!(total > 0)) return "expected a weight > 0, found all 0";
            }
            return "";
        }
        case DistributionKind::bernoulli:
            if (!(probability >= 0 && probability <= 1))
                return "expected a probability in [0, 1], found " + number(probability);
            return "";
    }
    return "";
}

double apply(Application a, double nominal, double q) {
    switch (a) {
        case Application::absolute:
            return q;
        case Application::relative:
            return nominal * (1 + q);
        case Application::factor:
            return q;
    }
    return q;
}

}  // namespace paraload::study
