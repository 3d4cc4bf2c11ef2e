// The study's random numbers: uniform draw d of input j in case i is
// Philox4x32-10 of the counter (i low, i high, j, d/2) under the key
// (seed low, seed high), two doubles from each output. Nothing is carried
// from one case to the next, so any case can be drawn alone, in any order,
// on any thread or rank.
#pragma once

#include <cstdint>

#include "paraload/study/philox.hpp"

namespace paraload::study {

// Counter word 3 of a draw is below 2^31; the sampling's keyed permutations
// (sampling.hpp) use the words with the top bit set, so the two never share
// a counter.
inline constexpr std::uint32_t permutation_counter_tag = 0x80000000u;

constexpr PhiloxKey philox_key(std::uint64_t seed) {
    return {static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32)};
}

// Uniform draw `draw` (< 2^32) of input `input` in case `case_index`, in (0, 1).
constexpr double case_uniform(std::uint64_t seed, std::uint64_t case_index, std::uint32_t input,
                              std::uint32_t draw = 0) {
    const PhiloxCounter counter{static_cast<std::uint32_t>(case_index),
                                static_cast<std::uint32_t>(case_index >> 32), input, draw / 2};
    const PhiloxCounter out = philox4x32_10(counter, philox_key(seed));
    const std::size_t w = 2 * (draw % 2);
    return open_unit_interval((std::uint64_t{out[w]} << 32) | out[w + 1]);
}

}  // namespace paraload::study
