#include <gtest/gtest.h>

#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <vector>

#include "paraload/study/distribution.hpp"
#include "paraload/study/random_stream.hpp"

using namespace paraload::study;

namespace {

Distribution normal(double mean, double sigma) {
    Distribution d;
    d.kind = DistributionKind::normal;
    d.mean = mean;
    d.sigma = sigma;
    return d;
}
Distribution truncated(double mean, double sigma, double lower, double upper) {
    Distribution d = normal(mean, sigma);
    d.kind = DistributionKind::truncated_normal;
    d.lower = lower;
    d.upper = upper;
    return d;
}
Distribution uniform(double lower, double upper) {
    Distribution d;
    d.kind = DistributionKind::uniform;
    d.lower = lower;
    d.upper = upper;
    return d;
}
Distribution lognormal(double median, double log_sigma) {
    Distribution d;
    d.kind = DistributionKind::lognormal;
    d.median = median;
    d.log_sigma = log_sigma;
    return d;
}
Distribution triangular(double lower, double mode, double upper) {
    Distribution d;
    d.kind = DistributionKind::triangular;
    d.lower = lower;
    d.mode = mode;
    d.upper = upper;
    return d;
}
Distribution choice(std::vector<double> values, std::vector<double> weights) {
    Distribution d;
    d.kind = DistributionKind::choice;
    d.values = std::move(values);
    d.weights = std::move(weights);
    return d;
}

Distribution bernoulli(double p) {
    Distribution d;
    d.kind = DistributionKind::bernoulli;
    d.probability = p;
    return d;
}

const double probes[] = {1e-12, 1e-6, 0.001, 0.0227, 0.3, 0.5, 0.7, 0.9773, 0.999, 1 - 1e-6};

}  // namespace

TEST(StudyDistribution, QuantilesAgainstClosedForms) {
    const boost::math::normal_distribution<double> standard;
    for (double u : probes) {
        const double z = boost::math::quantile(standard, u);
        // Boost computes these very expressions; 4 ulp-scale tolerances
        // cover the order of the operations.
        EXPECT_NEAR(normal(10, 2).quantile(u), 10 + 2 * z, 1e-13 * (10 + 2 * std::abs(z)));
        EXPECT_NEAR(uniform(-1, 3).quantile(u), -1 + 4 * u, 1e-15 * 4);
        EXPECT_NEAR(lognormal(5, 0.1).quantile(u), 5 * std::exp(0.1 * z), 1e-13 * 5);
        // Triangular: a + sqrt(u (b - a)(c - a)) below the mode, b - sqrt((1 - u)(b - a)(b - c))
        // above it.
        const double a = 1, c = 2, b = 5;
        const double t = u < (c - a) / (b - a) ? a + std::sqrt(u * (b - a) * (c - a))
                                               : b - std::sqrt((1 - u) * (b - a) * (b - c));
        EXPECT_NEAR(triangular(a, c, b).quantile(u), t, 1e-12);
    }
    // The normal's 97.5th percentile is mean + 1.959963984540054 sigma.
    EXPECT_NEAR(normal(0, 1).quantile(0.975), 1.959963984540054, 1e-14);
}

TEST(StudyDistribution, CdfInvertsQuantile) {
    const Distribution ds[] = {
        normal(10, 2), truncated(0, 1, -1, 2), truncated(0, 1, 3, 5),  truncated(0, 1, -6, -4),
        uniform(2, 3), lognormal(1, 0.3),      triangular(0, 0.25, 1), triangular(0, 0, 1)};
    for (const auto& d : ds) {
        ASSERT_EQ(d.problem(), "");
        for (double u : probes) {
            // Relative 1e-9: the CDF of a quantile near 1 keeps only the
            // digits of 1 - u (about 1e-10 relative at u = 1 - 1e-6).
            EXPECT_NEAR(d.cdf(d.quantile(u)), u, 1e-9 * std::max(u, 1e-3))
                << distribution_name(d.kind) << " u=" << u;
        }
    }
}

TEST(StudyDistribution, TruncatedNormalStaysInItsBounds) {
    for (const auto& d :
         {truncated(0, 1, -0.5, 0.5), truncated(0, 1, 3, 5), truncated(0, 1, -8, -7)})
        for (double u : {1e-16, 1e-9, 0.5, 1 - 1e-9, 1 - 0x1p-53}) {
            const double q = d.quantile(u);
            EXPECT_GE(q, d.lower);
            EXPECT_LE(q, d.upper);
        }
    // Monotone in the mirrored upper tail too.
    const auto d = truncated(0, 1, 3, 5);
    EXPECT_LT(d.quantile(0.2), d.quantile(0.8));
}

