// Anderson acceleration of a small fixed-point iteration x = g(x).
//
// Hand-written because no Debian-packaged library offers it for a vector of
// two to four unknowns; it is a least-squares combination of the last few
// residuals (Walker & Ni, SIAM J. Numer. Anal. 49, 2011), solved with Eigen.
// For a map of dimension n that is nearly linear it converges in about
// n + 2 evaluations of g, where plain iteration of the bridle's map, a
// contraction, needs many more.
#pragma once

#include <Eigen/Dense>

namespace paraload {

template <int N>
class AndersonAcceleration {
  public:
    using Vector = Eigen::Matrix<double, N, 1>;

    // `mixing` beta: the new iterate is (1 - beta) (x - dX gamma) +
    // beta (g - dG gamma); beta < 1 damps a map that is not contractive.
    explicit AndersonAcceleration(double mixing = 1.0) : beta_(mixing) {}

    // Given the iterate x and its image g(x), returns the next iterate.
    Vector next(const Vector& x, const Vector& gx) {
        const Vector f = gx - x;
        if (count_ > 0) {
            // Shift in the newest differences; keep at most N columns.
            const int cols = count_ < N ? count_ : N;
            for (int c = cols - 1; c > 0; --c) {
                df_.col(c) = df_.col(c - 1);
                dg_.col(c) = dg_.col(c - 1);
                dx_.col(c) = dx_.col(c - 1);
            }
            df_.col(0) = f - f_prev_;
            dg_.col(0) = gx - g_prev_;
            dx_.col(0) = x - x_prev_;
            f_prev_ = f;
            g_prev_ = gx;
            x_prev_ = x;
            ++count_;
            if constexpr (N == 2) {
                // The 2 x 2 normal equations in closed form (Cramer).
                const double a = df_.col(0).squaredNorm();
                const double b = cols > 1 ? df_.col(0).dot(df_.col(1)) : 0.;
                const double d = cols > 1 ? df_.col(1).squaredNorm() : 1.;
                const double r0 = df_.col(0).dot(f);
                const double r1 = cols > 1 ? df_.col(1).dot(f) : 0.;
                const double det = a * d - b * b + 1e-13 * (a + d) * (a + d);
                if (!(det > 0.)) return gx;
                const double inv_det = 1. / det;  // one division, not two
                const Vector gamma((d * r0 - b * r1) * inv_det, (a * r1 - b * r0) * inv_det);
                return mix(x, gx, gamma, cols);
            }
            // Least squares min |f - dF gamma| by its normal equations, padded
            // to the fixed size N (unused columns get gamma = 0) so Eigen's
            // fixed-size LDLT does it without allocating; a relative ridge of
            // 1e-13 keeps it solvable when two residual differences align.
            Eigen::Matrix<double, N, N> normal = Eigen::Matrix<double, N, N>::Identity();
            Vector rhs = Vector::Zero();
            normal.topLeftCorner(cols, cols) = df_.leftCols(cols).transpose() * df_.leftCols(cols);
            rhs.head(cols) = df_.leftCols(cols).transpose() * f;
            const double ridge = 1e-13 * normal.topLeftCorner(cols, cols).trace();
            for (int c = 0; c < cols; ++c) normal(c, c) += ridge;
            const Vector gamma = normal.ldlt().solve(rhs);
            if (gamma.allFinite()) return mix(x, gx, gamma, cols);
            return x + beta_ * f;
        }
        f_prev_ = f;
        g_prev_ = gx;
        x_prev_ = x;
        ++count_;
        return x + beta_ * f;
    }

    // Forgets the history (the map changed: a new bridle configuration).
    void reset() { count_ = 0; }

  private:
    Vector mix(const Vector& x, const Vector& gx, const Vector& gamma, int cols) const {
        const Vector xa = x - dx_.leftCols(cols) * gamma.head(cols);
        const Vector ga = gx - dg_.leftCols(cols) * gamma.head(cols);
        return (1. - beta_) * xa + beta_ * ga;
    }

    double beta_;
    Eigen::Matrix<double, N, N> dx_ = Eigen::Matrix<double, N, N>::Zero();
    Eigen::Matrix<double, N, N> df_ = Eigen::Matrix<double, N, N>::Zero();
    Eigen::Matrix<double, N, N> dg_ = Eigen::Matrix<double, N, N>::Zero();
    Vector f_prev_ = Vector::Zero(), g_prev_ = Vector::Zero(), x_prev_ = Vector::Zero();
    int count_ = 0;
};

}  // namespace paraload
