#include "paraload/io/case_validation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <utility>

namespace paraload {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// Twelve significant digits: enough to tell values apart in a message, few
// enough to hide the round-off of a degree -> radian -> degree trip.
std::string fmt(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.12g", v);
    return buf;
}

std::string indexed(const std::string& name, std::size_t i) {
    return name + "(" + std::to_string(i + 1) + ")";
}

std::string indexed(const std::string& name, std::size_t i, std::size_t j) {
    return name + "(" + std::to_string(i + 1) + "," + std::to_string(j + 1) + ")";
}

class Checker {
  public:
    std::vector<InputProblem> problems;

    void add(std::string field, std::string message) {
        problems.push_back(InputProblem{{}, {}, std::move(field), std::move(message)});
    }

    // `scale` converts the stored value to the deck's unit for the message.
    bool finite(const std::string& field, double v, double scale = 1) {
        if (std::isfinite(v)) return true;
        add(field, "expected a finite number, found " + fmt(v * scale));
        return false;
    }
    bool positive(const std::string& field, double v, double scale = 1) {
        if (!finite(field, v, scale)) return false;
        if (v > 0) return true;
        add(field, "expected a number > 0, found " + fmt(v * scale));
        return false;
    }
    bool non_negative(const std::string& field, double v, double scale = 1) {
        if (!finite(field, v, scale)) return false;
        if (v >= 0) return true;
        add(field, "expected a number ≥ 0, found " + fmt(v * scale));
        return false;
    }
    bool steps(const std::string& field, int n) {
        if (n >= 1) return true;
        add(field, "expected a whole number of steps ≥ 1, found " + std::to_string(n));
        return false;
    }

    // Breakpoints of a table: at least one, finite, strictly increasing.
    bool abscissae(const std::string& name, const std::vector<double>& x, double scale = 1) {
        if (x.empty()) {
            add(name, "expected at least one point, found none");
            return false;
        }
        bool ok = true;
        for (std::size_t i = 0; i < x.size(); ++i) {
            if (!finite(indexed(name, i), x[i], scale)) {
                ok = false;
            } else if (i > 0 && std::isfinite(x[i - 1]) && !(x[i] > x[i - 1])) {
                add(indexed(name, i), "expected abscissae in increasing order, found " +
                                          fmt(x[i] * scale) + " after " + indexed(name, i - 1) +
                                          " = " + fmt(x[i - 1] * scale));
                ok = false;
            }
        }
        return ok;
    }

    enum class Sign { any, non_negative, positive };

    // Values of a table against `x_name`: one per breakpoint, each finite and
    // of the required sign.
    void ordinates(const std::string& name, const std::vector<double>& y, std::size_t points,
                   const std::string& x_name, Sign sign) {
        if (y.size() != points) {
            add(name, "expected " + std::to_string(points) + " values (one per " + x_name +
                          " point), found " + std::to_string(y.size()));
        }
        for (std::size_t i = 0; i < y.size(); ++i) {
            const auto field = indexed(name, i);
            switch (sign) {
                case Sign::any:
                    finite(field, y[i]);
                    break;
                case Sign::non_negative:
                    non_negative(field, y[i]);
                    break;
                case Sign::positive:
                    positive(field, y[i]);
                    break;
            }
        }
    }

    // The four coefficient tables of one body and their shared grids.
    void aero(const AeroTables& a, const std::string& mach_name, const std::string& alpha_name,
              const std::string (&names)[4]) {
        const Table2D* tables[4] = {&a.axial, &a.normal, &a.moment, &a.damping_moment};
        const Table2D& grid = a.axial;
        if (abscissae(mach_name, grid.mach)) {
            for (std::size_t i = 0; i < grid.mach.size(); ++i) {
                if (grid.mach[i] < 0) {
                    add(indexed(mach_name, i),
                        "expected a Mach number ≥ 0, found " + fmt(grid.mach[i]));
                }
            }
        }
        if (abscissae(alpha_name, grid.alpha, kDegPerRad)) {
            for (std::size_t j = 0; j < grid.alpha.size(); ++j) {
                const double deg = grid.alpha[j] * kDegPerRad;
                if (deg < -1e-9 || deg > 180 + 1e-9) {
                    add(indexed(alpha_name, j),
                        "expected an angle of attack in [0, 180] degrees, found " + fmt(deg));
                }
            }
        }
        for (int k = 0; k < 4; ++k) {
            const Table2D& t = *tables[k];
            if (k > 0 && (t.mach != grid.mach || t.alpha != grid.alpha)) {
                add(names[k], "expected the " + mach_name + " x " + alpha_name + " grid of " +
                                  names[0] + ", found a different grid");
                continue;
            }
            const auto want = t.mach.size() * t.alpha.size();
            if (t.values.size() != want) {
                add(names[k], "expected " + std::to_string(t.mach.size()) + " x " +
                                  std::to_string(t.alpha.size()) + " = " + std::to_string(want) +
                                  " values, found " + std::to_string(t.values.size()));
                continue;
            }
            for (std::size_t i = 0; i < t.mach.size(); ++i) {
                for (std::size_t j = 0; j < t.alpha.size(); ++j) {
                    finite(indexed(names[k], i, j), t.values[i * t.alpha.size() + j]);
                }
            }
        }
    }
};

}  // namespace

