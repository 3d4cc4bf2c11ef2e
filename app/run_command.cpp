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

// The command line's --equations, --rcs and --switch over what the input
// says: --equations replaces the set and re-applies the switches the case
// file sets; --rcs and --switch come last.
ModelOptions options_for(const CaseRun& run, const RunArgs& a) {
    ModelOptions o = run.options;
    if (!a.equations.empty()) {
        o = ModelOptions::for_set(a.equations == "manual" ? EquationSet::manual
                                                          : EquationSet::listing_1973);
        for (const auto& [name, value] : run.switches) set_switch(o, name, value);
    }
    if (!a.rcs.empty()) o.reaction_control = a.rcs == "on";
    for (const std::string& s : a.switches) {
        const auto eq = s.find('=');
        set_switch(o, s.substr(0, eq), s.substr(eq + 1) == "on");
    }
    return o;
}

// The integrator of one run: default_integrator() for its equations, then
// the case file's [integration] table, then the command line. A conflict
// the command line makes (--equations 1973 over a case's dopri5) is a usage
// error; one the case makes alone was refused by the reader.
IntegratorSettings integrator_for(const ModelOptions& o, const CaseIntegration& c,
                                  const RunArgs& a) {
    // The defaults differ by method only (rtol = atol = 1e-6, max_step = 1 s).
    IntegratorSettings s = default_integrator(o);
    if (!a.integrator.empty()) {
        s.method = *parse_method(a.integrator);
    } else if (c.method) {
        s.method = *c.method;
    }
    if (c.rtol) s.rtol = *c.rtol;
    if (c.atol) s.atol = *c.atol;
    if (c.max_step) s.max_step = *c.max_step;
    if (c.rk4_stability) s.rk4_stability = *c.rk4_stability;
    if (a.rtol > 0) s.rtol = a.rtol;
    if (a.atol > 0) s.atol = a.atol;
    if (a.max_step > 0) s.max_step = a.max_step;
    if (a.rk4_stability == "warn") s.rk4_stability = IntegratorSettings::Rk4Stability::warn;
    if (a.rk4_stability == "off") s.rk4_stability = IntegratorSettings::Rk4Stability::off;
    if (a.rk4_stability == "stop") s.rk4_stability = IntegratorSettings::Rk4Stability::stop;
    if (auto problem = integrator_problem(s, o)) {
        const bool from_case = a.integrator.empty() && c.method;
        throw std::invalid_argument(
            *problem + (from_case
                            ? " (integration.method = \"" + std::string(method_name(s.method)) +
                                  "\" in the case file, with the equations the command "
                                  "line chose)"
                            : std::string()));
    }
    return s;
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

// One run with its recorders: the summary and the progress always; the CSV
// streamed into its file as the rows are made; every printed block kept
// only when the listing or the plots need them (otherwise the run's memory
// does not grow with its length).
RunResult run_recorded(const Model& model, int run_number, const IntegratorSettings& integrator,
                       SummaryRecorder& summary, Progress& progress, std::ostream* csv,
                       bool keep_blocks) {
    const StepObserver observer = progress.observer();
    std::optional<CsvRecorder> csv_rows;
    RunOutputs outputs;
    outputs.observer = &observer;
    outputs.recorders.push_back(&summary);
    if (csv) outputs.recorders.push_back(&csv_rows.emplace(model, *csv, run_number));
    outputs.keep_blocks = keep_blocks;
    return run_case(model, run_number, integrator, outputs);
}

std::string pick(const std::string& from_command_line, const std::string& from_case) {
    return from_command_line.empty() ? from_case : from_command_line;
}

}  // namespace

int run_command(const RunArgs& a) {
    // Read and check the whole input before anything runs or is written.
    Job job = read_job(a);
    // Every run's model options and integrator before anything runs or is written.
    std::vector<ModelOptions> options;
    std::vector<IntegratorSettings> integrators;
    for (const CaseRun& run : job.runs) {
        options.push_back(options_for(run, a));
        integrators.push_back(integrator_for(options.back(), run.integration, a));
    }
    const std::string csv_path = pick(a.csv, job.outputs.csv);
    const std::string listing_path = pick(a.listing, job.outputs.listing);
    const std::string summary_path = pick(a.summary, job.outputs.summary);
    const std::string plots_dir = pick(a.plots, job.outputs.plots);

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
        const auto start = std::chrono::steady_clock::now();
        const RunResult result = run_recorded(model, run_number, integrator, recorder, progress,
                                              csv ? &csv->stream() : nullptr, /*keep_blocks=*/true);
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        progress.finish();
        summaries.push_back(recorder.finish(result, wall));

        write_listing(list_out, model.input, result);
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
