// ROS34PW2: a linearly implicit Rosenbrock-W method (4 stages, order 3,
// embedded order 2) with error control and dense output, for the runs whose
// step an explicit method's stability would hold (docs/numerics.md, "The
// evaluation target": the descent's damped swing mode).
//
// Hand-written numerics, from the references:
//  - the method: J. Rang and L. Angermann, "New Rosenbrock W-methods of
//    order 3 for partial differential algebraic equations of index 1", BIT
//    45 (2005) 761-787, Table "ROS34PW2" (the same coefficients as PETSc's
//    TSROSWRA34PW2). A W-method: its order holds for any matrix in place of
//    the Jacobian, so a Jacobian can be reused across steps and df/dt left
//    out (the time-dependent right-hand side is the autonomous one with
//    time as a state whose Jacobian column is taken as zero). Stiffly
//    accurate, L-stable with the exact Jacobian;
//  - the implementation: Hairer & Wanner, Solving ODEs II, IV.7 (the
//    transformed stages u_i = sum_j gamma_ij k_j, so that each stage is one
//    solve with (I/(gamma h) - J) and no product with J), and the
//    forward-difference increments of RODAS (sqrt(uround max(1e-5, |y_j|)));
//  - the step-size controller: Gustafsson's predictive controller as in
//    RODAS (safety 0.9, factors 0.2-6), with the error exponent 1/3 of the
//    embedded second-order estimate;
//  - dense output: the cubic Hermite interpolant of (x, f) at both ends of
//    the step (third order, as the method; f at the new point is evaluated
//    anyway: it is the next step's first stage).
// The error norm and the tolerance rule are Dopri5Stepper's (ToleranceNorm).
//
// Generic in the state S as BasicDopri5Stepper (the Jacobian and W are
// N x N Eigen matrices, of fixed size for std::array<double, N>);
// Ros34pw2Stepper at the end is the current model's instantiation.
//
// The Jacobian (N evaluations) is kept while it works: it is refreshed
// before the first step, after a rejected step, after a restart (an event
// or a discontinuity), and when it is `jacobian_age` accepted steps old.
// If the System has a member differenced(x, dxdt, t), the Jacobian's
// evaluations go there (AdaptiveRun counts them apart); otherwise to
// system(x, dxdt, t).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "paraload/integrate/state_traits.hpp"
#include "paraload/integrate/state_vector.hpp"
#include "paraload/integrate/tolerance_norm.hpp"

namespace paraload {

// The ROS34PW2 tableau (Rang & Angermann 2005) and its transformed form.
struct Ros34pw2Tableau {
    static constexpr int kStages = 4;
    static constexpr double kGamma = 4.3586652150845900e-01;
    // alpha_ij (stage arguments) and gamma_ij (j < i; gamma_ii = kGamma)
    static constexpr double kAlpha[4][4] = {{0, 0, 0, 0},
                                            {8.7173304301691801e-01, 0, 0, 0},
                                            {8.4457060015369423e-01, -1.1299064236484185e-01, 0, 0},
                                            {0, 0, 1., 0}};
    static constexpr double kGammaLower[4][4] = {
        {0, 0, 0, 0},
        {-8.7173304301691801e-01, 0, 0, 0},
        {-9.0338057013044082e-01, 5.4180672388095326e-02, 0, 0},
        {2.4212380706095346e-01, -1.2232505839045147e+00, 5.4526025533510214e-01, 0}};
    static constexpr double kB[4] = {2.4212380706095346e-01, -1.2232505839045147e+00,
                                     1.5452602553351020e+00, 4.3586652150845900e-01};
    static constexpr double kBHat[4] = {3.7810903145819369e-01, -9.6042292212423178e-02,
                                        5.0000000000000000e-01, 2.1793326075422950e-01};

    // The transformed coefficients (Hairer & Wanner IV.7, (7.25)): with
    // G = (gamma_ij) lower triangular, a = alpha G^-1, c = -G^-1 below the
    // diagonal, m = b G^-1 and the same for b-hat.
    struct Transformed {
        double a[4][4]{}, c[4][4]{}, m[4]{}, m_hat[4]{}, stage_time[4]{};
    };
    static constexpr Transformed transformed() {
        double g[4][4]{}, inv[4][4]{};
        for (int i = 0; i < 4; ++i) {
            for (int j = 0; j < i; ++j) g[i][j] = kGammaLower[i][j];
            g[i][i] = kGamma;
        }
        // Forward substitution for the inverse of a lower triangular matrix.
        for (int j = 0; j < 4; ++j) {
            inv[j][j] = 1. / g[j][j];
            for (int i = j + 1; i < 4; ++i) {
                double s = 0;
                for (int k = j; k < i; ++k) s += g[i][k] * inv[k][j];
                inv[i][j] = -s / g[i][i];
            }
        }
        Transformed t;
        for (int i = 0; i < 4; ++i) {
            for (int j = 0; j < 4; ++j) {
                double s = 0;
                for (int k = 0; k < 4; ++k) s += kAlpha[i][k] * inv[k][j];
                t.a[i][j] = s;
                if (j < i) t.c[i][j] = -inv[i][j];
            }
            double sm = 0, sh = 0, st = 0;
            for (int k = 0; k < 4; ++k) {
                sm += kB[k] * inv[k][i];
                sh += kBHat[k] * inv[k][i];
                st += kAlpha[i][k];
            }
            t.m[i] = sm;
            t.m_hat[i] = sh;
            t.stage_time[i] = st;
        }
        return t;
    }
};

template <typename S>
class BasicRos34pw2Stepper {
  public:
    using State = S;
    static constexpr int kOrder = 3;
    static constexpr int kEigenSize = StateTraits<S>::kEigenSize;
    using Matrix = Eigen::Matrix<double, kEigenSize, kEigenSize>;
    using Vector = Eigen::Matrix<double, kEigenSize, 1>;

