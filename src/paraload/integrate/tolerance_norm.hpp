// The adaptive integrators' error norm (docs/numerics.md, "State layout and
// error norm"): per component of the state, a position against
// atol * scale alone, a rate against atol * scale + rtol max(|v|, |v'|);
// Hairer's RMS over the components. Positions get no relative part: their
// origin is arbitrary (Z = 6096 m would otherwise allow millimetres of
// riser stretch). Which component is which, and its scale, is the state's
// StateLayout (math/state_layout.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "paraload/integrate/state_traits.hpp"
#include "paraload/math/state_layout.hpp"

namespace paraload {

template <typename S>
class BasicToleranceNorm {
  public:
    using Traits = StateTraits<S>;

    // Throws std::invalid_argument when a fixed-size state's size is not
    // the layout's.
    BasicToleranceNorm(double rtol, double atol, const StateLayout& layout)
        : rtol_(rtol),
          absolute_(Traits::template array<double>(layout.size(), 0.)),
          relative_(Traits::template array<unsigned char>(layout.size(), 0)) {
        if (absolute_.size() != layout.size())
            throw std::invalid_argument(
                "tolerance norm: a state of " + std::to_string(absolute_.size()) +
                " components against a layout of " + std::to_string(layout.size()));
        for (std::size_t i = 0; i < layout.size(); ++i) {
            absolute_[i] = atol * layout[i].scale;
            relative_[i] = layout[i].kind == StateKind::rate;
        }
    }

    std::size_t size() const { return absolute_.size(); }

    // The tolerance of component i, from its values a and b at both ends.
    double scale(std::size_t i, double a, double b) const {
        return relative_[i] ? absolute_[i] + rtol_ * std::max(std::fabs(a), std::fabs(b))
                            : absolute_[i];
    }

    // RMS over components of v_i / scale_i, the scale taken at x and y.
    double operator()(const S& v, const S& x, const S& y) const {
        double sum = 0;
        for (std::size_t i = 0; i < v.size(); ++i) {
            const double r = v[i] / scale(i, x[i], y[i]);
            sum += r * r;
        }
        return std::sqrt(sum / static_cast<double>(v.size()));
    }

  private:
    double rtol_;
    typename Traits::template Array<double> absolute_;
    typename Traits::template Array<unsigned char> relative_;
};

}  // namespace paraload
