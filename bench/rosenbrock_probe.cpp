// What an L-stable method does on the full descent (docs/numerics.md, "The
// evaluation target"): Boost.Odeint's rosenbrock4 with its controller and
// dense output, a forward-difference Jacobian (12 evaluations, plus one for
// df/dt) at every step, the steps ending at the inflation table's corners.
// A probe, not part of the run control: it has no event location (the
// descent has no riser or bridle event), the peak is sampled at 8 points
// per step on the dense output and the ground contact bisected on it
// (neither counted). C++17 (see rosenbrock_probe_rhs.cpp).
//
//   rosenbrock_probe DECK [TOL ...]
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/stepper/rosenbrock4.hpp>
#include <boost/numeric/odeint/stepper/rosenbrock4_controller.hpp>
#include <boost/numeric/odeint/stepper/rosenbrock4_dense_output.hpp>

void probe_init(const char* deck, double* x0);
void probe_rhs(const double* x, double t, double* dxdt, double* tension);

namespace {

namespace odeint = boost::numeric::odeint;
using Vector = boost::numeric::ublas::vector<double>;
using Matrix = boost::numeric::ublas::matrix<double>;
constexpr int kN = 12;

struct Probe {
    long evaluations = 0;
    std::array<double, kN> f(const Vector& x, double t, double* tension = nullptr) {
        ++evaluations;
        std::array<double, kN> in{}, out{};
        for (int i = 0; i < kN; ++i) in[static_cast<std::size_t>(i)] = x[i];
        double tt = 0;
        probe_rhs(in.data(), t, out.data(), &tt);
        if (tension) *tension = tt;
        return out;
    }
};

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: rosenbrock_probe DECK [TOL ...]\n");
        return 2;
    }
    std::vector<double> tols;
    for (int i = 2; i < argc; ++i) tols.push_back(std::atof(argv[i]));
    if (tols.empty()) tols = {1e-3, 1e-4, 1e-5};
    std::array<double, kN> x0{};
    probe_init(argv[1], x0.data());
    // The corners of the sample's inflation table, then the end.
    const double stops[] = {2., 10., 14., 30., 38., 400.};
    for (double tol : tols) {
        Probe p;
        auto system = [&](const Vector& x, Vector& dxdt, double t) {
            const auto d = p.f(x, t);
            dxdt.resize(kN);
            for (int i = 0; i < kN; ++i) dxdt[i] = d[static_cast<std::size_t>(i)];
        };
        auto jacobian = [&](const Vector& x, Matrix& jac, double t, Vector& dfdt) {
            const auto f0 = p.f(x, t);
            jac.resize(kN, kN);
            dfdt.resize(kN);
            for (int j = 0; j < kN; ++j) {
                Vector y = x;
                const double h = 1e-7 * std::max(1., std::fabs(x[j]));
                y[j] += h;
                const auto fj = p.f(y, t);
                for (int i = 0; i < kN; ++i)
                    jac(i, j) =
                        (fj[static_cast<std::size_t>(i)] - f0[static_cast<std::size_t>(i)]) / h;
            }
            const auto ft = p.f(x, t + 1e-7);
            for (int i = 0; i < kN; ++i)
                dfdt[i] =
                    (ft[static_cast<std::size_t>(i)] - f0[static_cast<std::size_t>(i)]) / 1e-7;
        };
        Vector x(kN);
        for (int i = 0; i < kN; ++i) x[i] = x0[static_cast<std::size_t>(i)];
        double t = 0., peak = 0., peak_time = 0., ground = -1.;
        long steps = 0;
        for (double stop : stops) {
            auto stepper = odeint::make_dense_output(tol, tol, odeint::rosenbrock4<double>());
            stepper.initialize(x, t, 1e-3);
            while (stepper.current_time() < stop && ground < 0.) {
                const auto [t0, t1] = stepper.do_step(std::make_pair(system, jacobian));
                ++steps;
                Vector y(kN);
                for (int k = 1; k <= 8; ++k) {
                    const double tk = t0 + (t1 - t0) * k / 8.;
                    if (tk > stop) break;
                    stepper.calc_state(tk, y);
                    double tension = 0;
                    --p.evaluations;  // sampling the peak is not the method's work
                    p.f(y, tk, &tension);
                    if (tension > peak) {
                        peak = tension;
                        peak_time = tk;
                    }
                }
                if (stepper.current_state()[1] < 0.) {
                    double a = t0, b = t1;
                    for (int i = 0; i < 80; ++i) {
                        const double mid = 0.5 * (a + b);
                        stepper.calc_state(mid, y);
                        (y[1] < 0. ? b : a) = mid;
                    }
                    ground = b;
                }
            }
            if (ground >= 0.) break;
            stepper.calc_state(stop, x);
            t = stop;
        }
        std::printf(
            "rosenbrock4 tol %.0e: %ld evaluations, %ld steps; peak %.1f N at %.4f s; "
            "ground contact %.6f s\n",
            tol, p.evaluations, steps, peak, peak_time, ground);
    }
    return 0;
}
