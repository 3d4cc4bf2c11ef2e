#include "paraload/study/sampling.hpp"

#include <boost/math/distributions/normal.hpp>
#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "paraload/study/random_stream.hpp"

namespace paraload::study {

namespace {

constexpr int feistel_rounds = 6;

std::string number(double v) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

double into_open_interval(double u) {
    if (!(u > 0)) return std::numeric_limits<double>::min();
    if (!(u < 1)) return std::nextafter(1.0, 0.0);
    return u;
}

Eigen::MatrixXd normal_correlation(const Eigen::MatrixXd& rank) {
    Eigen::MatrixXd r = rank;
    for (Eigen::Index i = 0; i < r.rows(); ++i)
        for (Eigen::Index j = 0; j < r.cols(); ++j)
            r(i, j) = i == j ? 1.0 : 2 * std::sin(std::numbers::pi * rank(i, j) / 6);
    return r;
}

}  // namespace

std::string_view sampling_name(Sampling s) {
    return s == Sampling::monte_carlo ? "mc" : "lhs";
}

std::optional<Sampling> sampling_from_name(std::string_view name) {
    if (name == "mc") return Sampling::monte_carlo;
    if (name == "lhs") return Sampling::latin_hypercube;
    return std::nullopt;
}

KeyedPermutation::KeyedPermutation(std::uint64_t seed, std::uint32_t stream, std::uint64_t n)
    : seed_(seed), stream_(stream), n_(n), half_bits_(1) {
    if (n == 0) throw std::invalid_argument("a permutation of no elements");
    while (half_bits_ < 32 && (std::uint64_t{1} << (2 * half_bits_)) < n) ++half_bits_;
}

std::uint64_t KeyedPermutation::network(std::uint64_t x) const {
    const std::uint64_t mask = (std::uint64_t{1} << half_bits_) - 1;
    std::uint64_t left = (x >> half_bits_) & mask, right = x & mask;
    for (int round = 0; round < feistel_rounds; ++round) {
        const PhiloxCounter counter{static_cast<std::uint32_t>(right), stream_, half_bits_,
                                    permutation_counter_tag | static_cast<std::uint32_t>(round)};
        const std::uint64_t f = philox4x32_10(counter, philox_key(seed_))[0] & mask;
        const std::uint64_t next = left ^ f;
        left = right;
        right = next;
    }
    return (left << half_bits_) | right;
}

std::uint64_t KeyedPermutation::operator()(std::uint64_t index) const {
    if (index >= n_) throw std::out_of_range("permutation index out of range");
    std::uint64_t x = network(index);
    while (x >= n_) x = network(x);
    return x;
}

std::string correlation_problem(const Eigen::MatrixXd& m) {
    if (m.rows() != m.cols() || m.rows() < 2)
        return "expected a square matrix of at least 2 rows, found " + std::to_string(m.rows()) +
               " x " + std::to_string(m.cols());
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
        if (m(i, i) != 1)
            return "expected 1 on the diagonal, found " + number(m(i, i)) + " in row " +
                   std::to_string(i + 1);
        for (Eigen::Index j = 0; j < m.cols(); ++j) {
            if (!(std::abs(m(i, j)) <= 1))
                return "expected correlations in [-1, 1], found " + number(m(i, j)) + " in row " +
                       std::to_string(i + 1);
            if (m(i, j) != m(j, i))
                return "expected a symmetric matrix, found " + number(m(i, j)) + " in row " +
                       std::to_string(i + 1) + " and " + number(m(j, i)) + " in row " +
                       std::to_string(j + 1);
        }
    }
    const Eigen::LLT<Eigen::MatrixXd> llt(normal_correlation(m));
    if (llt.info() != Eigen::Success)
        return "expected a positive definite correlation matrix, found one that is not (no "
               "joint distribution has these correlations)";
    return "";
}

Sampler::Sampler(std::uint64_t seed, std::uint64_t case_count, std::size_t input_count,
                 Sampling sampling, std::optional<Correlation> correlation)
    : seed_(seed),
      case_count_(case_count),
      input_count_(input_count),
      sampling_(sampling),
      correlation_(std::move(correlation)) {
    if (case_count == 0) throw std::invalid_argument("a study of no cases");
    if (sampling_ == Sampling::latin_hypercube)
        for (std::size_t j = 0; j < input_count; ++j)
            strata_.emplace_back(seed, static_cast<std::uint32_t>(j), case_count);
    if (correlation_) {
        const auto& c = *correlation_;
        if (static_cast<Eigen::Index>(c.inputs.size()) != c.rank_correlation.rows())
            throw std::invalid_argument("the correlation names " + std::to_string(c.inputs.size()) +
                                        " inputs for a " +
                                        std::to_string(c.rank_correlation.rows()) + "-row matrix");
        for (std::size_t k : c.inputs)
            if (k >= input_count) throw std::invalid_argument("a correlated input out of range");
        const std::string problem = correlation_problem(c.rank_correlation);
        if (!problem.empty()) throw std::invalid_argument(problem);
        cholesky_ = Eigen::LLT<Eigen::MatrixXd>(normal_correlation(c.rank_correlation)).matrixL();
    }
}

void Sampler::uniforms(std::uint64_t i, std::span<double> out) const {
    if (out.size() != input_count_) throw std::invalid_argument("wrong number of inputs");
    if (i >= case_count_) throw std::out_of_range("case index out of range");
    for (std::size_t j = 0; j < input_count_; ++j) {
        const double u = case_uniform(seed_, i, static_cast<std::uint32_t>(j));
        if (sampling_ == Sampling::monte_carlo) {
            out[j] = u;
        } else {
            const double stratum = static_cast<double>(strata_[j](i));
            out[j] = into_open_interval((stratum + u) / static_cast<double>(case_count_));
        }
    }
    if (!correlation_) return;
    const boost::math::normal_distribution<double> standard;
    const auto& idx = correlation_->inputs;
    Eigen::VectorXd z(static_cast<Eigen::Index>(idx.size()));
    for (std::size_t k = 0; k < idx.size(); ++k)
        z(static_cast<Eigen::Index>(k)) = boost::math::quantile(standard, out[idx[k]]);
    const Eigen::VectorXd correlated = cholesky_ * z;
    for (std::size_t k = 0; k < idx.size(); ++k) {
        const double zk = correlated(static_cast<Eigen::Index>(k));
        out[idx[k]] = into_open_interval(0.5 * std::erfc(-zk / std::numbers::sqrt2));
    }
}

}  // namespace paraload::study
