#include "paraload/run/run_diagnostics.hpp"

#include <array>
#include <cmath>
#include <sstream>
#include <utility>

#include "paraload/integrate/state_vector.hpp"

namespace paraload::run_internal {
namespace {

struct TableRange {
    unsigned flag;
    const char* code;
    const char* what;
};
constexpr std::array<TableRange, 7> kTables{{
    {kForebodyMach, "table-range-forebody-mach", "forebody Mach number outside AAM"},
    {kForebodyAlpha, "table-range-forebody-alpha", "forebody |alpha| outside AALP"},
    {kDeceleratorMach, "table-range-decelerator-mach", "decelerator Mach number outside AAMP"},
    {kDeceleratorAlpha, "table-range-decelerator-alpha", "decelerator |alpha| outside AALPP"},
    {kInflationTime, "table-range-inflation-time", "time outside the inflation table TTI"},
    {kGustTime, "table-range-gust-time", "time outside the gust table TTG"},
    {kTensionTable, "table-range-tension", "riser tension outside the spring table TTENS"},
}};

}  // namespace

std::string format_state(const State& s) {
    std::ostringstream o;
    o.precision(9);
    o << "X=" << s.forebody.x << " Z=" << s.forebody.z << " THE=" << s.forebody.pitch
      << " XD=" << s.forebody.x_rate << " ZD=" << s.forebody.z_rate
      << " THED=" << s.forebody.pitch_rate << " XP=" << s.decelerator.x << " ZP=" << s.decelerator.z
      << " THEP=" << s.decelerator.pitch << " XPD=" << s.decelerator.x_rate
      << " ZPD=" << s.decelerator.z_rate << " THEPD=" << s.decelerator.pitch_rate;
    return o.str();
}

bool finite(const State& s) {
    for (double v : pack(s))
        if (!std::isfinite(v)) return false;
    return true;
}

// The first non-finite quantity of an evaluation, or nullptr.
const char* non_finite(const Evaluation& e) {
    const Acceleration& a = e.acceleration;
    const std::pair<const char*, double> q[] = {
        {"TENS", e.tether.tension},      {"DAMP", e.tether.damping_force},
        {"LT", e.tether.riser.LT},       {"XDD", a.forebody.x},
        {"ZDD", a.forebody.z},           {"THEDD", a.forebody.pitch},
        {"XPDD", a.decelerator.x},       {"ZPDD", a.decelerator.z},
        {"THEPDD", a.decelerator.pitch},
    };
    for (const auto& [name, v] : q)
        if (!std::isfinite(v)) return name;
    return nullptr;
}

std::string fmt(double v, int precision) {
    std::ostringstream o;
    o.precision(precision);
    o << v;
    return o.str();
}

void RunDiagnostics::check(double t, const Evaluation& e) {
    const double deg = model_.k.degrees_per_radian;
    for (const TableRange& tr : kTables) {
        if (!(e.out_of_range & tr.flag) || (reported_ranges_ & tr.flag)) continue;
        reported_ranges_ |= tr.flag;
        std::ostringstream o;
        o.precision(6);
        o << tr.what << " (";
        switch (tr.flag) {
            case kForebodyMach:
                o << "AM = " << e.forebody.mach;
                break;
            case kForebodyAlpha:
                o << "ALPHA = " << e.forebody.alpha * deg << " deg";
                break;
            case kDeceleratorMach:
                o << "AMP = " << e.decelerator.mach;
                break;
            case kDeceleratorAlpha:
                o << "ALPHAP = " << e.decelerator.alpha * deg << " deg";
                break;
            case kTensionTable:
                o << "TENS = " << e.tether.tension << " N";
                break;
            default:
                o << "T = " << t << " s";
                break;
        }
        o << "); the table's end value is held from here on (first at T = " << t << " s)";
        add(Diagnostic::Severity::warning, t, tr.code, o.str());
    }
    if (e.tether.behind_bridle) {
        // Outside the bridle model (docs/deviations.md, section 5): the
        // loads from here are the model's, not a physical bridle's.
        if (++behind_bridle_ == 1) {
            std::ostringstream o;
            o.precision(6);
            o << "the riser pulls from behind the bridle at T = " << t
              << " s (PHI = " << pull_off_angle(e.tether) * deg
              << " deg, TENS = " << e.tether.tension
              << " N): the bridle model does not hold there (docs/deviations.md, section 5)";
            add(Diagnostic::Severity::warning, t, "riser-behind-bridle", o.str());
        }
        last_behind_bridle_ = t;
    }
    if (!e.tether.converged) {
        ++not_converged_;
        last_not_converged_ = t;
        if (not_converged_ <= kDetailed) {
            std::ostringstream o;
            o.precision(6);
            o << "bridle iteration did not converge in " << e.tether.passes
              << " passes at T = " << t << " s (PHI = " << pull_off_angle(e.tether) * deg
              << " deg, TENS = " << e.tether.tension << " N)";
            add(Diagnostic::Severity::warning, t, "bridle-not-converged", o.str());
        }
    }
}

void RunDiagnostics::fatal(double t, const char* code, const std::string& message) {
    fatal_ = Diagnostic{Diagnostic::Severity::fatal, t, result_.rows, code, message};
}

void RunDiagnostics::finish() {
    if (not_converged_ > kDetailed) {
        add(Diagnostic::Severity::warning, last_not_converged_, "bridle-not-converged-count",
            "bridle iteration did not converge at " + std::to_string(not_converged_) +
                " calls in all (the first " + std::to_string(kDetailed) + " listed)");
    }
    if (behind_bridle_ > 0) {
        add(Diagnostic::Severity::warning, last_behind_bridle_, "riser-behind-bridle-count",
            "the riser pulled from behind the bridle at " + std::to_string(behind_bridle_) +
                " calls in all, the last at T = " + fmt(last_behind_bridle_) + " s");
    }
    if (fatal_) result_.diagnostics.push_back(std::move(*fatal_));
    fatal_.reset();
}

}  // namespace paraload::run_internal