    // States of layout.size() components (std::invalid_argument for a
    // fixed size that is not the layout's).
    BasicRos34pw2Stepper(double rtol, double atol, const StateLayout& layout, long jacobian_age = 8)
        : norm_(rtol, atol, layout),
          jacobian_age_(std::max(1L, jacobian_age)),
          jacobian_(Matrix::Zero(static_cast<Eigen::Index>(layout.size()),
                                 static_cast<Eigen::Index>(layout.size()))) {}

    double scale(std::size_t i, double a, double b) const { return norm_.scale(i, a, b); }
    double norm(const S& v, const S& x, const S& y) const { return norm_(v, x, y); }

    // One trial step of size h from (t, x) with dx/dt = dxdt there: the
    // Jacobian when it is due (N evaluations), three stage evaluations and
    // the last at (t + h, x_new), so dxdt_new is the derivative there (the
    // next step's first stage). Returns the error norm (<= 1: the step meets
    // the tolerances; a singular W matrix or a non-finite stage: infinity).
    // The dense output then covers [t, t + h] until the next try_step.
    template <typename System>
    double try_step(System& system, const S& x, const S& dxdt, double t, double h, S& x_new,
                    S& dxdt_new) {
        static constexpr Ros34pw2Tableau::Transformed k = Ros34pw2Tableau::transformed();
        t_old_ = t;
        t_new_ = t + h;
        x_old_ = x;
        d_old_ = dxdt;
        if (!jacobian_current_ || !jacobian_finite_) update_jacobian(system, x, dxdt, t);
        if (!jacobian_finite_) return fail(x_new, dxdt_new);
        Matrix w = -jacobian_;
        w.diagonal().array() += 1. / (Ros34pw2Tableau::kGamma * h);
        lu_.compute(w);
        const auto diagonal = lu_.matrixLU().diagonal();
        if (!diagonal.allFinite() || (diagonal.array() == 0.).any()) return fail(x_new, dxdt_new);

        std::array<Vector, 4> u;
        Vector rhs = as_vector(dxdt), x0 = as_vector(x);
        u[0] = lu_.solve(rhs);
        for (int i = 1; i < 4; ++i) {
            Vector y = x0;
            rhs.setZero();
            for (int j = 0; j < i; ++j) {
                y += k.a[i][j] * u[j];
                rhs += (k.c[i][j] / h) * u[j];
            }
            S f = zeros_like(x);
            system(as_state(y), f, t + k.stage_time[i] * h);
            rhs += as_vector(f);
            u[i] = lu_.solve(rhs);
        }
        Vector y = x0, err = Vector::Zero(x0.size());
        for (int i = 0; i < 4; ++i) {
            y += k.m[i] * u[i];
            err += (k.m[i] - k.m_hat[i]) * u[i];
        }
        x_new = as_state(y);
        if (!y.allFinite()) return fail(x_new, dxdt_new);
        resize_like(dxdt_new, x);
        system(x_new, dxdt_new, t_new_);
        x_new_ = x_new;
        d_new_ = dxdt_new;
        for (std::size_t i = 0; i < x_new.size(); ++i)
            if (!std::isfinite(dxdt_new[i]) || !std::isfinite(err[static_cast<int>(i)]))
                return HUGE_VAL;
        return norm_(as_state(err), x, x_new);
    }

    // The state at time tau within the last step tried (cubic Hermite;
    // exact at both ends).
    S state_at(double tau) const { return segment().at(tau); }
    double step_start() const { return t_old_; }
    double step_end() const { return t_new_; }

    // The last step's dense output, kept past the next try_step.
    struct Segment {
        double t0 = 0, t1 = 0;
        S x0{}, f0{}, x1{}, f1{};
        S at(double t) const {
            if (t == t1) return x1;
            if (t == t0) return x0;
            const double h = t1 - t0, s = (t - t0) / h;
            const double h00 = (1. + 2. * s) * (1. - s) * (1. - s), h10 = s * (1. - s) * (1. - s);
            const double h01 = s * s * (3. - 2. * s), h11 = -s * s * (1. - s);
            S x = zeros_like(x0);
            for (std::size_t i = 0; i < x.size(); ++i)
                x[i] = h00 * x0[i] + h * h10 * f0[i] + h01 * x1[i] + h * h11 * f1[i];
            return x;
        }
    };
    Segment segment() const { return {t_old_, t_new_, x_old_, d_old_, x_new_, d_new_}; }
    // The last step tried is accepted; the one kept before it is then
    // previous_segment() (as BasicDopri5Stepper's).
    void keep_step() {
        kept_index_ ^= 1;
        kept_[kept_index_] = segment();
    }
    Segment previous_segment() const { return kept_[kept_index_ ^ 1]; }

