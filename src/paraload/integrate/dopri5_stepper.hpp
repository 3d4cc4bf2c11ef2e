// Dormand-Prince 5(4) steps with error control and dense output.
//
// The tableau, the embedded error estimate and the continuous extension
// (Hairer, Norsett & Wanner, Solving ODEs I, II.5-II.6) are Boost.Odeint's
// `runge_kutta_dopri5`. The loop around it is paraload's, because the run
// needs what Odeint's controlled and dense-output steppers do not give: a
// step that ends exactly at a given time (a table breakpoint, a located
// event, TTT) without a long step behind it, the count of rejected steps,
// and an error norm that treats positions (measured from an arbitrary
// origin) and rates differently. The step-size controller is Hairer's
// DOPRI5 PI controller (safety 0.9, factors 0.2-10) with the RMS norm its
// constants were tuned for, and beta = 0.08, the upper end of the range
// Hairer suggests: on the descent the step is held by the stability of a
// damped swing mode (docs/numerics.md), where beta = 0.04 rejects one step
// in five and 0.08 one in a hundred.
//
// Generic in the state S (integrate/state_traits.hpp: std::array<double, N>
// or std::vector<double>), with the state's layout for the error norm;
// Dopri5Stepper at the end is the current model's instantiation.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>

#include "paraload/integrate/state_traits.hpp"
#include "paraload/integrate/state_vector.hpp"
#include "paraload/integrate/tolerance_norm.hpp"

namespace paraload {

template <typename S>
class BasicDopri5Stepper {
  public:
    using State = S;
    static constexpr int kOrder = 5;

    // States of layout.size() components (std::invalid_argument for a
    // fixed size that is not the layout's).
    BasicDopri5Stepper(double rtol, double atol, const StateLayout& layout)
        : norm_(rtol, atol, layout) {}

    // The tolerance of component i (StateLayout: a position's is absolute).
    double scale(std::size_t i, double a, double b) const { return norm_.scale(i, a, b); }

    // RMS over components of v_i / scale_i, the scale taken at x and y.
    double norm(const S& v, const S& x, const S& y) const { return norm_(v, x, y); }

    // One trial step of size h from (t, x) with dx/dt = dxdt there. Six
    // evaluations of `system(x, dxdt, t)`; the last is at (t + h, x_new)
    // (first same as last), so dxdt_new is the derivative there. Returns
    // the error norm: <= 1 means the step meets the tolerances (a
    // non-finite result returns infinity). The dense output then covers
    // [t, t + h] until the next try_step.
    template <typename System>
    double try_step(System& system, const S& x, const S& dxdt, double t, double h, S& x_new,
                    S& dxdt_new) {
        // Into the buffer the last kept step is not in (keep_step()).
        tried_ = 1 - kept_;
        Step& s = steps_[static_cast<std::size_t>(tried_)];
        S& err = err_;  // every component written by the step
        resize_like(err, x);
        resize_like(x_new, x);
        resize_like(dxdt_new, x);
        s.stepper.do_step(std::ref(system), x, dxdt, t, x_new, dxdt_new, h, err);
        s.t_old = t;
        s.t_new = t + h;
        s.x_old = x;
        s.d_old = dxdt;
        s.x_new = x_new;
        s.d_new = dxdt_new;
        // A sum of finite numbers is finite unless it overflows, and any
        // non-finite term makes it non-finite: one test for the usual case.
        double sum = 0.;
        for (std::size_t i = 0; i < x_new.size(); ++i) sum += x_new[i] + dxdt_new[i] + err[i];
        if (!std::isfinite(sum))
            for (std::size_t i = 0; i < x_new.size(); ++i)
                if (!std::isfinite(x_new[i]) || !std::isfinite(dxdt_new[i]) ||
                    !std::isfinite(err[i]))
                    return HUGE_VAL;
        return norm(err, x, x_new);
    }

    // The state at time tau within the last step tried (4th-order
    // continuous extension; exact at both ends).
    S state_at(double tau) const { return tried().state_at(tau); }
    double step_start() const { return tried().t_old; }
    double step_end() const { return tried().t_new; }

