// The convergence study of docs/numerics.md: the sample deck under the
// manual's equations through the first reefing stage (14 s) and on a full
// descent to the ground (TTT = 400 s, HHH = 0), with fixed-step RK4 against
// DT and with dopri5 and ros34pw2 against their tolerance: peak riser
// tension (value and time), ground-contact time, evaluations (ros34pw2: of
// which the Jacobian's), wall time; and ros34pw2's Jacobian reuse (how many
// accepted steps a differenced Jacobian is kept) against its cost. Also the 1973 and
// manual equation sets on the sample, and the fast eigenvalue of the
// descent that bounds every explicit method's step.
//
//   convergence_study DECK OUTDIR     (tools/convergence_study.sh runs it and plots)
//
// For RK4 the peak a run reports is the largest tension at its steps; the
// study also refines it between steps (cubic Hermite interpolation of the
// state, whose rates and accelerations RK4 gives at each step, maximised
// with Brent's method on the right-hand side), and the ground contact
// likewise, so that the comparison with dopri5's located values is between
// the methods' solutions and not only their sampling. Neither refinement is
// counted in the evaluations.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <boost/math/tools/minima.hpp>

#include "paraload/dynamics/model.hpp"
#include "paraload/integrate/state_vector.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/run/run_control.hpp"

using namespace paraload;

