#include "paraload/study/case_runner.hpp"

#include <exception>
#include <limits>

#include "paraload/dynamics/model.hpp"
#include "paraload/run/run_control.hpp"
#include "paraload/study/schema_inputs.hpp"

namespace paraload::study {

const std::vector<std::string>& case_output_names() {
    static const std::vector<std::string> names = {
        "peak_tension_N",
        "peak_tension_time_s",
        "peak_axial_load_g",
        "peak_normal_load_g",
        "decelerator_peak_axial_load_g",
        "decelerator_peak_normal_load_g",
        "peak_dynamic_pressure_Pa",
        "decelerator_peak_dynamic_pressure_Pa",
        "max_abs_alpha_deg",
        "decelerator_max_abs_alpha_deg",
        "bridle_slack_intervals",
        "riser_slack_intervals",
        "end_reason",
        "end_time_s",
        "rhs_evaluations",
    };
    return names;
}

namespace {
double peak(const Peak& p) {
    return p.observed ? p.magnitude : std::numeric_limits<double>::quiet_NaN();
}
}  // namespace

std::vector<double> case_outputs(const RunSummary& s) {
    return {s.tension.magnitude, s.tension.time, peak(s.axial_load), peak(s.normal_load),
            peak(s.decel_axial_load), peak(s.decel_normal_load), peak(s.dynamic_pressure),
            peak(s.decel_dynamic_pressure), peak(s.alpha), peak(s.decel_alpha),
            static_cast<double>(s.bridle_slack.size()), static_cast<double>(s.riser_slack.size()),
            static_cast<double>(static_cast<int>(s.end_reason)), s.end_time,
            // Less the printed rows' evaluations, which depend on what the
            // run records, not on the case: a rerun with a listing matches.
            static_cast<double>(s.rhs_evaluations - s.print_evaluations)};
}

StudyCaseRunner::StudyCaseRunner(CaseRun nominal, Dispersions dispersions, RunOverrides overrides)
    : nominal_(std::move(nominal)),
      dispersions_(std::move(dispersions)),
      overrides_(std::move(overrides)) {}

Case StudyCaseRunner::dispersed_case(std::span<const double> draws) const {
    Case c = nominal_.input;
    SchemaInputs inputs(c);
    apply_values(dispersions_, draws, inputs);
    return c;
}

CaseOutcome StudyCaseRunner::operator()(std::span<const double> draws) const {
    CaseOutcome outcome;
    CaseRun run = nominal_;
    try {
        run.input = dispersed_case(draws);
        const RunPlan p = plan(run, overrides_);
        const Model model = build_model(run.input, p.options);
        SummaryRecorder recorder(model);
        RunOutputs outputs;
        outputs.recorders.push_back(&recorder);
        outputs.keep_blocks = false;
        const RunResult result = run_case(model, 1, p.integrator, outputs);
        const RunSummary summary = recorder.finish(result, 0);
        outcome.outputs = case_outputs(summary);
        if (result.end_reason == EndReason::numerical_failure) {
            outcome.status = CaseStatus::numerical_failure;
            for (const Diagnostic& d : result.diagnostics)
                if (d.severity == Diagnostic::Severity::fatal) {
                    outcome.message = d.message;
                    break;
                }
        }
    } catch (const std::exception& e) {
        outcome.status = CaseStatus::failed;
        outcome.message = e.what();
        outcome.outputs.clear();
    }
    return outcome;
}

}  // namespace paraload::study
