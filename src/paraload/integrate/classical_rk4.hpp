// Classical fourth-order Runge-Kutta for any state type: Boost.Odeint's
// runge_kutta4, whose default algebra takes std::array<double, N> and
// std::vector<double> (resized to the state on first use) as they are.
// Rk4Stepper is the current model's instantiation (what the fixed-step run
// steps the pure right-hand side with); the 1973 listing's own in-place
// step is legacy_rk4_1973.hpp.
#pragma once

#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>

#include "paraload/integrate/state_vector.hpp"

namespace paraload {

template <typename S>
using BasicRk4Stepper = boost::numeric::odeint::runge_kutta4<S>;

using Rk4Stepper = BasicRk4Stepper<StateVector>;

}  // namespace paraload
