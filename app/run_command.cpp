// paraload run: read a deck or case file whole, plan every run, check the
// outputs, then run each case (run_one), writing the listing, CSV, summary
// and plots it asks for. Nothing is lost: outputs go to temporaries renamed
// into place when complete; a failing run of a batch does not stop the
// others; a signal stops at the next step and keeps FILE.partial; a plot
// failure comes after every other output is in place.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <map>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "default_case.hpp"
#include "interrupt.hpp"
#include "output_file.hpp"
#include "output_paths.hpp"
#include "paraload/dynamics/model.hpp"
#include "paraload/io/case/case_file.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/io/input_error.hpp"
#include "paraload/io/output/csv_writer.hpp"
#include "paraload/io/output/listing_writer.hpp"
#include "paraload/io/output/plots.hpp"
#include "paraload/io/output/progress.hpp"
#include "paraload/io/output/summary_json.hpp"
#include "paraload/io/read_input_file.hpp"
#include "paraload/run/plan.hpp"
#include "paraload/run/run_control.hpp"
#include "paraload/run/run_summary.hpp"
#include "paraload/run/sequence.hpp"

namespace paraload::app {
namespace {

struct Job {
    std::string name;  // for messages
    std::vector<CaseRun> runs;
    CaseOutputs outputs;
    std::optional<FileIdentity> input;  // the file read, to refuse writing over it
    std::vector<std::string> sequence;  // the runs are these phases (run/sequence.hpp)
};

bool has_extension(const std::string& path, const char* ext) {
    std::string e = std::filesystem::path(path).extension().string();
    std::transform(e.begin(), e.end(), e.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return e == ext;
}

// Every run of a deck runs the 1973 equations unless told otherwise.
std::vector<CaseRun> runs_of(const Deck& deck) {
    std::vector<CaseRun> runs;
    for (const Case& c : deck.runs) runs.push_back({c, ModelOptions::listing_1973(), {}, {}});
    return runs;
}

Job job_of_text(const std::string& text, const std::string& name, bool case_file) {
    if (case_file) {
        CaseFile f = parse_case_toml(text, name);
        return {name, std::move(f.runs), f.outputs, {}, std::move(f.sequence)};
    }
    return {name, runs_of(parse_deck(text, name)), {}, {}, {}};
}

// A case file by its extension (.toml, any case) or, when the extension is
// neither that nor .deck, by its content (looks_like_toml); `-` is the
// standard input.
Job read_job(const RunArgs& a) {
    if (a.input.empty()) {
        std::cerr << "paraload: no input given; running the built-in sample case, the manual's "
                     "sample deck (examples/sample.deck)\n";
        return {"examples/sample.deck",
                runs_of(parse_deck(kDefaultDeck, "examples/sample.deck")),
                {},
                {},
                {}};
    }
    if (a.input == "-") {
        const std::string text{std::istreambuf_iterator<char>(std::cin),
                               std::istreambuf_iterator<char>()};
        Job job = job_of_text(text, "standard input", looks_like_toml(text));
        job.input = standard_input_identity();
        return job;
    }
    Job job;
    if (has_extension(a.input, ".toml")) {
        CaseFile f = read_case_file(a.input);
        job = {a.input, std::move(f.runs), f.outputs, {}, std::move(f.sequence)};
    } else if (has_extension(a.input, ".deck")) {
        job = {a.input, runs_of(read_deck_file(a.input)), {}, {}, {}};
    } else {
        std::string why;
        const auto text = read_input_file(a.input, why);
        if (!text) {
            job = {a.input, runs_of(read_deck_file(a.input)), {}, {}, {}};  // throws, saying why
        } else {
            job = job_of_text(*text, a.input, looks_like_toml(*text));
        }
    }
    job.input = identity_of(a.input);
    return job;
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
    if (a.max_evaluations > 0) o.max_evaluations = a.max_evaluations;
    if (a.rk4_stability == "warn") o.rk4_stability = IntegratorSettings::Rk4Stability::warn;
    if (a.rk4_stability == "off") o.rk4_stability = IntegratorSettings::Rk4Stability::off;
    if (a.rk4_stability == "stop") o.rk4_stability = IntegratorSettings::Rk4Stability::stop;
    o.outputs = {a.csv, a.listing, a.summary, a.plots};
    return o;
}

// Refuses, before anything runs, an output that is the input or another
// output (by identity), a plots folder that cannot be used, and plots
// without gnuplot.
void check_outputs(const Job& job, const CaseOutputs& outputs, const RunArgs& a) {
    const auto what = [](const std::string& cli, const char* option, const char* key) {
        return std::string(cli.empty() ? key : option);
    };
    std::vector<NamedPath> files;
    if (!outputs.csv.empty()) files.push_back({what(a.csv, "--csv", "outputs.csv"), outputs.csv});
    if (!outputs.listing.empty())
        files.push_back({what(a.listing, "--listing", "outputs.listing"), outputs.listing});
    if (!outputs.summary.empty())
        files.push_back({what(a.summary, "--summary", "outputs.summary"), outputs.summary});
    const std::string plots_option = what(a.plots, "--plots", "outputs.plots");
    if (!outputs.plots.empty())
        for (int run = 1; run <= static_cast<int>(job.runs.size()); ++run)
            for (const std::string& f : plot_files(outputs.plots, run))
                files.push_back({plots_option + " file", f});
    check_distinct({{{"the input file", job.name}, job.input}}, files);
    if (outputs.plots.empty()) return;
    if (auto missing = program_missing(PlotOptions{}.gnuplot))
        throw PlotError(plots_option + " " + outputs.plots +
                        ": gnuplot is needed to draw the plots and cannot be run (" + *missing +
                        "; install gnuplot, e.g. the Debian package gnuplot-nox)");
    if (auto problem = prepare_plots_folder(outputs.plots))
        throw OutputError("the plots into " + outputs.plots + " (" + plots_option + ")", *problem);
}

struct OpenOutputs {
    std::optional<OutputFile> csv, listing, summary;
    std::vector<OutputFile*> all() {
        std::vector<OutputFile*> v;
        for (auto* f : {&csv, &listing, &summary})
            if (*f) v.push_back(&**f);
        return v;
    }
};

// What one run left for the command to report and to write after it.
struct RunOutcome {
    RunSummary summary;
    std::string equations;
    bool failed = false;       // a fatal diagnostic: a numerical failure
    bool internal = false;     // an exception: no summary
    bool unreliable = false;   // a warning that voids the results
    bool interrupted = false;  // stopped by SIGINT/SIGTERM
    double end_time = 0;       // [s], where it stopped
    std::optional<PlotData> plot;
    EndStateRecorder end_state;  // where a sequence's next phase starts
};

// The driver marks a warning that voids the results; RK4 past its
// stability limit under --rk4-stability warn is one whatever the driver.
bool is_unreliable(const Diagnostic& d) {
    return d.unreliable ||
           (d.severity == Diagnostic::Severity::warning && d.code == "rk4-unstable");
}

// Every kind of warning once, at its first occurrence, with how many there
// were; the ones that void the results say so.
void report_warnings(std::ostream& out, const std::string& name, int run,
                     const std::vector<Diagnostic>& diagnostics) {
    std::vector<std::string> order;
    std::map<std::string, std::pair<const Diagnostic*, int>> kinds;
    for (const Diagnostic& d : diagnostics) {
        if (d.severity != Diagnostic::Severity::warning) continue;
        auto [it, fresh] = kinds.try_emplace(d.code, &d, 0);
        if (fresh) order.push_back(d.code);
        ++it->second.second;
    }
    for (const std::string& code : order) {
        const auto& [d, count] = kinds[code];
        out << name << ": run " << run << ": warning at T = " << d->time << " s: " << d->message
            << " [" << code << (count > 1 ? ", " + std::to_string(count) + " times" : "") << "]"
            << (is_unreliable(*d) ? "; the results after it are not reliable" : "") << '\n';
    }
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
// and the listing streamed into their files as the rows are made; every
// printed block kept only when asked (the plots need them).
RunResult run_recorded(const Model& model, int run_number, const IntegratorSettings& integrator,
                       SummaryRecorder& summary, EndStateRecorder& end_state, Progress& progress,
                       std::ostream* csv, std::ostream* listing, bool keep_blocks) {
    const StepObserver observer = progress.observer();
    std::optional<CsvRecorder> csv_rows;
    std::optional<ListingRecorder> listing_pages;
    RunOutputs outputs;
    outputs.observer = &observer;
    outputs.recorders.push_back(&summary);
    outputs.recorders.push_back(&end_state);
    if (csv) outputs.recorders.push_back(&csv_rows.emplace(model, *csv, run_number));
    if (listing) outputs.recorders.push_back(&listing_pages.emplace(model, *listing));
    outputs.keep_blocks = keep_blocks;
    return run_case(model, run_number, integrator, outputs);
}

// One run: the model, the run, its listing and CSV rows, its report on
// standard error. Throws OutputError when an output cannot be written; a
// signal ends the run at the driver's next step (EndReason::interrupted).
RunOutcome run_one(const Job& job, const CaseRun& run, int run_number, const RunPlan& plan,
                   OpenOutputs& out, Progress& progress, const RunArgs& a) {
    RunOutcome outcome;
    const Model model = build_model(run.input, plan.options);
    IntegratorSettings integrator = plan.integrator;
    integrator.stop_request = &stop_requested;
    outcome.equations = std::string(equation_set_name(model.options.equations));
    SummaryRecorder recorder(model);
    progress.begin_run(run_number, model.input.run.end_time);
    const auto start = std::chrono::steady_clock::now();
    // Every printed block is kept only when the plots need it; otherwise the
    // run's memory does not grow with its length (the listing streams).
    const bool keep_blocks = !plan.outputs.plots.empty();
    const RunResult result =
        run_recorded(model, run_number, integrator, recorder, outcome.end_state, progress,
                     out.csv ? &out.csv->stream() : nullptr,
                     out.listing ? &out.listing->stream() : nullptr, keep_blocks);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    progress.finish();
    outcome.summary = recorder.finish(result, wall);
    outcome.end_time = outcome.summary.end_time;
    outcome.interrupted = result.end_reason == EndReason::interrupted;

    if (!a.quiet) print_summary(std::cerr, outcome.summary);
    if (a.stats) print_stats(std::cerr, run_number, result);
    report_warnings(std::cerr, job.name, run_number, result.diagnostics);
    for (const Diagnostic& d : result.diagnostics) {
        if (is_unreliable(d)) outcome.unreliable = true;
        if (d.severity != Diagnostic::Severity::fatal) continue;
        std::cerr << job.name << ": run " << run_number << ": " << d.message << '\n';
        outcome.failed = true;
    }
    if (!plan.outputs.plots.empty() && !outcome.failed && !outcome.interrupted)
        outcome.plot = plot_data(result, model.input);
    return outcome;
}

std::string joined(const std::vector<std::string>& names) {
    std::string s;
    for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
}

}  // namespace

int run_command(const RunArgs& a) {
    // Read and check the whole input, plan every run and check every output
    // before anything runs or is written.
    Job job = read_job(a);
    const RunOverrides overrides = overrides_of(a);
    std::vector<RunPlan> plans;
    for (const CaseRun& run : job.runs) plans.push_back(plan(run, overrides, job.outputs));
    const CaseOutputs outputs = plan_outputs(job.outputs, overrides.outputs);
    check_outputs(job, outputs, a);

    OpenOutputs out;
    if (!outputs.csv.empty()) out.csv.emplace(outputs.csv);
    if (!outputs.listing.empty()) out.listing.emplace(outputs.listing);
    if (!outputs.summary.empty()) out.summary.emplace(outputs.summary);

    install_stop_handlers();
    Progress progress(std::cerr);
    std::vector<RunOutcome> outcomes;
    bool interrupted = false;
    bool sequence_cut = false;  // a phase did not release: the later ones did not run
    double interrupted_at = 0;
    try {
        if (out.csv) write_csv_header(out.csv->stream());
        for (std::size_t i = 0; i < job.runs.size() && !interrupted; ++i) {
            const int number = static_cast<int>(i) + 1;
            if (stop_requested) {
                interrupted = true;
                break;
            }
            // A sequence's phase starts where the one before released its
            // decelerator; if it did not, the flight ends there.
            CaseRun run = job.runs[i];
            if (!job.sequence.empty() && i > 0) {
                const RunOutcome& before = outcomes.back();
                if (before.internal || before.failed || before.interrupted ||
                    before.summary.end_reason != EndReason::released || !before.end_state.seen()) {
                    std::cerr << job.name << ": phase \"" << job.sequence[i]
                              << "\" not run: phase \"" << job.sequence[i - 1]
                              << "\" did not release its decelerator (it ended by "
                              << end_reason_name(before.summary.end_reason)
                              << " at T = " << before.end_time << " s)\n";
                    sequence_cut = true;
                    break;
                }
                run.input = next_phase_case(run.input, before.end_state.time(),
                                            before.end_state.state().forebody);
            }
            try {
                outcomes.push_back(run_one(job, run, number, plans[i], out, progress, a));
            } catch (const OutputError&) {
                throw;
            } catch (const std::exception& e) {
                // A bug met in one run: the others still run.
                progress.finish();
                std::cerr << job.name << ": run " << number << ": internal error: " << e.what()
                          << '\n';
                RunOutcome broken;
                broken.failed = broken.internal = true;
                outcomes.push_back(std::move(broken));
            }
            if (outcomes.back().failed && job.runs.size() > 1 && job.sequence.empty())
                std::cerr << job.name << ": run " << number << " of " << job.runs.size()
                          << " failed; the other runs go on\n";
            if (outcomes.back().interrupted) {
                interrupted = true;
                interrupted_at = outcomes.back().end_time;
                std::cerr << job.name << ": run " << number << " interrupted by "
                          << stop_signal_name() << " at T = " << interrupted_at << " s\n";
            }
        }
        if (out.summary) {
            std::vector<RunSummary> summaries;
            for (const RunOutcome& o : outcomes)
                if (!o.internal) summaries.push_back(o.summary);
            const bool same = std::all_of(
                outcomes.begin(), outcomes.end(),
                [&](const RunOutcome& o) { return o.equations == outcomes[0].equations; });
            write_summary_json(
                out.summary->stream(), summaries,
                {job.name, same && !outcomes.empty() ? outcomes[0].equations : "", job.sequence});
        }
    } catch (const OutputError&) {
        progress.finish();
        for (OutputFile* f : out.all()) f->abandon();
        throw;
    }

    const std::size_t failed = static_cast<std::size_t>(std::count_if(
        outcomes.begin(), outcomes.end(), [](const RunOutcome& o) { return o.failed; }));
    const bool unreliable = std::any_of(outcomes.begin(), outcomes.end(),
                                        [](const RunOutcome& o) { return o.unreliable; });
    const bool internal = std::any_of(outcomes.begin(), outcomes.end(),
                                      [](const RunOutcome& o) { return o.internal; });
    // Complete unless a signal stopped the command or no run finished: a
    // batch's failed run is in the outputs as far as it went.
    // A sequence cut short is not the flight asked for: kept, not committed.
    if (interrupted || failed == outcomes.size() || sequence_cut) {
        std::vector<std::string> kept;
        for (OutputFile* f : out.all()) kept.push_back(f->keep_partial());
        if (!kept.empty())
            std::cerr << (interrupted ? "what was computed is kept in "
                                      : "incomplete output left in ")
                      << joined(kept) << '\n';
        if (interrupted) return interrupted_status();
        if (sequence_cut) {
            std::cerr << job.name << ": the sequence stopped before its last phase\n";
            return internal ? kExitInternal : kExitNumericalFailure;
        }
        return internal ? kExitInternal : kExitNumericalFailure;
    }
    for (OutputFile* f : out.all()) f->commit();

    bool plots_failed = false;
    for (const RunOutcome& o : outcomes) {
        if (!o.plot) continue;
        try {
            std::filesystem::create_directories(outputs.plots);
            for (const std::string& f : write_plots(outputs.plots, *o.plot))
                if (!a.quiet) std::cerr << "plot: " << f << '\n';
        } catch (const std::exception& e) {
            std::cerr << "paraload: plots of run " << o.plot->run_number << ": " << e.what()
                      << '\n';
            plots_failed = true;
        }
    }
    if (plots_failed) return kExitOutput;
    if (internal) return kExitInternal;
    if (failed > 0) {
        std::cerr << job.name << ": " << failed << " of " << outcomes.size()
                  << " runs failed; the others are complete in the outputs\n";
        return kExitNumericalFailure;
    }
    if (unreliable) {
        std::cerr << job.name
                  << ": a run ended under a warning that its results are not reliable\n";
        return kExitUnreliable;
    }
    return kExitOk;
}

}  // namespace paraload::app
