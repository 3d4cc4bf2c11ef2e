// What a run reports about itself as it goes (RunResult::diagnostics):
// tables read past an end, bridle iterations that did not converge, a riser
// pulling from behind the bridle, and the fatal fault that stops a run; and
// the helpers that describe a state in those messages. Shared by the
// fixed-step and the adaptive runs.
#pragma once

#include <optional>
#include <string>

#include "paraload/dynamics/equations_of_motion.hpp"
#include "paraload/dynamics/model.hpp"
#include "paraload/run/run_result.hpp"

namespace paraload::run_internal {

// "X=... Z=... THE=... XD=..." (the 12 state variables, FORTRAN names).
std::string format_state(const State& s);
bool finite(const State& s);
// The first non-finite quantity of an evaluation ("TENS", "XDD", ...), or nullptr.
const char* non_finite(const Evaluation& e);
// A number as an ostream with this precision writes it.
std::string fmt(double v, int precision = 6);

// Collects the diagnostics of one run; each kind of warning is reported
// in full the first few times, then counted.
class RunDiagnostics {
  public:
    RunDiagnostics(RunResult& r, const Model& m) : result_(r), model_(m) {}

    // Every evaluation of the run passes here.
    void check(double t, const Evaluation& e);
    // The run's fatal fault: held until finish(), so that it is the last
    // diagnostic of the run, after the counts.
    void fatal(double t, const char* code, const std::string& message);
    // The counts of what was reported only the first times, then the fatal.
    void finish();

    long not_converged() const { return not_converged_; }

  private:
    static constexpr long kDetailed = 20;
    void add(Diagnostic::Severity s, double t, const char* code, std::string message) {
        result_.diagnostics.push_back({s, t, result_.rows, code, std::move(message)});
    }
    RunResult& result_;
    const Model& model_;
    unsigned reported_ranges_ = 0;
    long not_converged_ = 0;
    double last_not_converged_ = 0;  // time of the last failed iteration
    long behind_bridle_ = 0;
    double last_behind_bridle_ = 0;
    std::optional<Diagnostic> fatal_;
};

}  // namespace paraload::run_internal