    // A step's continuous extension (Odeint's is a quintic in theta)
    // stored by its values at theta = 0, 1/5, ..., 1, so that it outlives
    // the step's buffer; reproduces state_at() to rounding.
    struct Segment {
        double t0 = 0, t1 = 0;
        std::array<S, 6> nodes{};
        S at(double t) const {
            const double u = (t - t0) / (t1 - t0);
            // Lagrange weights on the six equally spaced nodes
            double w[6];
            for (int i = 0; i < 6; ++i) {
                double num = 1., den = 1.;
                for (int j = 0; j < 6; ++j) {
                    if (j == i) continue;
                    num *= u - 0.2 * j;
                    den *= 0.2 * (i - j);
                }
                w[i] = num / den;
            }
            S x = zeros_like(nodes[0]);
            for (std::size_t k = 0; k < x.size(); ++k)
                for (int i = 0; i < 6; ++i) x[k] += w[i] * nodes[static_cast<std::size_t>(i)][k];
            return x;
        }
    };
    // The last step tried.
    Segment segment() const { return tried().segment(); }
    // The last step tried is accepted. The steps tried after it go to the
    // other buffer, so that once the next one is kept too, this one is
    // previous_segment(): a maximum located across two accepted steps
    // needs the earlier step's dense output, formed only when it does.
    void keep_step() { kept_ = tried_; }
    // The step kept before the last keep_step(), until the next try_step.
    Segment previous_segment() const {
        return steps_[static_cast<std::size_t>(1 - kept_)].segment();
    }

    // The next step size after an accepted step of size h with error norm err.
    double after_accept(double h, double err) {
        const double fac11 = std::pow(std::max(err, 1e-16), kExpo1);
        double fac = fac11 / std::pow(facold_, kBeta);
        fac = std::max(1. / kFac2, std::min(1. / kFac1, fac / kSafe));
        double next = h / fac;
        if (last_rejected_) next = std::min(next, h);
        facold_ = std::max(err, 1e-4);
        last_rejected_ = false;
        return next;
    }
    // The next trial size after a rejected step (err > 1, or infinite).
    double after_reject(double h, double err) {
        last_rejected_ = true;
        if (!std::isfinite(err)) return 0.25 * h;
        const double fac11 = std::pow(err, kExpo1);
        return h / std::min(1. / kFac1, fac11 / kSafe);
    }
    // After a discontinuity: forget the controller's memory.
    void restart() {
        facold_ = 1e-4;
        last_rejected_ = false;
    }

  private:
    static constexpr double kSafe = 0.9, kFac1 = 0.2, kFac2 = 10., kBeta = 0.08;
    static constexpr double kExpo1 = 0.2 - kBeta * 0.75;
    BasicToleranceNorm<S> norm_;
    double facold_ = 1e-4;
    bool last_rejected_ = false;
    // One tried step: Odeint's stepper holds its stages, which its
    // continuous extension reads, so each buffer has its own.
    struct Step {
        boost::numeric::odeint::runge_kutta_dopri5<S> stepper;
        double t_old = 0, t_new = 0;
        S x_old{}, d_old{}, x_new{}, d_new{};
        S state_at(double tau) const {
            if (tau == t_new) return x_new;
            if (tau == t_old) return x_old;
            S out = zeros_like(x_old);
            stepper.calc_state(tau, out, x_old, d_old, t_old, x_new, d_new, t_new);
            return out;
        }
        Segment segment() const {
            Segment s;
            s.t0 = t_old;
            s.t1 = t_new;
            for (int i = 1; i < 5; ++i)
                s.nodes[static_cast<std::size_t>(i)] = state_at(t_old + 0.2 * i * (t_new - t_old));
            s.nodes[0] = x_old;
            s.nodes[5] = x_new;
            return s;
        }
    };
    const Step& tried() const { return steps_[static_cast<std::size_t>(tried_)]; }
    // Two buffers: the last kept step's and the one tried after it.
    std::array<Step, 2> steps_{};
    S err_{};
    int tried_ = 0, kept_ = 1;
};

// The current model's: its 12 states (dynamics/packed_state.hpp) and layout.
class Dopri5Stepper : public BasicDopri5Stepper<StateVector> {
  public:
    Dopri5Stepper(double rtol, double atol)
        : BasicDopri5Stepper(rtol, atol, model_state_layout()) {}
};

}  // namespace paraload