namespace {

struct Step {
    double t;
    StateVector x;
    StateVector dxdt;
    double tension;
};

struct Outcome {
    std::string method;
    double parameter = 0;  // DT or tolerance
    bool ok = false;
    std::string failure;
    long evaluations = 0, steps = 0, rejected = 0, jacobian_evaluations = 0;
    double wall = 0;                       // [s], median of repeats
    double peak = 0, peak_time = 0;        // as the run reports it
    double refined = 0, refined_time = 0;  // RK4: between steps; dopri5: = reported
    double ground = -1;                    // as the run reports it (end time)
    double ground_refined = -1;            // RK4: interpolated; dopri5: = reported
};

StateVector hermite(const Step& a, const Step& b, double t) {
    const double h = b.t - a.t, u = (t - a.t) / h;
    const double h00 = 2 * u * u * u - 3 * u * u + 1, h10 = u * u * u - 2 * u * u + u;
    const double h01 = -2 * u * u * u + 3 * u * u, h11 = u * u * u - u * u;
    StateVector x{};
    for (std::size_t i = 0; i < x.size(); ++i)
        x[i] = h00 * a.x[i] + h10 * h * a.dxdt[i] + h01 * b.x[i] + h11 * h * b.dxdt[i];
    return x;
}

double tension_at(const Model& m, double t, const StateVector& x) {
    Evaluation e{};
    evaluate(m, t, unpack(x), ReactionControlState{}, e);
    return e.tether.tension;
}

Outcome run_one(const Model& m, const IntegratorSettings& s, double parameter, int repeats) {
    Outcome o;
    o.method = std::string(method_name(s.method));
    o.parameter = parameter;
    std::vector<Step> steps;
    StepObserver observer;
    observer.on_step = [&](double t, const State& st, const Evaluation& e) {
        if (!steps.empty() && t <= steps.back().t) return;  // the final block repeats the end
        steps.push_back({t, pack(st), derivative(st, e.acceleration), e.tether.tension});
    };
    RunResult r = run_case(m, 1, s, &observer);
    std::vector<double> walls{r.stats.wall_time};
    for (int i = 1; i < repeats; ++i) walls.push_back(run_case(m, 1, s).stats.wall_time);
    std::sort(walls.begin(), walls.end());
    o.wall = walls[walls.size() / 2];
    o.evaluations = r.rhs_evaluations;
    o.steps = r.steps;
    o.rejected = r.stats.rejected_steps;
    o.jacobian_evaluations = r.stats.jacobian_evaluations;
    o.ok = r.end_reason != EndReason::numerical_failure;
    for (const Diagnostic& d : r.diagnostics)
        if (d.severity == Diagnostic::Severity::fatal)
            o.failure = d.code + " at T = " + std::to_string(d.time) + " s";
    o.peak = r.peak_tension;
    o.peak_time = r.peak_tension_time;
    o.refined = o.peak;
    o.refined_time = o.peak_time;
    if (r.end_reason == EndReason::end_altitude) o.ground = o.ground_refined = r.blocks.back().time;
    if (!o.ok || s.method != IntegrationMethod::rk4 || steps.size() < 3) return o;
    // RK4: refine the peak between the steps around the largest sample.
    std::size_t n = 0;
    for (std::size_t i = 0; i < steps.size(); ++i)
        if (steps[i].tension > steps[n].tension) n = i;
    const std::size_t lo = n > 0 ? n - 1 : 0, hi = std::min(n + 1, steps.size() - 1);
    auto negative = [&](double t) {
        const std::size_t k = t <= steps[n].t ? lo : n;
        const std::size_t k1 = t <= steps[n].t ? n : hi;
        if (k == k1) return -steps[k].tension;
        return -tension_at(m, t, hermite(steps[k], steps[k1], t));
    };
    std::uintmax_t iterations = 100;
    const auto best =
        boost::math::tools::brent_find_minima(negative, steps[lo].t, steps[hi].t, 40, iterations);
    if (-best.second > o.refined) {
        o.refined = -best.second;
        o.refined_time = best.first;
    }
    // And the ground contact between the last two steps.
    if (r.end_reason == EndReason::end_altitude) {
        const Step& a = steps[steps.size() - 2];
        const Step& b = steps.back();
        const double hhh = m.input.run.end_altitude;
        double t0 = a.t, t1 = b.t;
        for (int i = 0; i < 80; ++i) {
            const double mid = 0.5 * (t0 + t1);
            (hermite(a, b, mid)[1] < hhh ? t1 : t0) = mid;
        }
        o.ground_refined = t1;
    }
    return o;
}

double rel(double a, double b) {
    return std::fabs(a - b) / std::fabs(b);
}

// The largest |lambda| of the Jacobian of the right-hand side (central
// differences) and that eigenvalue.
std::complex<double> fastest_eigenvalue(const Model& m, double t, const StateVector& x) {
    auto f = [&](const StateVector& y) {
        Evaluation e{};
        evaluate(m, t, unpack(y), ReactionControlState{}, e);
        return derivative(unpack(y), e.acceleration);
    };
    Eigen::Matrix<double, 12, 12> jac;
    for (int j = 0; j < 12; ++j) {
        const double h = 1e-6 * std::max(1., std::fabs(x[static_cast<std::size_t>(j)]));
        StateVector a = x, b = x;
        a[static_cast<std::size_t>(j)] += h;
        b[static_cast<std::size_t>(j)] -= h;
        const StateVector fa = f(a), fb = f(b);
        for (int i = 0; i < 12; ++i)
            jac(i, j) =
                (fa[static_cast<std::size_t>(i)] - fb[static_cast<std::size_t>(i)]) / (2 * h);
    }
    Eigen::EigenSolver<Eigen::Matrix<double, 12, 12>> es(jac);
    std::complex<double> best = 0;
    for (int i = 0; i < 12; ++i)
        if (std::abs(es.eigenvalues()[i]) > std::abs(best)) best = es.eigenvalues()[i];
    return best;
}

// The radius of a stability polynomial's region along the ray at angle arg.
double stability_radius(bool dopri5, double arg) {
    auto amplification = [&](double r) {
        const std::complex<double> z = std::polar(r, arg);
        std::complex<double> p = 1. + z * (1. + z * (0.5 + z * (1. / 6. + z / 24.)));
        if (dopri5) p += std::pow(z, 5) / 120. + std::pow(z, 6) / 600.;
        return std::abs(p);
    };
    double r = 0.;
    // from the largest radius down: the region's boundary on this ray
    for (r = 6.; r > 0. && amplification(r) > 1.; r -= 1e-4) {
    }
    return r;
}

void write_table(const std::string& path, const std::vector<Outcome>& rows, const Outcome& ref) {
    std::ofstream f(path);
    f << "# param evaluations steps rejected wall_s peak peak_time peak_err refined "
         "refined_time refined_err ground ground_err ground_refined ground_refined_err ok\n";
    f.precision(12);
    for (const Outcome& o : rows) {
        f << o.parameter << ' ' << o.evaluations << ' ' << o.steps << ' ' << o.rejected << ' '
          << o.wall << ' ' << o.peak << ' ' << o.peak_time << ' ' << rel(o.peak, ref.refined) << ' '
          << o.refined << ' ' << o.refined_time << ' ' << rel(o.refined, ref.refined) << ' '
          << o.ground << ' ' << (o.ground > 0 ? rel(o.ground, ref.ground_refined) : -1) << ' '
          << o.ground_refined << ' '
          << (o.ground_refined > 0 ? rel(o.ground_refined, ref.ground_refined) : -1) << ' '
          << (o.ok ? 1 : 0) << '\n';
    }
}

void print_rows(const char* title, const std::vector<Outcome>& rows, const Outcome& ref,
                bool ground) {
    std::printf("\n### %s\n\n", title);
    std::printf(
        "| method | DT or tol | evaluations (Jacobian) | steps (rejected) | wall [ms] | peak [N] "
        "at "
        "T [s] (as reported) | error | peak refined [N] at T [s] | error |%s\n",
        ground ? " ground contact [s] (reported / refined) | error (refined) |" : "");
    std::printf("|---|---|---|---|---|---|---|---|---|%s\n", ground ? "---|---|" : "");
    for (const Outcome& o : rows) {
        if (!o.ok) {
            std::printf("| %s | %g | %ld | %ld | %.2f | stopped: %s | | | |%s\n", o.method.c_str(),
                        o.parameter, o.evaluations, o.steps, 1e3 * o.wall, o.failure.c_str(),
                        ground ? " | |" : "");
            continue;
        }
        std::printf(
            "| %s | %g | %ld (%ld) | %ld (%ld) | %.2f | %.1f at %.4f | %.1e | %.1f at %.5f | "
            "%.1e |",
            o.method.c_str(), o.parameter, o.evaluations, o.jacobian_evaluations, o.steps,
            o.rejected, 1e3 * o.wall, o.peak, o.peak_time, rel(o.peak, ref.refined), o.refined,
            o.refined_time, rel(o.refined, ref.refined));
        if (ground)
            std::printf(" %.4f / %.6f | %.1e |", o.ground, o.ground_refined,
                        rel(o.ground_refined, ref.ground_refined));
        std::printf("\n");
    }
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: convergence_study DECK OUTDIR\n");
        return 2;
    }
    const std::string out = argv[2];
    const Deck deck = read_deck_file(argv[1]);
    Case sample = deck.runs.at(0);
    sample.run.print_every1 = sample.run.print_every2 = 1 << 30;  // integration work only
    Case descent = sample;
    descent.run.end_time = 400.;
    descent.run.end_altitude = 0.;

