#include "paraload/input/validation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>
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

// How a problem names an input and its elements: by FORTRAN name
// ("SSPI(3)", "CCA(2,5)") or by key path ("...area[3]", "...axial[2][5]").
struct Name {
    std::string base;
    bool path = false;
    std::string at(std::size_t i) const {
        return path ? base + "[" + std::to_string(i + 1) + "]"
                    : base + "(" + std::to_string(i + 1) + ")";
    }
    std::string at(std::size_t i, std::size_t j) const {
        return path ? base + "[" + std::to_string(i + 1) + "][" + std::to_string(j + 1) + "]"
                    : base + "(" + std::to_string(i + 1) + "," + std::to_string(j + 1) + ")";
    }
};

Name name_of(const InputRow& row, bool by_path) {
    return {std::string(by_path ? row.path : row.fortran), by_path};
}

class Checker {
  public:
    explicit Checker(bool by_path = false) : by_path_(by_path) {}

    std::vector<InputProblem> problems;
    // The inputs refused (FORTRAN names, without index): their relations are
    // not checked.
    std::set<std::string> refused;

    void add(std::string field, std::string message) {
        problems.push_back(InputProblem{{}, {}, std::move(field), std::move(message)});
    }
    bool ok(std::string_view fortran) const { return !refused.count(std::string(fortran)); }

    // One value of `row`: finite, its sign, its plausible range. `scale`
    // converts the stored value to the deck's unit for the message.
    bool value(const InputRow& row, const std::string& field, double v) {
        const double scale = row.angular() ? kDegPerRad : 1.0;
        if (!std::isfinite(v)) {
            add(field, "expected a finite number, found " + fmt(v * scale));
            return false;
        }
        if (row.sign == Sign::positive && !(v > 0)) {
            add(field, "expected a number > 0, found " + fmt(v * scale));
            return false;
        }
        if (row.sign == Sign::non_negative && !(v >= 0)) {
            add(field, "expected a number ≥ 0, found " + fmt(v * scale));
            return false;
        }
        return in_range(row, field, v);
    }

    bool in_range(const InputRow& row, const std::string& field, double v) {
        if (v >= row.low && v <= row.high) return true;
        const std::string range = range_text(row);
        add(field, "expected a number " + std::string(range.front() == '[' ? "in " : "") + range +
                       " (" + std::string(row.range_reason) + "), found " +
                       fmt(v * (row.angular() ? kDegPerRad : 1.0)));
        return false;
    }

    bool steps(const InputRow& row, const std::string& field, int n) {
        if (n < 1) {
            add(field, "expected a whole number of steps ≥ 1, found " + std::to_string(n));
            return false;
        }
        return in_range(row, field, n);
    }

    // Breakpoints of a table: at least one, finite, strictly increasing, in range.
    bool abscissae(const InputRow& row, const std::vector<double>& x) {
        return increasing(row, x, row.angular() ? kDegPerRad : 1.0, true);
    }

    // Values of a table: each finite, of the row's sign and in its range.
    bool ordinates(const InputRow& row, const std::vector<double>& y) {
        const Name name = name_of(row, by_path_);
        bool ok = true;
        for (std::size_t i = 0; i < y.size(); ++i) ok = value(row, name.at(i), y[i]) && ok;
        return ok;
    }

    // One value per breakpoint of the abscissa.
    bool same_length(const InputRow& row, const std::vector<double>& y, std::size_t points,
                     const InputRow& x) {
        if (y.size() == points) return true;
        add(std::string(row.fortran), "expected " + std::to_string(points) + " values (one per " +
                                          std::string(x.fortran) + " point), found " +
                                          std::to_string(y.size()));
        return false;
    }

    // The Mach numbers of a body's tables: ≥ 0, increasing, in range.
    bool mach(const InputRow& row, const std::vector<double>& m) {
        if (!increasing(row, m)) return false;
        const Name name = name_of(row, by_path_);
        bool ok = true;
        for (std::size_t i = 0; i < m.size(); ++i) {
            if (m[i] < 0) {
                add(name.at(i), "expected a Mach number ≥ 0, found " + fmt(m[i]));
                ok = false;
            } else if (!in_range(row, name.at(i), m[i])) {
                ok = false;
            }
        }
        return ok;
    }

