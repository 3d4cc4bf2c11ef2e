// The adaptive integrators' error norm (docs/numerics.md, "Error control"):
// per component of the packed state, positions and angles (0-5) against
// atol alone, rates (6-11) against atol + rtol max(|v|, |v'|); Hairer's RMS
// over the components. Positions get no relative part: their origin is
// arbitrary (Z = 6096 m would otherwise allow millimetres of riser stretch).
#pragma once

#include <algorithm>
#include <cmath>

#include "paraload/integrate/state_vector.hpp"

namespace paraload {

class ToleranceNorm {
  public:
    ToleranceNorm(double rtol, double atol) : rtol_(rtol), atol_(atol) {}

    // The tolerance of component i, from its values a and b at both ends.
    double scale(std::size_t i, double a, double b) const {
        return i < 6 ? atol_ : atol_ + rtol_ * std::max(std::fabs(a), std::fabs(b));
    }

    // RMS over components of v_i / scale_i, the scale taken at x and y.
    double operator()(const StateVector& v, const StateVector& x, const StateVector& y) const {
        double sum = 0;
        for (std::size_t i = 0; i < v.size(); ++i) {
            const double r = v[i] / scale(i, x[i], y[i]);
            sum += r * r;
        }
        return std::sqrt(sum / static_cast<double>(v.size()));
    }

  private:
    double rtol_, atol_;
};

}  // namespace paraload