    const std::vector<double> steps{0.1,   0.09,   0.075,   0.06,     0.05,      0.04, 0.03,
                                    0.025, 0.0125, 0.00625, 0.003125, 0.0015625, 0.001};
    const std::vector<double> tols{1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11};
    const std::vector<double> ros_tols{1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 1e-6, 1e-7, 1e-8};

    for (const auto& [name, base] : {std::pair<std::string, Case>{"sample", sample},
                                     std::pair<std::string, Case>{"descent", descent}}) {
        const bool ground = name == "descent";
        Case c = base;
        c.run.step1 = c.run.step2 = 0.0005;
        const Outcome ref =
            run_one(build_model(c, ModelOptions::manual()), IntegratorSettings::rk4(), 0.0005, 1);
        std::vector<Outcome> rk4, dp5, ros;
        for (double dt : steps) {
            c.run.step1 = c.run.step2 = dt;
            rk4.push_back(
                run_one(build_model(c, ModelOptions::manual()), IntegratorSettings::rk4(), dt, 5));
        }
        const Model m = build_model(base, ModelOptions::manual());
        for (double tol : tols)
            dp5.push_back(run_one(m, IntegratorSettings::dopri5(tol, tol), tol, 5));
        for (double tol : ros_tols)
            ros.push_back(run_one(m, IntegratorSettings::ros34pw2(tol, tol), tol, 5));
        std::printf(
            "\n## %s: reference RK4 DT = 0.0005 s: peak %.3f N at %.6f s (refined), "
            "%ld evaluations",
            name.c_str(), ref.refined, ref.refined_time, ref.evaluations);
        if (ground) std::printf(", ground contact %.6f s (interpolated)", ref.ground_refined);
        std::printf("\n");
        print_rows((name + ", fixed-step RK4").c_str(), rk4, ref, ground);
        print_rows((name + ", dopri5 (rtol = atol = tol)").c_str(), dp5, ref, ground);
        print_rows((name + ", ros34pw2 (rtol = atol = tol)").c_str(), ros, ref, ground);
        write_table(out + "/" + name + "_rk4.dat", rk4, ref);
        write_table(out + "/" + name + "_dopri5.dat", dp5, ref);
        write_table(out + "/" + name + "_ros34pw2.dat", ros, ref);
        // The cheapest run of each method within 0.1 % of the peak (and, on
        // the descent, 0.05 % of the ground contact).
        auto cheapest = [&](const std::vector<Outcome>& rows, bool refined) {
            const Outcome* best = nullptr;
            for (const Outcome& o : rows) {
                if (!o.ok) continue;
                const double pe = rel(refined ? o.refined : o.peak, ref.refined);
                const double ge =
                    ground ? rel(refined ? o.ground_refined : o.ground, ref.ground_refined) : 0.;
                if (pe <= 1e-3 && ge <= 5e-4 && (!best || o.evaluations < best->evaluations))
                    best = &o;
            }
            return best;
        };
        for (bool refined : {false, true}) {
            const Outcome* a = cheapest(rk4, refined);
            const Outcome* b = cheapest(dp5, refined);
            const Outcome* c = cheapest(ros, refined);
            std::printf(
                "\ncheapest within 0.1 %% peak%s (%s): RK4 DT = %g with %ld evaluations "
                "(%.2f ms); dopri5 tol = %g with %ld evaluations (%.2f ms); ros34pw2 tol = %g "
                "with %ld evaluations (%.2f ms)\n",
                ground ? " and 0.05 % ground contact" : "",
                refined ? "RK4 refined between steps" : "as the runs report",
                a ? a->parameter : -1., a ? a->evaluations : -1L, a ? 1e3 * a->wall : 0.,
                b ? b->parameter : -1., b ? b->evaluations : -1L, b ? 1e3 * b->wall : 0.,
                c ? c->parameter : -1., c ? c->evaluations : -1L, c ? 1e3 * c->wall : 0.);
        }
        // ros34pw2's Jacobian reuse: accepted steps a Jacobian is kept.
        for (double tol : {1e-3, 1e-4}) {
            std::vector<Outcome> ages;
            for (long age : {1L, 2L, 4L, 8L, 16L, 32L, 1000000L}) {
                IntegratorSettings s = IntegratorSettings::ros34pw2(tol, tol);
                s.jacobian_age = age;
                ages.push_back(run_one(m, s, static_cast<double>(age), 5));
            }
            print_rows((name + ", ros34pw2 tol " + std::to_string(tol) +
                        " against jacobian_age (the DT or tol column)")
                           .c_str(),
                       ages, ref, ground);
        }
    }