    // The angles of attack of a body's tables: increasing, in [0, 180] degrees.
    bool alpha(const InputRow& row, const std::vector<double>& a) {
        if (!increasing(row, a, kDegPerRad)) return false;
        const Name name = name_of(row, by_path_);
        bool ok = true;
        for (std::size_t j = 0; j < a.size(); ++j) {
            const double deg = a[j] * kDegPerRad;
            if (deg < -1e-9 || deg > 180 + 1e-9) {
                add(name.at(j),
                    "expected an angle of attack in [0, 180] degrees, found " + fmt(deg));
                ok = false;
            }
        }
        return ok;
    }

    // The values of a coefficient table: finite and in range.
    void grid_values(const InputRow& row, const Table2D& t) {
        const Name name = name_of(row, by_path_);
        for (std::size_t i = 0; i < t.mach.size(); ++i) {
            for (std::size_t j = 0; j < t.alpha.size(); ++j) {
                const std::size_t k = i * t.alpha.size() + j;
                if (k < t.values.size()) value(row, name.at(i, j), t.values[k]);
            }
        }
    }

    // The four coefficient tables of one body and their shared grids.
    void aero(const Case& c, const AeroTables& a, std::string_view body) {
        const std::string prefix = std::string(body) + ".aero.";
        const InputRow& mach_row = *find_input(prefix + "mach");
        const InputRow& alpha_row = *find_input(prefix + "alpha");
        const Table2D& grid = a.axial;
        mach(mach_row, grid.mach);
        alpha(alpha_row, grid.alpha);
        const InputRow* first = nullptr;
        for (const char* n : {"axial", "normal", "moment", "damping_moment"}) {
            const InputRow& row = *find_input(prefix + n);
            const Table2D& t = row.access.grid(const_cast<Case&>(c));
            if (first == nullptr) {
                first = &row;
            } else if (t.mach != grid.mach || t.alpha != grid.alpha) {
                add(std::string(row.fortran), "expected the " + std::string(mach_row.fortran) +
                                                  " x " + std::string(alpha_row.fortran) +
                                                  " grid of " + std::string(first->fortran) +
                                                  ", found a different grid");
                continue;
            }
            const auto want = t.mach.size() * t.alpha.size();
            if (t.values.size() != want) {
                add(std::string(row.fortran), "expected " + std::to_string(t.mach.size()) + " x " +
                                                  std::to_string(t.alpha.size()) + " = " +
                                                  std::to_string(want) + " values, found " +
                                                  std::to_string(t.values.size()));
                continue;
            }
            grid_values(row, t);
        }
    }

    // Every input's own checks, in the order of the deck's cards.
    void rows(const Case& c) {
        Case& m = const_cast<Case&>(c);  // read only: the access is by reference
        for (const InputRow* r : deck_order()) {
            const InputRow& row = *r;
            const std::size_t before = problems.size();
            switch (row.kind) {
                case InputKind::text:
                    break;
                case InputKind::real:
                    value(row, std::string(row.fortran), row.access.real(m));
                    break;
                case InputKind::integer:
                    steps(row, std::string(row.fortran), row.access.integer(m));
                    break;
                case InputKind::column:
                    if (row.path.ends_with(".aero.mach")) {
                        aero(
                            c,
                            row.path.starts_with("forebody") ? c.forebody.aero : c.decelerator.aero,
                            row.path.substr(0, row.path.find('.')));
                    } else if (row.path.ends_with(".aero.alpha")) {
                        // checked with the Mach numbers
                    } else if (row.abscissa.empty()) {
                        abscissae(row, row.access.column(m));
                    } else {
                        const InputRow& x = *find_input(row.abscissa);
                        const auto& y = row.access.column(m);
                        same_length(row, y, x.access.column(m).size(), x);
                        ordinates(row, y);
                    }
                    break;
                case InputKind::grid:
                    break;  // with the Mach numbers
                case InputKind::flag:
                case InputKind::triggers:
                    break;  // rows of the opening's tables: table_rows()
            }
            if (problems.size() > before) refused.insert(std::string(row.fortran));
        }
    }

  private:
    // At least one point, each finite and above the one before; each in the
    // row's range too when asked (the Mach and angle checks test their own
    // bounds after this). Problems in the order of the points.
    bool increasing(const InputRow& row, const std::vector<double>& x, double scale = 1,
                    bool in_row_range = false) {
        const Name name = name_of(row, by_path_);
        if (x.empty()) {
            add(name.base, "expected at least one point, found none");
            return false;
        }
        bool ok = true;
        for (std::size_t i = 0; i < x.size(); ++i) {
            if (!std::isfinite(x[i])) {
                add(name.at(i), "expected a finite number, found " + fmt(x[i] * scale));
                ok = false;
            } else if (i > 0 && std::isfinite(x[i - 1]) && !(x[i] > x[i - 1])) {
                add(name.at(i), "expected abscissae in increasing order, found " +
                                    fmt(x[i] * scale) + " after " + name.at(i - 1) + " = " +
                                    fmt(x[i - 1] * scale));
                ok = false;
            } else if (in_row_range && !in_range(row, name.at(i), x[i])) {
                ok = false;
            }
        }
        return ok;
    }

