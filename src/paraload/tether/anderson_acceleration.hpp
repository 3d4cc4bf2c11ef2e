// Anderson acceleration of a small fixed-point iteration x = g(x).
//
// Hand-written because no Debian-packaged library offers it for a vector of
// two to four unknowns; it is a least-squares combination of the last few
// residuals (Walker & Ni, SIAM J. Numer. Anal. 49, 2011), solved with Eigen.
// For a map of dimension n that is nearly linear it converges in about
// n + 2 evaluations of g, where plain iteration of the bridle's map
// (contraction ~0.4 per pass) needs twenty or more.
#pragma once

#include <Eigen/Dense>

namespace paraload {

template <int N>
class AndersonAcceleration {
  public:
    using Vector = Eigen::Matrix<double, N, 1>;

    // Given the iterate x and its image g(x), returns the next iterate.
    Vector next(const Vector& x, const Vector& gx) {
        const Vector f = gx - x;
        if (count_ > 0) {
            // Shift in the newest differences; keep at most N columns.
            const int cols = count_ < N ? count_ : N;
            for (int c = cols - 1; c > 0; --c) {
                df_.col(c) = df_.col(c - 1);
                dg_.col(c) = dg_.col(c - 1);
            }
            df_.col(0) = f - f_prev_;
            dg_.col(0) = gx - g_prev_;
            f_prev_ = f;
            g_prev_ = gx;
            ++count_;
            const auto dF = df_.leftCols(cols);
            const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, N, 1> gamma =
                dF.colPivHouseholderQr().solve(f);
            if (gamma.allFinite()) return gx - dg_.leftCols(cols) * gamma;
            return gx;
        }
        f_prev_ = f;
        g_prev_ = gx;
        ++count_;
        return gx;
    }

  private:
    Eigen::Matrix<double, N, N> df_ = Eigen::Matrix<double, N, N>::Zero();
    Eigen::Matrix<double, N, N> dg_ = Eigen::Matrix<double, N, N>::Zero();
    Vector f_prev_ = Vector::Zero(), g_prev_ = Vector::Zero();
    int count_ = 0;
};

}  // namespace paraload