    // Gustafsson's predictive controller (Hairer & Wanner IV.8, (8.21)).
    double after_accept(double h, double err) {
        const double e = std::max(err, 1e-10);
        double fac = std::clamp(std::pow(e, kExponent) / kSafe, 1. / kFacMax, 1. / kFacMin);
        if (has_accepted_) {
            const double gustafsson =
                std::clamp(h_accepted_ / h * std::pow(e * e / err_accepted_, kExponent) / kSafe,
                           1. / kFacMax, 1. / kFacMin);
            fac = std::max(fac, gustafsson);
        }
        has_accepted_ = true;
        h_accepted_ = h;
        err_accepted_ = std::max(1e-2, err);
        double next = h / fac;
        if (last_rejected_) next = std::min(next, h);
        last_rejected_ = false;
        if (++jacobian_steps_ >= jacobian_age_) jacobian_current_ = false;
        // The next step starts at the new point: the Jacobian may be reused
        // there (a W-method), but it is no longer "at the start".
        jacobian_at_start_ = false;
        return next;
    }
    // The next trial size after a rejected step (err > 1, or infinite); the
    // Jacobian is refreshed unless it was formed at this very start point.
    double after_reject(double h, double err) {
        last_rejected_ = true;
        if (!jacobian_at_start_) jacobian_current_ = false;
        if (!std::isfinite(err)) return 0.25 * h;
        const double fac = std::min(1. / kFacMin, std::pow(err, kExponent) / kSafe);
        return h / fac;
    }
    // After a discontinuity: forget the controller's memory and the Jacobian.
    void restart() {
        has_accepted_ = false;
        last_rejected_ = false;
        jacobian_current_ = false;
    }

    long jacobians() const { return jacobians_; }

  private:
    static constexpr double kSafe = 0.9, kFacMin = 0.2, kFacMax = 6.;
    static constexpr double kExponent = 1. / 3.;

    static Vector as_vector(const S& s) {
        if constexpr (kEigenSize == Eigen::Dynamic)
            return Eigen::Map<const Vector>(s.data(), static_cast<Eigen::Index>(s.size()));
        else
            return Eigen::Map<const Vector>(s.data());
    }
    static S as_state(const Vector& v) {
        S s = StateTraits<S>::zeros(static_cast<std::size_t>(v.size()));
        if constexpr (kEigenSize == Eigen::Dynamic)
            Eigen::Map<Vector>(s.data(), v.size()) = v;
        else
            Eigen::Map<Vector>(s.data()) = v;
        return s;
    }
    double fail(S& x_new, S& dxdt_new) {
        x_new = x_new_ = x_old_;
        dxdt_new = d_new_ = d_old_;
        return HUGE_VAL;
    }

    template <typename System>
    void update_jacobian(System& system, const S& x, const S& f0, double t) {
        constexpr double kUround = std::numeric_limits<double>::epsilon();
        for (std::size_t j = 0; j < x.size(); ++j) {
            S xp = x;
            xp[j] += std::sqrt(kUround * std::max(1e-5, std::fabs(x[j])));
            const double delta = xp[j] - x[j];  // the increment as represented
            S fp = zeros_like(x);
            if constexpr (requires { system.differenced(xp, fp, t); })
                system.differenced(xp, fp, t);
            else
                system(xp, fp, t);
            for (std::size_t i = 0; i < x.size(); ++i)
                jacobian_(static_cast<int>(i), static_cast<int>(j)) = (fp[i] - f0[i]) / delta;
        }
        ++jacobians_;
        jacobian_finite_ = jacobian_.allFinite();
        jacobian_current_ = true;
        jacobian_at_start_ = true;
        jacobian_steps_ = 0;
    }

    BasicToleranceNorm<S> norm_;
    long jacobian_age_;
    Matrix jacobian_;
    Eigen::PartialPivLU<Matrix> lu_;
    bool jacobian_current_ = false, jacobian_finite_ = true, jacobian_at_start_ = false;
    long jacobian_steps_ = 0, jacobians_ = 0;
    bool has_accepted_ = false, last_rejected_ = false;
    double h_accepted_ = 0, err_accepted_ = 1e-2;
    double t_old_ = 0, t_new_ = 0;
    S x_old_{}, d_old_{}, x_new_{}, d_new_{};
    std::array<Segment, 2> kept_{};  // the last two kept steps (keep_step())
    std::size_t kept_index_ = 0;
};

// The current model's: its 12 states (dynamics/packed_state.hpp) and layout.
class Ros34pw2Stepper : public BasicRos34pw2Stepper<StateVector> {
  public:
    Ros34pw2Stepper(double rtol, double atol, long jacobian_age = 8)
        : BasicRos34pw2Stepper(rtol, atol, model_state_layout(), jacobian_age) {}
};

}  // namespace paraload
