// Sampling of a study's uniforms: case i's uniform for each input is a pure
// function of (seed, N, i, input), in constant memory whatever N.
//
// Monte Carlo: u = case_uniform(seed, i, input).
// Latin hypercube: u = (pi(i) + case_uniform(seed, i, input)) / N, where pi
// is a keyed pseudo-random permutation of [0, N) (KeyedPermutation), one per
// input, so every stratum [k/N, (k+1)/N) of every input is used by exactly
// one case.
// Correlations: a Gaussian copula on the uniforms of the inputs it names
// (z = Phi^-1(u), z' = L z with L L^T the normal correlation, u' = Phi(z')).
// The matrix given is of Spearman rank correlations, which the marginals'
// quantile functions preserve; the normal correlation is 2 sin(pi rho / 6).
// After the copula the correlated inputs are no longer exactly stratified.
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace paraload::study {

enum class Sampling { monte_carlo, latin_hypercube };

std::string_view sampling_name(Sampling s);  // "mc", "lhs"
std::optional<Sampling> sampling_from_name(std::string_view name);

// A pseudo-random permutation of [0, n) keyed by (seed, stream): a balanced
// Feistel network on the smallest even number of bits covering n (six
// rounds, each a Philox4x32-10 of the half under the seed), restricted to
// [0, n) by cycle walking (fewer than four steps on average, since the
// network's domain is below 4n).
class KeyedPermutation {
  public:
    KeyedPermutation(std::uint64_t seed, std::uint32_t stream, std::uint64_t n);
    std::uint64_t operator()(std::uint64_t index) const;
    std::uint64_t size() const { return n_; }

  private:
    std::uint64_t network(std::uint64_t x) const;
    std::uint64_t seed_;
    std::uint32_t stream_;
    std::uint64_t n_;
    unsigned half_bits_;
};

struct Correlation {
    std::vector<std::size_t> inputs;   // the inputs (indices into the study's) it correlates
    Eigen::MatrixXd rank_correlation;  // Spearman, inputs.size() square
};

// "" when `rank_correlation` can be a copula's: square, symmetric, ones on
// the diagonal, entries in [-1, 1], and positive definite after conversion
// to the normal correlation; else the message (`expected ..., found ...`).
std::string correlation_problem(const Eigen::MatrixXd& rank_correlation);

class Sampler {
  public:
    // Throws std::invalid_argument with correlation_problem()'s message.
    Sampler(std::uint64_t seed, std::uint64_t case_count, std::size_t input_count,
            Sampling sampling, std::optional<Correlation> correlation = std::nullopt);
    // Case i's uniform for each input, in (0, 1); out.size() == input_count.
    void uniforms(std::uint64_t case_index, std::span<double> out) const;
    std::size_t input_count() const { return input_count_; }
    std::uint64_t case_count() const { return case_count_; }

  private:
    std::uint64_t seed_, case_count_;
    std::size_t input_count_;
    Sampling sampling_;
    std::vector<KeyedPermutation> strata_;
    std::optional<Correlation> correlation_;
    Eigen::MatrixXd cholesky_;  // of the normal correlation
};

}  // namespace paraload::study