    // 1973 and manual on the sample, as printed (a block every 0.05 s).
    {
        const RunResult listed =
            run_case(build_model(deck.runs.at(0), ModelOptions::listing_1973()), 1);
        const RunResult manual = run_case(build_model(deck.runs.at(0), ModelOptions::manual()), 1);
        const RunResult manual5 = run_case(build_model(deck.runs.at(0), ModelOptions::manual()), 1,
                                           IntegratorSettings::dopri5(1e-10, 1e-10));
        std::printf("\n## 1973 and manual on the sample (DT = 0.025 s)\n\n");
        std::printf("1973 (listing sequence, RK4): peak %.1f N at %.3f s\n", listed.peak_tension,
                    listed.peak_tension_time);
        std::printf("manual, RK4: peak %.1f N at %.3f s (%+.3f %%)\n", manual.peak_tension,
                    manual.peak_tension_time,
                    100. * (manual.peak_tension / listed.peak_tension - 1.));
        std::printf("manual, dopri5 1e-10: peak %.1f N at %.5f s (%+.3f %%)\n",
                    manual5.peak_tension, manual5.peak_tension_time,
                    100. * (manual5.peak_tension / listed.peak_tension - 1.));
        double dt_max = 0, dz_max = 0, dth_max = 0, dap_max = 0;
        double t_dt = 0, t_dz = 0;
        for (std::size_t i = 0; i < std::min(listed.blocks.size(), manual.blocks.size()); ++i) {
            const PrintRecord& a = listed.blocks[i];
            const PrintRecord& b = manual.blocks[i];
            if (std::fabs(a.riser_tension - b.riser_tension) > dt_max) {
                dt_max = std::fabs(a.riser_tension - b.riser_tension);
                t_dt = a.time;
            }
            if (std::fabs(a.altitude - b.altitude) > dz_max) {
                dz_max = std::fabs(a.altitude - b.altitude);
                t_dz = a.time;
            }
            dth_max = std::max(dth_max, std::fabs(a.pitch_deg - b.pitch_deg));
            dap_max = std::max(
                dap_max, std::fabs(a.decel_angle_of_attack_deg - b.decel_angle_of_attack_deg));
        }
        std::printf(
            "largest differences over the printed blocks (1973 - manual): tension %.0f N "
            "(at %.2f s), altitude %.2f m (at %.2f s), THETA %.3f deg, ALPHAP %.3f deg\n",
            dt_max, t_dt, dz_max, t_dz, dth_max, dap_max);
    }

