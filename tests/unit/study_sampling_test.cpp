#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "paraload/study/sampling.hpp"
#include "paraload/study/statistics.hpp"

using namespace paraload::study;

namespace {

// Kolmogorov-Smirnov distance of a sample from the uniform on (0, 1).
double ks_uniform(std::vector<double> u) {
    std::sort(u.begin(), u.end());
    const double n = static_cast<double>(u.size());
    double d = 0;
    for (std::size_t i = 0; i < u.size(); ++i)
        d = std::max(
            {d, (static_cast<double>(i) + 1) / n - u[i], u[i] - static_cast<double>(i) / n});
    return d;
}

// The 1 % critical value of the KS distance for large n.
double ks_critical(std::size_t n) {
    return 1.63 / std::sqrt(static_cast<double>(n));
}

}  // namespace

TEST(StudyKeyedPermutation, IsABijectionForEverySize) {
    for (std::uint64_t n : {1, 2, 3, 5, 7, 16, 100, 1000, 1023, 1024, 1025, 4097, 65536, 100003}) {
        const KeyedPermutation p(12345, 2, n);
        std::vector<bool> seen(n, false);
        for (std::uint64_t i = 0; i < n; ++i) {
            const std::uint64_t k = p(i);
            ASSERT_LT(k, n);
            ASSERT_FALSE(seen[k]) << "n=" << n << " index " << i;
            seen[k] = true;
        }
    }
}

TEST(StudyKeyedPermutation, DependsOnSeedAndStream) {
    const std::uint64_t n = 1000;
    const KeyedPermutation a(1, 0, n), b(1, 1, n), c(2, 0, n), a2(1, 0, n);
    int same_stream = 0, same_seed = 0, fixed = 0;
    for (std::uint64_t i = 0; i < n; ++i) {
        EXPECT_EQ(a(i), a2(i));
        same_stream += a(i) == b(i);
        same_seed += a(i) == c(i);
        fixed += a(i) == i;
    }
    // A random permutation agrees with another in ~1 place (Poisson(1)):
    // 10 is beyond its 1e-7 tail.
    EXPECT_LT(same_stream, 10);
    EXPECT_LT(same_seed, 10);
    EXPECT_LT(fixed, 10);
}

TEST(StudyLatinHypercube, EachStratumUsedExactlyOnce) {
    for (std::uint64_t n : {1, 10, 97, 1000, 1024, 3001}) {
        const std::size_t inputs = 3;
        const Sampler s(7, n, inputs, Sampling::latin_hypercube);
        std::vector<std::vector<int>> used(inputs, std::vector<int>(n, 0));
        std::vector<double> u(inputs);
        for (std::uint64_t i = 0; i < n; ++i) {
            s.uniforms(i, u);
            for (std::size_t j = 0; j < inputs; ++j) {
                ASSERT_GT(u[j], 0.0);
                ASSERT_LT(u[j], 1.0);
                const auto k =
                    static_cast<std::uint64_t>(std::floor(u[j] * static_cast<double>(n)));
                ASSERT_LT(k, n);
                ++used[j][k];
            }
        }
        for (std::size_t j = 0; j < inputs; ++j)
            EXPECT_EQ(std::count(used[j].begin(), used[j].end(), 1), static_cast<long>(n))
                << "n=" << n << " input " << j;
    }
}

TEST(StudySampler, MarginalsAreUniform) {
    const std::uint64_t n = 20000;
    for (auto sampling : {Sampling::monte_carlo, Sampling::latin_hypercube}) {
        const Sampler s(3, n, 2, sampling);
        std::vector<double> a, b, u(2);
        for (std::uint64_t i = 0; i < n; ++i) {
            s.uniforms(i, u);
            a.push_back(u[0]);
            b.push_back(u[1]);
        }
        EXPECT_LT(ks_uniform(a), ks_critical(n));
        EXPECT_LT(ks_uniform(b), ks_critical(n));
        // Independent inputs: rank correlation within 4 standard errors
        // (1 / sqrt(n - 1)) of 0.
        EXPECT_NEAR(spearman(a, b), 0, 4 / std::sqrt(n - 1.0));
    }
}

TEST(StudySampler, CaseDrawsDoNotDependOnOrder) {
    const Sampler s(11, 500, 4, Sampling::latin_hypercube);
    std::vector<std::vector<double>> forward(500, std::vector<double>(4));
    for (std::uint64_t i = 0; i < 500; ++i) s.uniforms(i, forward[i]);
    std::vector<double> u(4);
    for (std::uint64_t i = 500; i-- > 0;) {
        s.uniforms(i, u);
        EXPECT_EQ(u, forward[i]);
    }
}

TEST(StudyCopula, RankCorrelationsAsRequested) {
    Eigen::MatrixXd r(3, 3);
    r << 1, 0.6, -0.3, 0.6, 1, 0.1, -0.3, 0.1, 1;
    const std::uint64_t n = 20000;
    for (auto sampling : {Sampling::monte_carlo, Sampling::latin_hypercube}) {
        // Input 1 is left independent; inputs 0, 2, 3 are correlated.
        const Sampler s(5, n, 4, sampling, Correlation{{0, 2, 3}, r});
        std::vector<std::vector<double>> cols(4);
        std::vector<double> u(4);
        for (std::uint64_t i = 0; i < n; ++i) {
            s.uniforms(i, u);
            for (int j = 0; j < 4; ++j) cols[j].push_back(u[j]);
        }
        // The standard error of a sample Spearman correlation is below
        // 1 / sqrt(n - 1) = 0.0071: four of them.
        const double tol = 4 / std::sqrt(n - 1.0);
        EXPECT_NEAR(spearman(cols[0], cols[2]), 0.6, tol);
        EXPECT_NEAR(spearman(cols[0], cols[3]), -0.3, tol);
        EXPECT_NEAR(spearman(cols[2], cols[3]), 0.1, tol);
        EXPECT_NEAR(spearman(cols[0], cols[1]), 0, tol);
        for (const auto& c : cols) EXPECT_LT(ks_uniform(c), ks_critical(n));
    }
}

TEST(StudyCopula, NonPositiveDefiniteMatrixRefused) {
    Eigen::MatrixXd r(3, 3);
    r << 1, 0.9, -0.9, 0.9, 1, 0.9, -0.9, 0.9, 1;
    EXPECT_NE(correlation_problem(r).find("positive definite"), std::string::npos);
    try {
        Sampler(1, 10, 3, Sampling::monte_carlo, Correlation{{0, 1, 2}, r});
        FAIL() << "accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("positive definite"), std::string::npos);
    }
    Eigen::MatrixXd asym(2, 2);
    asym << 1, 0.5, 0.4, 1;
    EXPECT_NE(correlation_problem(asym).find("symmetric"), std::string::npos);
    Eigen::MatrixXd diag(2, 2);
    diag << 1, 0.5, 0.5, 2;
    EXPECT_EQ(correlation_problem(diag), "expected 1 on the diagonal, found 2 in row 2");
    Eigen::MatrixXd big(2, 2);
    big << 1, 1.5, 1.5, 1;
    EXPECT_NE(correlation_problem(big).find("[-1, 1]"), std::string::npos);
}
