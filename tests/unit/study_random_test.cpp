#include <gtest/gtest.h>

#include <cmath>

#include "paraload/study/philox.hpp"
#include "paraload/study/random_stream.hpp"

using namespace paraload::study;

// Random123's known-answer vectors (tests/kat_vectors, the three
// "philox4x32 10" lines: counter, key, expected output). Together they pin
// the multipliers, the Weyl constants, the order of key bumps and rounds,
// the word permutation and the number of rounds.
TEST(StudyPhilox, KnownAnswerVectors) {
    struct Vector {
        PhiloxCounter counter;
        PhiloxKey key;
        PhiloxCounter expected;
    };
    const Vector vectors[] = {
        {{0, 0, 0, 0}, {0, 0}, {0x6627e8d5, 0xe169c58d, 0xbc57ac4c, 0x9b00dbd8}},
        {{0xffffffff, 0xffffffff, 0xffffffff, 0xffffffff},
         {0xffffffff, 0xffffffff},
         {0x408f276d, 0x41c83b0e, 0xa20bc7c6, 0x6d5451fd}},
        {{0x243f6a88, 0x85a308d3, 0x13198a2e, 0x03707344},
         {0xa4093822, 0x299f31d0},
         {0xd16cfe09, 0x94fdcceb, 0x5001e420, 0x24126ea1}},
    };
    for (const auto& v : vectors) EXPECT_EQ(philox4x32_10(v.counter, v.key), v.expected);
    // constexpr: usable at compile time.
    static_assert(philox4x32_10({0, 0, 0, 0}, {0, 0})[0] == 0x6627e8d5u);
}

TEST(StudyPhilox, OpenUnitIntervalEnds) {
    EXPECT_EQ(open_unit_interval(0), 0x1p-54);
    EXPECT_GT(open_unit_interval(0), 0.0);
    EXPECT_EQ(open_unit_interval(~std::uint64_t{0}), 1 - 0x1p-53);
    EXPECT_LT(open_unit_interval(~std::uint64_t{0}), 1.0);
    // The 53 top bits count: the lowest of them is one spacing.
    EXPECT_EQ(open_unit_interval(std::uint64_t{1} << 11), 0x1p-53);
    EXPECT_EQ(open_unit_interval(std::uint64_t{1} << 63), 0.5);
    // The 11 bits below are not used.
    EXPECT_EQ(open_unit_interval((std::uint64_t{1} << 63) | 0x7ff), 0.5);
}

TEST(StudyRandomStream, PureFunctionOfItsKey) {
    const double a = case_uniform(42, 7, 3, 0);
    EXPECT_EQ(case_uniform(42, 7, 3, 0), a);
    EXPECT_NE(case_uniform(43, 7, 3, 0), a);
    EXPECT_NE(case_uniform(42, 8, 3, 0), a);
    EXPECT_NE(case_uniform(42, 7, 4, 0), a);
    EXPECT_NE(case_uniform(42, 7, 3, 1), a);
    // Indices above 2^32 use the counter's second word.
    EXPECT_NE(case_uniform(42, 7 + (std::uint64_t{1} << 32), 3, 0), a);
}

TEST(StudyRandomStream, MeanAndVarianceOfUniforms) {
    // 10^5 draws: the mean's standard error is 1/sqrt(12 n) = 9.1e-4, the
    // variance's sqrt(1/180 n) = 2.4e-4 (the uniform's fourth moment); four
    // standard errors each.
    const int n = 100000;
    double sum = 0, sum2 = 0;
    for (int i = 0; i < n; ++i) {
        const double u = case_uniform(1, static_cast<std::uint64_t>(i), 0);
        ASSERT_GT(u, 0.0);
        ASSERT_LT(u, 1.0);
        sum += u;
        sum2 += u * u;
    }
    const double mean = sum / n, var = sum2 / n - mean * mean;
    EXPECT_NEAR(mean, 0.5, 4 / std::sqrt(12.0 * n));
    EXPECT_NEAR(var, 1.0 / 12, 4 / std::sqrt(180.0 * n));
}