TEST(StudyDistribution, SampleMomentsMatchClosedForms) {
    // 2*10^4 draws each. The mean's tolerance is 4 standard errors
    // (sigma / sqrt n); the standard deviation's 4 standard errors of the
    // sample sigma, sigma sqrt((kurtosis - 1) / 4n), with the kurtosis taken
    // as 4 (above every distribution here: normal 3, uniform 1.8, triangular
    // 2.4, lognormal(0.2) 3.7, truncated below 3).
    const int n = 20000;
    const Distribution ds[] = {normal(10, 2),       truncated(1, 2, 0, 3),
                               uniform(-2, 4),      lognormal(3, 0.2),
                               triangular(1, 4, 5), choice({1, 2, 5}, {1, 2, 1})};
    std::uint32_t input = 0;
    for (const auto& d : ds) {
        double sum = 0, sum2 = 0;
        for (int i = 0; i < n; ++i) {
            const double q = d.quantile(case_uniform(9, static_cast<std::uint64_t>(i), input));
            sum += q;
            sum2 += q * q;
        }
        ++input;
        const double mean = sum / n;
        const double sigma = std::sqrt((sum2 - n * mean * mean) / (n - 1));
        const double s = d.expected_sigma();
        EXPECT_NEAR(mean, d.expected_mean(), 4 * s / std::sqrt(n)) << distribution_name(d.kind);
        EXPECT_NEAR(sigma, s, 4 * s * std::sqrt(3.0 / (4 * n))) << distribution_name(d.kind);
    }
}

TEST(StudyDistribution, TruncatedNormalMomentsClosedForm) {
    // Symmetric truncation at +-1 sigma: variance 1 - 2 phi(1) / (2 Phi(1) - 1).
    const double phi1 = std::exp(-0.5) / std::sqrt(2 * M_PI);
    const double mass = std::erf(1 / std::sqrt(2.0));
    const auto d = truncated(0, 1, -1, 1);
    EXPECT_NEAR(d.expected_mean(), 0, 1e-15);
    EXPECT_NEAR(d.expected_sigma(), std::sqrt(1 - 2 * phi1 / mass), 1e-14);
}

TEST(StudyDistribution, ChoiceFollowsItsWeights) {
    const auto d = choice({10, 20, 30}, {1, 0, 3});
    EXPECT_EQ(d.quantile(1e-9), 10);
    EXPECT_EQ(d.quantile(0.2499), 10);
    EXPECT_EQ(d.quantile(0.2501), 30);  // weight 0 is never drawn
    EXPECT_EQ(d.quantile(1 - 0x1p-53), 30);
    const auto equal = choice({1, 2}, {});
    EXPECT_EQ(equal.quantile(0.49), 1);
    EXPECT_EQ(equal.quantile(0.51), 2);
}

TEST(StudyDistribution, InconsistentParametersAreNamed) {
    EXPECT_EQ(normal(0, -1).problem(), "expected sigma > 0, found -1");
    EXPECT_EQ(uniform(3, 1).problem(), "expected lower < upper, found lower 3 and upper 1");
    EXPECT_EQ(truncated(0, 1, 2, 1).problem(), "expected lower < upper, found lower 2 and upper 1");
    EXPECT_EQ(triangular(0, 3, 2).problem(),
              "expected lower <= mode <= upper, found mode 3 outside [0, 2]");
    EXPECT_EQ(lognormal(-1, 0.1).problem(), "expected a median > 0, found -1");
    EXPECT_EQ(choice({1, 2}, {1}).problem(), "expected as many weights as values (2), found 1");
    EXPECT_EQ(choice({1, 2}, {1, -1}).problem(), "expected weights >= 0, found -1");
    EXPECT_EQ(choice({1, 2}, {0, 0}).problem(), "expected a weight > 0, found all 0");
    EXPECT_EQ(truncated(0, 1, 40, 41).problem().substr(0, 36),
              "expected bounds within 30 sigma of t");
}

TEST(StudyDistribution, ApplicationToTheNominal) {
    EXPECT_EQ(apply(Application::absolute, 100, 97), 97);
    EXPECT_EQ(apply(Application::relative, 100, 0.03), 100 * (1 + 0.03));
    EXPECT_EQ(apply(Application::factor, 100, 1.02), 1.02);
}

// A flag's draw: 1 on the top p of (0, 1), so non-decreasing in u; its CDF,
// moments and refusals.
TEST(StudyDistribution, BernoulliIsOneWithItsProbability) {
    const Distribution d = bernoulli(0.05);
    EXPECT_EQ(d.problem(), "");
    EXPECT_EQ(distribution_name(d.kind), "bernoulli");
    double previous = 0;
    for (double u : probes) {
        const double q = d.quantile(u);
        EXPECT_EQ(q, u > 0.95 ? 1 : 0) << u;
        EXPECT_GE(q, previous);
        previous = q;
    }
    EXPECT_EQ(d.quantile(0.9499), 0);
    EXPECT_EQ(d.quantile(0.9501), 1);
    EXPECT_EQ(d.cdf(-0.5), 0);
    EXPECT_EQ(d.cdf(0), 0.95);
    EXPECT_EQ(d.cdf(1), 1);
    EXPECT_EQ(d.expected_mean(), 0.05);
    EXPECT_DOUBLE_EQ(d.expected_sigma(), std::sqrt(0.05 * 0.95));
    for (double u : {1e-300, 0.5, 1 - 0x1p-53}) {
        EXPECT_EQ(bernoulli(0).quantile(u), 0);
        EXPECT_EQ(bernoulli(1).quantile(u), 1);
    }
    EXPECT_EQ(bernoulli(1).problem(), "");
    EXPECT_EQ(bernoulli(1.5).problem(), "expected a probability in [0, 1], found 1.5");
    EXPECT_EQ(bernoulli(-0.1).problem(), "expected a probability in [0, 1], found -0.1");
    EXPECT_EQ(bernoulli(std::nan("")).problem(), "expected a probability in [0, 1], found nan");
}
