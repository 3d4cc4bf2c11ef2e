// paraload run: read a deck or case file whole, then run each case, writing
// the listing, CSV, summary and plots it asks for.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>

#include "commands.hpp"
#include "default_case.hpp"
#include "output_file.hpp"
#include "paraload/dynamics/model.hpp"
#include "paraload/io/case/case_file.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/io/input_error.hpp"
#include "paraload/io/output/csv_writer.hpp"
#include "paraload/io/output/listing_writer.hpp"
#include "paraload/io/output/plots.hpp"
#include "paraload/io/output/progress.hpp"
#include "paraload/io/output/summary_json.hpp"
#include "paraload/run/plan.hpp"
#include "paraload/run/run_control.hpp"
#include "paraload/run/run_summary.hpp"

namespace paraload::app {
namespace {

struct Job {
    std::string name;  // for messages
    std::vector<CaseRun> runs;
    CaseOutputs outputs;
};

bool is_case_file(const std::string& path) {
    return std::filesystem::path(path).extension() == ".toml";
}

// Every run of a deck runs the 1973 equations unless told otherwise.
std::vector<CaseRun> runs_of(const Deck& deck) {
    std::vector<CaseRun> runs;
    for (const Case& c : deck.runs) runs.push_back({c, ModelOptions::listing_1973(), {}, {}});
    return runs;
}

Job read_job(const RunArgs& a) {
    if (a.input.empty()) {
        std::cerr << "paraload: no input given; running the built-in sample case, the manual's "
                     "sample deck (examples/sample.deck)\n";
        return {
            "examples/sample.deck", runs_of(parse_deck(kDefaultDeck, "examples/sample.deck")), {}};
    }
    if (is_case_file(a.input)) {
        CaseFile f = read_case_file(a.input);
        return {a.input, std::move(f.runs), f.outputs};
    }
    return {a.input, runs_of(read_deck_file(a.input)), {}};
}

// The command line's overrides of what the input says (run/plan.hpp has
// the precedence).
RunOverrides overrides_of(const RunArgs& a) {
    RunOverrides o;
    if (!a.equations.empty())
        o.equations = a.equations == "manual" ? EquationSet::manual : EquationSet::listing_1973;
    if (!a.rcs.empty()) o.reaction_control = a.rcs == "on";
    for (const std::string& s : a.switches) {
        const auto eq = s.find('=');
        o.switches.emplace_back(s.substr(0, eq), s.substr(eq + 1) == "on");
    }
    if (!a.integrator.empty()) o.method = parse_method(a.integrator);
    if (a.rtol > 0) o.rtol = a.rtol;
    if (a.atol > 0) o.atol = a.atol;
    if (a.max_step > 0) o.max_step = a.max_step;
    if (a.rk4_stability == "warn") o.rk4_stability = IntegratorSettings::Rk4Stability::warn;
    if (a.rk4_stability == "off") o.rk4_stability = IntegratorSettings::Rk4Stability::off;
    if (a.rk4_stability == "stop") o.rk4_stability = IntegratorSettings::Rk4Stability::stop;
    o.outputs = {a.csv, a.listing, a.summary, a.plots};
    return o;
}

void print_stats(std::ostream& out, int run, const RunResult& r) {
    const IntegratorStats& s = r.stats;
    const std::string jacobian = s.method == IntegrationMethod::ros34pw2
                                     ? ", " + std::to_string(s.jacobian_evaluations) + " Jacobian"
                                     : std::string();
    out << "run " << run << " stats: " << method_name(s.method) << ", " << s.accepted_steps
        << " steps (" << s.rejected_steps << " rejected, from " << s.smallest_step << " to "
        << s.largest_step << " s), " << s.evaluations << " evaluations (" << s.step_evaluations
        << " steps, " << s.event_evaluations << " events, " << s.peak_evaluations << " peak, "
        << s.print_evaluations << " printing" << jacobian << "), " << s.events << " events, "
        << s.wall_time << " s wall time\n";
    for (const Event& e : r.events)
        out << "  event at T = " << e.time << " s: " << event_kind_name(e.kind) << ": "
            << e.description << (e.located ? "" : " (to one step)") << '\n';
}

}  // namespace

int run_command(const RunArgs& a) {
    // Read and check the whole input before anything runs or is written.
    Job job = read_job(a);
    // Every run's model options and integrator before anything runs or is written.
    const RunOverrides overrides = overrides_of(a);
    std::vector<ModelOptions> options;
    std::vector<IntegratorSettings> integrators;
    for (const CaseRun& run : job.runs) {
        RunPlan p = plan(run, overrides, job.outputs);
        options.push_back(p.options);
        integrators.push_back(p.integrator);
    }
    const CaseOutputs outputs = plan_outputs(job.outputs, overrides.outputs);
    const std::string& csv_path = outputs.csv;
    const std::string& listing_path = outputs.listing;
    const std::string& summary_path = outputs.summary;
    const std::string& plots_dir = outputs.plots;

    std::optional<OutputFile> csv, listing, summary;
    if (!csv_path.empty()) csv.emplace(csv_path);
    if (!listing_path.empty()) listing.emplace(listing_path);
    if (!summary_path.empty()) summary.emplace(summary_path);
    std::ostream& list_out = listing ? listing->stream() : std::cout;
    if (csv) write_csv_header(csv->stream());

    Progress progress(std::cerr);
    std::vector<RunSummary> summaries;
    std::vector<std::string> equations;
    bool failed = false;
    int run_number = 0;
    for (const CaseRun& run : job.runs) {
        const Model model = build_model(run.input, options[static_cast<std::size_t>(run_number)]);
        const IntegratorSettings& integrator = integrators[static_cast<std::size_t>(run_number)];
        ++run_number;
        equations.emplace_back(equation_set_name(model.options.equations));
        SummaryRecorder recorder(model);
        progress.begin_run(run_number, model.input.run.end_time);
        const StepObserver observer = combine_observers({recorder.observer(), progress.observer()});
        const auto start = std::chrono::steady_clock::now();
        const RunResult result = run_case(model, run_number, integrator, &observer);
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        progress.finish();
        summaries.push_back(recorder.finish(result, wall));

        write_listing(list_out, model.input, result);
        if (csv) write_csv_rows(csv->stream(), result);
        if (!a.quiet) print_summary(std::cerr, summaries.back());
        if (a.stats) print_stats(std::cerr, run_number, result);
        for (const Diagnostic& d : result.diagnostics) {
            if (d.severity != Diagnostic::Severity::fatal) continue;
            std::cerr << job.name << ": run " << run_number << ": " << d.message << '\n';
            failed = true;
        }
        if (!plots_dir.empty() && !failed) {
            std::filesystem::create_directories(plots_dir);
            for (const std::string& f : write_plots(plots_dir, plot_data(result, model.input)))
                if (!a.quiet) std::cerr << "plot: " << f << '\n';
        }
        if (failed) break;
    }
    if (summary) {
        const bool same = std::all_of(equations.begin(), equations.end(),
                                      [&](const std::string& e) { return e == equations[0]; });
        write_summary_json(summary->stream(), summaries,
                           {job.name, same && !equations.empty() ? equations[0] : ""});
    }
    for (auto* f : {&csv, &listing, &summary}) {
        if (!*f) continue;
        const std::string name = (*f)->finish(!failed);
        if (failed) std::cerr << "incomplete output left in " << name << '\n';
    }
    return failed ? kExitNumericalFailure : kExitOk;
}

}  // namespace paraload::app