    bool by_path_;
};

void relations(Checker& k, const Case& c) {
    // Reaction control.
    const auto& rc = c.reaction_control;
    if (k.ok("THEDU") && k.ok("THEDL") && rc.rate_on < rc.rate_off) {
        k.add("THEDU", "expected THEDU ≥ THEDL = " + fmt(rc.rate_off * kDegPerRad) +
                           " deg/s, found " + fmt(rc.rate_on * kDegPerRad) + " deg/s" +
                           " (the thruster would turn off above the rate that turns it on)");
    }

    // Forebody.
    const auto& fb = c.forebody;
    if (k.ok("XBAR") && k.ok("ZBAR") && k.ok("M") && k.ok("IY")) {
        const double offset = fb.mass * (fb.cg_axial * fb.cg_axial + fb.cg_lateral * fb.cg_lateral);
        if (!(fb.pitch_inertia > offset)) {
            k.add("IY", "expected IY > M*(XBAR^2 + ZBAR^2) = " + fmt(offset) +
                            " (IY is about the body-axes origin, not the c.g.; otherwise the "
                            "forebody's mass matrix is singular), found " +
                            fmt(fb.pitch_inertia));
        }
    }

    // Run control.
    const auto& run = c.run;
    // The time advances by DT/2 per half step (as the listing does): a step
    // below the resolution of the run's times would leave T standing still.
    const double latest = std::max(std::fabs(run.start_time), std::fabs(run.end_time));
    for (const auto& [field, dt] : {std::pair{"DT1", run.step1}, std::pair{"DT2", run.step2}}) {
        if (!k.ok(field)) continue;
        if (std::isfinite(latest) && !(latest + dt / 2 > latest) && latest > 0) {
            k.add(field,
                  "expected a step that advances the time (T + DT/2 > T up to |T|, |TTT| = " +
                      fmt(latest) + " s), found " + fmt(dt) +
                      ", below the resolution of the run's times");
        }
    }
    const bool times_ok = k.ok("T") && k.ok("TTT");
    if (times_ok && !(run.end_time > run.start_time)) {
        k.add("TTT", "expected TTT > T = " + fmt(run.start_time) + ", found " + fmt(run.end_time) +
                         " (end time TTT before the start T)");
    } else if (times_ok) {
        // Under rk4 DT is the step, under the adaptive methods the print
        // spacing: longer than the run, it prints nothing after the start.
        const double length = run.end_time - run.start_time;
        if (k.ok("DT1") && run.step1 > length) {
            k.add("DT1", "expected DT1 ≤ TTT - T = " + fmt(length) +
                             " s (the integration step under rk4, the print spacing under "
                             "dopri5 and ros34pw2: no longer than the run), found " +
                             fmt(run.step1));
        }
        if (k.ok("DT2") && k.ok("TDTC") && run.step_switch_time < run.end_time &&
            run.step2 > length) {
            k.add("DT2", "expected DT2 ≤ TTT - T = " + fmt(length) +
                             " s (the step or print spacing after TDTC: no longer than the "
                             "run), found " +
                             fmt(run.step2));
        }
    }
    const auto& inf = c.decelerator.inflation;
    if (k.ok("TTI") && k.ok("T") && !inf.time.empty() && inf.time.front() > run.start_time) {
        k.add("TTI(1)", "expected TTI(1) ≤ T = " + fmt(run.start_time) +
                            " s (the inflation schedule must cover the start of the run), found " +
                            fmt(inf.time.front()));
    }
    if (k.ok("Z") && k.ok("HHH") && !(run.end_altitude < c.initial.altitude)) {
        k.add("HHH", "expected HHH < Z = " + fmt(c.initial.altitude) +
                         " m (the end altitude below the start: the run would end at once), "
                         "found " +
                         fmt(run.end_altitude));
    }

    // Bridle (section III-2, Figure 6).
    const auto& br = c.bridle;
    const bool lh1_ok = k.ok("LH1");
    const bool lh2_ok = k.ok("LH2");
    if (k.ok("A1BAR") && k.ok("A2BAR") && k.ok("B1BAR") && k.ok("B2BAR")) {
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

    // Suspension lines (section III-3, Figure 9).
    const auto& sl = c.suspension;
    if (k.ok("LS1") && k.ok("LS2") && k.ok("DLP")) {
        const double ls1 = sl.line1_length, ls2 = sl.line2_length, dlp = sl.skirt_span;
        if (!(ls1 + ls2 > dlp && std::abs(ls1 - ls2) < dlp)) {
            k.add("LS1,LS2", "expected LS1 + LS2 > DLP and |LS1 - LS2| < DLP = " + fmt(dlp) +
                                 ", found LS1 = " + fmt(ls1) + ", LS2 = " + fmt(ls2) +
                                 " (suspension lines cannot form a triangle with the skirt span)");
        }
    }

    // The riser's spring-mass mode, with the stiffest spring and the lightest
    // decelerator (its least added mass).
    const auto& ks = c.riser.spring_constant.y;
    if (k.ok("KKS") && k.ok("KH1") && k.ok("KH2") && k.ok("M") && k.ok("MP") && k.ok("MMA") &&
        !ks.empty()) {
        std::string stiffest = "KKS";
        double k_max = *std::max_element(ks.begin(), ks.end());
        if (br.leg1_stiffness > k_max) k_max = br.leg1_stiffness, stiffest = "KH1";
        if (br.leg2_stiffness > k_max) k_max = br.leg2_stiffness, stiffest = "KH2";
        double light = c.decelerator.mass;
        if (!inf.added_mass.empty())
            light += *std::min_element(inf.added_mass.begin(), inf.added_mass.end());
        const double omega = std::sqrt(k_max * (1 / fb.mass + 1 / light));
        const double period = 2 * std::numbers::pi / omega;
        if (!(period >= kShortestRiserPeriod)) {
            k.add(stiffest + ",MP",
                  "expected a riser spring-mass period 2 pi/omega ≥ " + fmt(kShortestRiserPeriod) +
                      " s, with omega = sqrt(K (1/M + 1/(MP + min MMA))) for the stiffest "
                      "spring " +
                      stiffest + " = " + fmt(k_max) + " N/m and the lightest decelerator " +
                      fmt(light) + " kg, found " + fmt(period) +
                      " s (no integrator can step through that mode: a softer riser or heavier "
                      "bodies)");
        }
    }
}

// The own checks of the rows of optional and repeated tables (the opening's),
// for every entry the case has, named by path: they are not in a deck.
void table_rows(Checker& k, const Case& c) {
    Case& m = const_cast<Case&>(c);  // read only
    for (const InputRow& row : input_schema()) {
        if (row.table == nullptr || row.kind != InputKind::real) continue;
        if (!input_absent(c, row, 0).empty()) continue;
        const std::size_t n = row.table->count(c);
        for (std::size_t i = 0; i < n; ++i)
            k.value(row, entry_path(row, i), row.access.real_in(m, i));
    }
}

}  // namespace