    // The descent's fastest eigenvalue and what it allows each method.
    {
        const Model m = build_model(descent, ModelOptions::manual());
        std::vector<std::pair<double, StateVector>> states;
        double next = 0;
        StepObserver observer;
        observer.on_step = [&](double t, const State& s, const Evaluation&) {
            if (t >= next) {
                states.push_back({t, pack(s)});
                next += 10.;
            }
        };
        run_case(m, 1, IntegratorSettings::dopri5(1e-9, 1e-9), &observer);
        std::printf(
            "\n## The descent's fastest eigenvalue\n\n| T [s] | lambda [1/s] | |lambda| | "
            "RK4 h_max [s] | dopri5 h_max [s] | RK4 evals/s | dopri5 evals/s |\n"
            "|---|---|---|---|---|---|---|\n");
        std::ofstream f(out + "/eigen.dat");
        for (const auto& [t, x] : states) {
            const std::complex<double> l = fastest_eigenvalue(m, t, x);
            const double arg = std::arg(l);
            const double h4 = stability_radius(false, arg) / std::abs(l);
            const double h5 = stability_radius(true, arg) / std::abs(l);
            std::printf("| %.0f | %.2f %+.2fi | %.2f | %.4f | %.4f | %.1f | %.1f |\n", t, l.real(),
                        l.imag(), std::abs(l), h4, h5, 4. / h4, 6. / h5);
            f << t << ' ' << l.real() << ' ' << l.imag() << ' ' << h4 << ' ' << h5 << '\n';
        }
    }
    return 0;
}
