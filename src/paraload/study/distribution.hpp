// The distributions a dispersed input is drawn from, each drawn by its
// quantile function from a uniform in (0, 1): Latin hypercube sampling and
// the Gaussian copula (sampling.hpp) then work on the uniforms alone.
//
// A distribution is of the drawn quantity q, its parameters in q's units:
// the input's own (SI) when the input is dispersed absolutely, fractions of
// the nominal when relatively (value = nominal * (1 + q)), a pure number
// when q is a factor on a whole table. Parameters left unset default to the
// nominal (absolute), 0 (relative) or 1 (factor); see resolve().
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace paraload::study {

enum class DistributionKind {
    normal,
    truncated_normal,
    uniform,
    lognormal,
    triangular,
    choice,
    bernoulli,  // a flag's draw: 1 (true) with the probability, else 0
};

// How the drawn quantity becomes the input's value.
enum class Application {
    absolute,  // the value itself
    relative,  // nominal * (1 + q)
    factor,    // every value of a table times q
};

std::string_view distribution_name(DistributionKind k);  // "truncated_normal"
std::string_view application_name(Application a);        // "relative"

struct Distribution {
    DistributionKind kind = DistributionKind::normal;
    // normal, truncated_normal: mean and sigma; truncated_normal also lower
    // and upper. uniform: lower, upper. lognormal: median and log_sigma (the
    // standard deviation of ln q). triangular: lower, mode, upper. choice:
    // values and weights (all weights 1 when empty). bernoulli: probability
    // (of 1).
    double mean = 0, sigma = 0;
    double lower = 0, upper = 0, mode = 0;
    double median = 0, log_sigma = 0;
    std::vector<double> values, weights;
    double probability = 0;

    // q for the uniform u in (0, 1). The parameters must be valid(); the
    // result is finite for every u in (0, 1).
    double quantile(double u) const;
    // P(Q <= q) (choice: of the discrete distribution).
    double cdf(double q) const;
    // Closed-form mean and standard deviation of q.
    double expected_mean() const;
    double expected_sigma() const;
    // "" when the parameters are consistent, else `expected ..., found ...`.
    std::string problem() const;
};

// The input's value for the drawn quantity q.
double apply(Application a, double nominal, double q);

}  // namespace paraload::study