std::vector<InputProblem> validate_case(const Case& c) {
    Checker k;
    k.rows(c);
    table_rows(k, c);
    relations(k, c);
    return std::move(k.problems);
}

std::vector<InputProblem> check_input(const Case& c, const InputRow& row, std::size_t index) {
    Checker k(true);
    Case& m = const_cast<Case&>(c);  // read only
    const std::string path = entry_path(row, index);
    if (row.table != nullptr) {
        if (const std::string absent = input_absent(c, row, index); !absent.empty())
            k.add(path, absent);
        else if (row.kind == InputKind::real)
            k.value(row, path, row.access.real_in(m, index));
        return std::move(k.problems);
    }
    switch (row.kind) {
        case InputKind::text:
        case InputKind::flag:
        case InputKind::triggers:
            break;
        case InputKind::real:
            k.value(row, path, row.access.real(m));
            break;
        case InputKind::integer:
            k.steps(row, path, row.access.integer(m));
            break;
        case InputKind::column:
            if (row.path.ends_with(".aero.mach"))
                k.mach(row, row.access.column(m));
            else if (row.path.ends_with(".aero.alpha"))
                k.alpha(row, row.access.column(m));
            else if (row.abscissa.empty())
                k.abscissae(row, row.access.column(m));
            else
                k.ordinates(row, row.access.column(m));
            break;
        case InputKind::grid:
            k.grid_values(row, row.access.grid(m));
            break;
    }
    return std::move(k.problems);
}

}  // namespace paraload