std::vector<InputProblem> validate_case(const Case& c) {
    Checker k;
    using Sign = Checker::Sign;

    // Common part, in card order: inflation schedule, gust, aerodynamic
    // grids and tables, spring constant of the suspension lines.
    const auto& inf = c.decelerator.inflation;
    k.abscissae("TTI", inf.time);
    k.ordinates("SSPI", inf.area, inf.time.size(), "TTI", Sign::non_negative);
    k.ordinates("MMA", inf.added_mass, inf.time.size(), "TTI", Sign::non_negative);
    k.ordinates("IIYP", inf.pitch_inertia, inf.time.size(), "TTI", Sign::positive);
    k.abscissae("TTG", c.gust.x);
    k.ordinates("VVG", c.gust.y, c.gust.x.size(), "TTG", Sign::any);
    static const std::string fore[4] = {"CCA", "CCN", "CCM", "CCMQ"};
    static const std::string decel[4] = {"CCAP", "CCNP", "CCMP", "CCMQP"};
    k.aero(c.forebody.aero, "AAM", "AALPE", fore);
    k.aero(c.decelerator.aero, "AAMP", "AALPPE", decel);
    const auto& ks = c.riser.spring_constant;
    k.abscissae("TTENS", ks.x);
    k.ordinates("KKS", ks.y, ks.x.size(), "TTENS", Sign::positive);

    // Initial conditions.
    const auto& in = c.initial;
    k.finite("X", in.range);
    k.finite("Z", in.altitude);
    k.finite("THE", in.pitch, kDegPerRad);
    k.finite("THED", in.pitch_rate, kDegPerRad);
    k.non_negative("V", in.speed);
    k.finite("GAM", in.flight_path, kDegPerRad);
    k.finite("HHH", c.run.end_altitude);
    k.finite("THEP", in.decel_pitch, kDegPerRad);
    k.finite("GAMP", in.decel_flight_path, kDegPerRad);
    k.non_negative("VP", in.decel_speed);
    k.finite("THEPD", in.decel_pitch_rate, kDegPerRad);

    // Reaction control.
    const auto& rc = c.reaction_control;
    k.non_negative("TOR", rc.max_torque);
    const bool on_ok = k.non_negative("THEDU", rc.rate_on, kDegPerRad);
    const bool off_ok = k.non_negative("THEDL", rc.rate_off, kDegPerRad);
    k.non_negative("DTVC", rc.valve_close_time);
    if (on_ok && off_ok && rc.rate_on < rc.rate_off) {
        k.add("THEDU", "expected THEDU ≥ THEDL = " + fmt(rc.rate_off * kDegPerRad) +
                           " deg/s, found " + fmt(rc.rate_on * kDegPerRad) + " deg/s" +
                           " (the thruster would turn off above the rate that turns it on)");
    }

    // Forebody and riser.
    const auto& fb = c.forebody;
    k.finite("APBAR", c.decelerator.confluence_offset_input);
    const bool xbar_ok = k.finite("XBAR", fb.cg_axial);
    const bool zbar_ok = k.finite("ZBAR", fb.cg_lateral);
    k.positive("S", fb.reference_area);
    k.positive("D", fb.reference_length);
    const bool m_ok = k.positive("M", fb.mass);
    const bool iy_ok = k.positive("IY", fb.pitch_inertia);
    k.positive("LTR", c.riser.length);
    k.non_negative("C", c.riser.damping);
    if (xbar_ok && zbar_ok && m_ok && iy_ok) {
        const double offset = fb.mass * (fb.cg_axial * fb.cg_axial + fb.cg_lateral * fb.cg_lateral);
        if (!(fb.pitch_inertia > offset)) {
            k.add("IY", "expected IY > M*(XBAR^2 + ZBAR^2) = " + fmt(offset) +
                            " (IY is about the body-axes origin, not the c.g.; otherwise the "
                            "forebody's mass matrix is singular), found " +
                            fmt(fb.pitch_inertia));
        }
    }

    // Decelerator.
    const auto& dc = c.decelerator;
    k.positive("DP", dc.reference_length);
    k.positive("MP", dc.mass);
    k.finite("IYP", dc.pitch_inertia_input);
    k.finite("DTI", dc.inflation_duration);
    k.finite("TI", dc.inflation_start);

    // Run control.
    const auto& run = c.run;
    const bool t_ok = k.finite("T", run.start_time);
    // The time advances by DT/2 per half step (as the listing does): a step
    // below the resolution of the run's times would leave T standing still.
    const double latest = std::max(std::fabs(run.start_time), std::fabs(run.end_time));
    for (const auto& [field, dt] : {std::pair{"DT1", run.step1}, std::pair{"DT2", run.step2}}) {
        if (!k.positive(field, dt)) continue;
        if (std::isfinite(latest) && !(latest + dt / 2 > latest) && latest > 0) {
            k.add(field,
                  "expected a step that advances the time (T + DT/2 > T up to |T|, |TTT| = " +
                      fmt(latest) + " s), found " + fmt(dt) +
                      ", below the resolution of the run's times");
        }
    }
    k.steps("DTP1", run.print_every1);
    k.steps("DTP2", run.print_every2);
    k.finite("TDTC", run.step_switch_time);
    if (k.finite("TTT", run.end_time) && t_ok && !(run.end_time > run.start_time)) {
        k.add("TTT", "expected TTT > T = " + fmt(run.start_time) + ", found " + fmt(run.end_time) +
                         " (end time TTT before the start T)");
    }

    // Bridle (section III-2, Figure 6).
    const auto& br = c.bridle;
    const bool lh1_ok = k.positive("LH1", br.leg1_length);
    const bool lh2_ok = k.positive("LH2", br.leg2_length);
    // Each coordinate checked on its own, so that every bad one is reported.
    const bool a1_ok = k.finite("A1BAR", br.attach1_axial);
    const bool a2_ok = k.finite("A2BAR", br.attach2_axial);
    const bool b1_ok = k.finite("B1BAR", br.attach1_lateral);
    const bool b2_ok = k.finite("B2BAR", br.attach2_lateral);
    const bool pts_ok = a1_ok && a2_ok && b1_ok && b2_ok;
    if (pts_ok) {
        const double a1 = br.attach1_axial, b1 = br.attach1_lateral;
        const double a2 = br.attach2_axial, b2 = br.attach2_lateral;
        const auto point = [](double a, double b) { return "(" + fmt(a) + ", " + fmt(b) + ")"; };
        const double l1 = std::hypot(a1, b1);
        const double l2 = std::hypot(a2, b2);
        const double dl = std::hypot(a2 - a1, b2 - b1);
        if (!(l1 > 0)) {
            k.add("A1BAR,B1BAR",
                  "expected attach point 1 away from the body-axes origin, found it at the origin");
        }
        if (!(l2 > 0)) {
            k.add("A2BAR,B2BAR",
                  "expected attach point 2 away from the body-axes origin, found it at the origin");
        }
        if (!(dl > 0)) {
            k.add("A1BAR,A2BAR,B1BAR,B2BAR",
                  "expected two distinct attach points, found both at " + point(a1, b1));
        }
        if (dl > 0 && lh1_ok && lh2_ok) {
            const double lh1 = br.leg1_length, lh2 = br.leg2_length;
            if (!(lh1 + lh2 > dl && std::abs(lh1 - lh2) < dl)) {
                k.add("LH1,LH2",
                      "expected LH1 + LH2 > DL and |LH1 - LH2| < DL, with DL = " + fmt(dl) +
                          " the distance between the attach points, found LH1 = " + fmt(lh1) +
                          ", LH2 = " + fmt(lh2) +
                          " (bridle legs cannot form a triangle with the attach points)");
            }
        }
        if (l1 > 0 && l2 > 0 && dl > 0) {
            // (P2 - P1) x (O - P1) < 0: the origin O lies to the right of P1 -> P2.
            const double cross = (a2 - a1) * (0 - b1) - (b2 - b1) * (0 - a1);
            if (!(cross < 0)) {
                k.add("A1BAR,A2BAR,B1BAR,B2BAR",
                      "expected the body-axes origin to the right of the line from attach point "
                      "1 " +
                          point(a1, b1) + " to attach point 2 " + point(a2, b2) +
                          " (manual Figure 6), found it " +
                          (cross > 0 ? "on the left; swap the attach points"
                                     : "on that line; move an attach point"));
            }
        }
    }

    // Suspension lines (section III-3, Figure 9) and bridle stiffness.
    const auto& sl = c.suspension;
    const bool ls1_ok = k.positive("LS1", sl.line1_length);
    const bool ls2_ok = k.positive("LS2", sl.line2_length);
    const bool dlp_ok = k.positive("DLP", sl.skirt_span);
    k.positive("KH1", br.leg1_stiffness);
    k.positive("KH2", br.leg2_stiffness);
    if (ls1_ok && ls2_ok && dlp_ok) {
        const double ls1 = sl.line1_length, ls2 = sl.line2_length, dlp = sl.skirt_span;
        if (!(ls1 + ls2 > dlp && std::abs(ls1 - ls2) < dlp)) {
            k.add("LS1,LS2", "expected LS1 + LS2 > DLP and |LS1 - LS2| < DLP = " + fmt(dlp) +
                                 ", found LS1 = " + fmt(ls1) + ", LS2 = " + fmt(ls2) +
                                 " (suspension lines cannot form a triangle with the skirt span)");
        }
    }
    return std::move(k.problems);
}

}  // namespace paraload
