#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "paraload/study/statistics.hpp"

using namespace paraload::study;

TEST(StudyStatistics, SummaryOfKnownValues) {
    const std::vector<double> v = {
        1, 2, 3, 4, 5, 6, 7, 8, 9, 10, std::numeric_limits<double>::quiet_NaN()};
    const auto s = summarize(v);
    EXPECT_EQ(s.count, 10u);
    EXPECT_DOUBLE_EQ(s.mean, 5.5);
    EXPECT_DOUBLE_EQ(s.sigma, std::sqrt(55.0 / 6));  // sum (i - 5.5)^2 = 82.5, / 9
    EXPECT_EQ(s.min, 1);
    EXPECT_EQ(s.max, 10);
    EXPECT_EQ(summarize(std::vector<double>{}).count, 0u);
}

TEST(StudyStatistics, PercentileDefinitionSeven) {
    const std::vector<double> v = {1, 2, 3, 4};
    EXPECT_EQ(percentile(v, 0), 1);
    EXPECT_EQ(percentile(v, 1), 4);
    EXPECT_DOUBLE_EQ(percentile(v, 0.5), 2.5);
    EXPECT_DOUBLE_EQ(percentile(v, 0.9), 3.7);  // h = 2.7
    EXPECT_EQ(percentile(std::vector<double>{7}, 0.99865), 7);
}

TEST(StudyStatistics, UpperBoundRanksFromBinomialTables) {
    // Median of 10 at 95 %: P(B(10, 1/2) <= 7) = 968/1024 = 0.9453 < 0.95,
    // P(B <= 8) = 1013/1024 = 0.9893: the 9th value.
    EXPECT_EQ(upper_bound_rank(10, 0.5, 0.95), 9u);
    // At 90 %: P(B <= 7) = 0.9453 >= 0.90, P(B <= 6) = 848/1024 = 0.828.
    EXPECT_EQ(upper_bound_rank(10, 0.5, 0.90), 8u);
    // Wilks: the largest of 59 bounds the 95th percentile at 95 %
    // (1 - 0.95^59 = 0.9515), of 58 it does not (0.9490).
    EXPECT_EQ(upper_bound_rank(59, 0.95, 0.95), 59u);
    EXPECT_FALSE(upper_bound_rank(58, 0.95, 0.95).has_value());
    // Wilks's second order: the second largest of 93 (0.95002), not of 92 (0.94786).
    EXPECT_EQ(upper_bound_rank(93, 0.95, 0.95), 92u);
    EXPECT_EQ(upper_bound_rank(92, 0.95, 0.95), 92u);
    // Third order: P(B(124, 0.95) <= 121) = 0.9505, P(B <= 120) = 0.8723.
    EXPECT_EQ(upper_bound_rank(124, 0.95, 0.95), 122u);
}

TEST(StudyStatistics, LowerBoundMirrorsTheUpper) {
    // For a continuous distribution the lower bound on x_p is the mirror of
    // the upper bound on x_(1-p).
    for (std::size_t n : {10u, 59u, 100u, 1000u})
        for (double p : {0.05, 0.1, 0.5})
            for (double c : {0.9, 0.95}) {
                const auto up = upper_bound_rank(n, 1 - p, c);
                const auto low = lower_bound_rank(n, p, c);
                ASSERT_EQ(up.has_value(), low.has_value());
                if (up) {
                    EXPECT_EQ(*low, n + 1 - *up) << n << " " << p << " " << c;
                }
            }
    EXPECT_EQ(lower_bound_rank(10, 0.5, 0.95), 2u);
}

TEST(StudyStatistics, CasesNeededForADesignLoad) {
    // 1 - p^n >= c: ln(0.1) / ln(0.99865) = 1704.47, so 1 705 cases.
    const double p = 0.99865, c = 0.90;
    const std::size_t n = cases_needed(p, c);
    EXPECT_EQ(n, 1705u);
    EXPECT_GE(1 - std::pow(p, n), c);
    EXPECT_LT(1 - std::pow(p, n - 1), c);
    EXPECT_EQ(upper_bound_rank(n, p, c), n);
    EXPECT_FALSE(upper_bound_rank(n - 1, p, c).has_value());
    EXPECT_EQ(cases_needed(0.95, 0.95), 59u);
    EXPECT_EQ(cases_needed(0.99, 0.95), 299u);  // ln 0.05 / ln 0.99 = 298.07
}

TEST(StudyStatistics, SpearmanClosedFormsAndTies) {
    EXPECT_EQ(average_ranks(std::vector<double>{3, 1, 2, 2}),
              (std::vector<double>{4, 1, 2.5, 2.5}));
    const std::vector<double> x = {1, 2, 3, 4, 5};
    EXPECT_DOUBLE_EQ(spearman(x, std::vector<double>{10, 20, 30, 40, 50}), 1);
    EXPECT_DOUBLE_EQ(spearman(x, std::vector<double>{5, 4, 3, 2, 1}), -1);
    // Without ties: 1 - 6 sum d^2 / (n (n^2 - 1)); d = (1, -1, 0, 1, -1), sum 4.
    EXPECT_DOUBLE_EQ(spearman(x, std::vector<double>{2, 1, 3, 5, 4}), 1 - 6.0 * 4 / (5 * 24));
    // With ties, Pearson's of the average ranks: x ranks 1, 2.5, 2.5, 4; y 1..4.
    // Centred: (-1.5, 0, 0, 1.5) and (-1.5, -0.5, 0.5, 1.5): 4.5 / sqrt(4.5 * 5).
    EXPECT_DOUBLE_EQ(spearman(std::vector<double>{1, 2, 2, 3}, std::vector<double>{1, 2, 3, 4}),
                     4.5 / std::sqrt(4.5 * 5));
    EXPECT_TRUE(std::isnan(spearman(std::vector<double>{1, 1}, std::vector<double>{1, 2})));
}

TEST(StudyStatistics, PercentileEstimateWithBounds) {
    std::vector<double> v;
    for (int i = 1; i <= 10; ++i) v.push_back(10.0 * i);
    const auto median = estimate_percentile(v, 0.5, 0.95);
    EXPECT_EQ(median.value, 55);
    EXPECT_EQ(median.upper, 90.0);  // the 9th of 10 (binomial table above)
    EXPECT_EQ(median.lower, 20.0);  // the 2nd
    const auto design = estimate_percentile(v, 0.99865, 0.9);
    EXPECT_FALSE(design.upper.has_value());  // 10 cases are far too few
    EXPECT_EQ(design.cases_needed, 1705u);
    EXPECT_EQ(design.lower, 100.0);  // P(X(10) <= x_p) = P(B = 10) = p^10 = 0.987
}
