// Philox4x32-10, the counter-based generator of Salmon, Moraes, Dror and
// Shaw, "Parallel random numbers: as easy as 1, 2, 3" (SC11, 2011), as in
// D. E. Shaw Research's Random123 library. Hand-written because neither
// Boost 1.74 nor the C++ standard has a counter-based generator, and a study
// needs one: case i's draws are a pure function of (seed, i, input), so the
// results do not depend on threads, ranks, scheduling or resumption.
// Checked against Random123's published known-answer vectors
// (tests/unit/study_random_test.cpp).
#pragma once

#include <array>
#include <cstdint>

namespace paraload::study {

using PhiloxCounter = std::array<std::uint32_t, 4>;
using PhiloxKey = std::array<std::uint32_t, 2>;

namespace detail {
inline constexpr std::uint32_t philox_m0 = 0xD2511F53u;
inline constexpr std::uint32_t philox_m1 = 0xCD9E8D57u;
inline constexpr std::uint32_t philox_w0 = 0x9E3779B9u;  // golden ratio
inline constexpr std::uint32_t philox_w1 = 0xBB67AE85u;  // sqrt(3) - 1

constexpr PhiloxCounter philox_round(const PhiloxCounter& c, const PhiloxKey& k) {
    const std::uint64_t p0 = std::uint64_t{philox_m0} * c[0];
    const std::uint64_t p1 = std::uint64_t{philox_m1} * c[2];
    const auto hi0 = static_cast<std::uint32_t>(p0 >> 32);
    const auto lo0 = static_cast<std::uint32_t>(p0);
    const auto hi1 = static_cast<std::uint32_t>(p1 >> 32);
    const auto lo1 = static_cast<std::uint32_t>(p1);
    return {hi1 ^ c[1] ^ k[0], lo1, hi0 ^ c[3] ^ k[1], lo0};
}
}  // namespace detail

// The ten-round bijection of the 128-bit counter under the 64-bit key.
constexpr PhiloxCounter philox4x32_10(PhiloxCounter counter, PhiloxKey key) {
    for (int round = 0; round < 10; ++round) {
        if (round > 0) {
            key[0] += detail::philox_w0;
            key[1] += detail::philox_w1;
        }
        counter = detail::philox_round(counter, key);
    }
    return counter;
}

// 53 random bits (the top ones of `bits`) as a double in the open interval
// (0, 1): k / 2^53, with k = 0 replaced by 2^-54 (half the spacing), so that
// a quantile function never sees 0 or 1. (k + 1/2) / 2^53 would be the
// symmetric choice, but above 1/2 it is not representable and rounds up to 1
// at the top.
constexpr double open_unit_interval(std::uint64_t bits) {
    const std::uint64_t k = bits >> 11;
    if (k == 0) return 0x1p-54;
    return static_cast<double>(k) * 0x1p-53;
}

}  // namespace paraload::study
