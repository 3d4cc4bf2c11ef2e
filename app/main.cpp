// paraload: the command line. Argument parsing only; the subcommands are in
// this folder, everything else is the library.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <string>

#include "commands.hpp"
#include "output_file.hpp"
#include "paraload/io/input_error.hpp"
#include "paraload/io/output/plots.hpp"
#include "paraload/model_options.hpp"
#include "paraload/run/plan.hpp"

namespace {

using namespace paraload::app;

// --switch NAME=on|off, checked before anything is read.
std::string check_switch(const std::string& s) {
    const auto eq = s.find('=');
    const std::string value = eq == std::string::npos ? "" : s.substr(eq + 1);
    if (value != "on" && value != "off") return "expected NAME=on|off, found '" + s + "'";
    paraload::ModelOptions o;
    if (auto err = paraload::set_switch(o, s.substr(0, eq), true)) return *err;
    return "";
}

// An input: an existing file, or `-` for the standard input.
std::string check_input(std::string& s) {
    if (s == "-") return "";
    return CLI::ExistingFile(s);
}

// A tolerance or a step: a positive, finite number (not nan, inf or 0).
CLI::Validator positive_finite(const std::string& name) {
    return CLI::Validator(
        [name](std::string& s) -> std::string {
            double v = 0;
            std::size_t used = 0;
            try {
                v = std::stod(s, &used);
            } catch (const std::exception&) {
                used = 0;
            }
            if (used == 0 || used != s.size())
                return "expected a positive, finite number (such as 1e-6), found '" + s + "'";
            // CLI11 puts the option's name in front.
            if (auto problem = paraload::positive_finite_problem(name, v))
                return problem->substr(name.size() + 2);
            return "";
        },
        "POSITIVE");
}

// --shard k/K: whole numbers with 1 <= k <= K; the reason it is not, or "".
std::string parse_shard(const std::string& s, std::uint64_t& k, std::uint64_t& shards) {
    const std::string expected =
        "expected k/K, whole numbers with 1 <= k <= K (such as 2/3: the second of three "
        "slices), found '" +
        s + "'";
    const auto slash = s.find('/');
    if (slash == std::string::npos) return expected;
    const auto whole = [](const std::string& t, std::uint64_t& v) {
        if (t.empty() || t.size() > 18 || t.find_first_not_of("0123456789") != std::string::npos)
            return false;
        v = std::stoull(t);
        return true;
    };
    if (!whole(s.substr(0, slash), k) || !whole(s.substr(slash + 1), shards) || k < 1 || k > shards)
        return expected;
    return "";
}

void add_run_options(CLI::App* cmd, RunArgs& run) {
    cmd->add_option("INPUT", run.input,
                    "A 1973 card deck (80-column cards, 8F10.0) or a TOML case file "
                    "(docs/case-format.md; told by its .toml extension or by its content), or - "
                    "for the standard input; without it, the built-in sample case")
        ->check(CLI::Validator(check_input, "FILE|-"));
    cmd->add_option("--csv", run.csv,
                    "Write one row per printed block: RUN and the listing's 84 quantities "
                    "(the manual's names and units), at full precision");
    cmd->add_option("--listing", run.listing,
                    "Write the 1973-style listing to this file (none is written otherwise)");
    cmd->add_option("--summary", run.summary,
                    "Write the run summary (peak loads and their times, slack intervals, how "
                    "each run ended) as JSON; the summary is also printed on standard error");
    cmd->add_option("--plots", run.plots,
                    "Write the manual's Figure 10 pair and the tension history, as SVG and PNG "
                    "(made with gnuplot), into this folder");
    cmd->add_option("--equations", run.equations,
                    "1973: the program as listed, bugs included (the default for card decks); "
                    "manual: the manual's equations (the default for hand-written case files); "
                    "see docs/deviations.md")
        ->check(CLI::IsMember({"1973", "manual"}));
    cmd->add_option("--rcs", run.rcs,
                    "Reaction control on or off (default: off under 1973, as listed; on "
                    "under manual)")
        ->check(CLI::IsMember({"on", "off"}));
    std::string switch_help = "Set one model switch, NAME=on|off (repeatable). Switches:";
    for (const auto& s : paraload::model_switches())
        switch_help += "\n  " + std::string(s.name) + ": " + std::string(s.description);
    cmd->add_option("--switch", run.switches, switch_help)
        ->allow_extra_args(false)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
        ->check(CLI::Validator(check_switch, "NAME=on|off"));
    cmd->add_flag("--quiet,-q", run.quiet,
                  "Print no summary on standard error (warnings and errors still are)");
    cmd->add_option("--integrator", run.integrator,
                    "rk4: fixed step DT1/DT2 (the default, and the only one, with the 1973 call "
                    "sequence); dopri5: adaptive Dormand-Prince 5(4) with located events (the "
                    "default under the manual equations); ros34pw2: adaptive Rosenbrock-W, "
                    "order 3, L-stable, with located events (fewest evaluations at loose "
                    "tolerances such as 1e-4); docs/numerics.md")
        ->check(CLI::IsMember({"rk4", "dopri5", "ros34pw2"}));
    cmd->add_option("--rtol", run.rtol, "dopri5, ros34pw2: relative tolerance (default 1e-6)")
        ->check(positive_finite("--rtol"));
    cmd->add_option("--atol", run.atol, "dopri5, ros34pw2: absolute tolerance (default 1e-6)")
        ->check(positive_finite("--atol"));
    cmd->add_option("--max-evaluations", run.max_evaluations,
                    "The evaluation budget of a run: past it the run stops as a numerical "
                    "failure naming the time (default 1e8, about a minute)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--max-step", run.max_step, "dopri5, ros34pw2: largest step [s] (default 1)")
        ->check(positive_finite("--max-step"));
    cmd->add_option("--rk4-stability", run.rk4_stability,
                    "rk4: what to do when DT is beyond RK4's stability limit for the riser: "
                    "stop (default; the run stops naming the time and a stable DT), warn, off")
        ->check(CLI::IsMember({"stop", "warn", "off"}));
    cmd->add_flag("--stats", run.stats,
                  "Print steps, evaluations, rejected steps, events and wall time of each run");
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "paraload: loads and trajectory of a forebody and its decelerator joined by an elastic "
        "tether (ZK886, NASA-CR-124259)"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "paraload 0.1.0");

    RunArgs run;
    CLI::App* run_cmd = app.add_subcommand(
        "run",
        "Run every case of a card deck or case file; the summary goes to standard error, the "
        "listing, CSV, JSON summary and plots to the files named");
    add_run_options(run_cmd, run);

    ConvertArgs convert;
    CLI::App* convert_cmd =
        app.add_subcommand("convert", "Turn a 1973 card deck into a TOML case file (every run)");
    convert_cmd->add_option("DECK", convert.deck, "The 1973 input deck")
        ->required()
        ->check(CLI::ExistingFile);
    convert_cmd->add_option("-o,--output", convert.output,
                            "The case file to write (default: standard output)");

    PlotArgs plot;
    CLI::App* plot_cmd =
        app.add_subcommand("plot", "Draw the figures of an existing run from its CSV (--csv)");
    plot_cmd->add_option("CSV", plot.csv, "A CSV written by paraload run --csv")
        ->required()
        ->check(CLI::ExistingFile);
    plot_cmd->add_option("-o,--output", plot.output_dir, "The folder for the figures")->required();

    SchemaArgs schema;
    CLI::App* schema_cmd =
        app.add_subcommand("schema", "List every input of a case: path, unit, range, FORTRAN name");
    schema_cmd->add_flag("--json", schema.json, "One JSON object per input");
    schema_cmd->add_flag("--markdown", schema.markdown, "The key tables of docs/case-format.md");
    ReportArgs report;
    CLI::App* report_cmd = app.add_subcommand(
        "report", "The report of a dispersion study: report.json, report.html and figures");
    report_cmd->add_option("STUDY", report.study, "A study database written by paraload disperse")
        ->required();
    report_cmd->add_option("-o,--output", report.output_dir, "The folder for the report")
        ->required();
    report_cmd
        ->add_option("--confidence", report.confidence,
                     "Confidence of the percentile bounds (default 0.90)")
        ->check(CLI::Range(0.0, 1.0));
    report_cmd
        ->add_option("--percentile", report.percentile,
                     "The percentile whose needed case count is stated (default 0.99865)")
        ->check(CLI::Range(0.0, 1.0));
    report_cmd->add_option("--worst", report.worst_output,
                           "The output the worst cases are the largest of (default "
                           "peak_tension_N, else the first output)");
    report_cmd->add_option("--worst-count", report.worst_count,
                           "How many worst cases (default 10)");
    report_cmd->add_flag("-q,--quiet", report.quiet, "Do not list the files written");

    DisperseArgs disperse;
    CLI::App* disperse_cmd = app.add_subcommand(
        "disperse", "A dispersion study of a case file's [dispersions] table into a database");
    disperse_cmd->add_option("CASE", disperse.input, "A case file with a [dispersions] table")
        ->required()
        ->check(CLI::ExistingFile);
    disperse_cmd->add_option("-n,--cases", disperse.cases, "How many cases")
        ->required()
        ->check(CLI::PositiveNumber);
    disperse_cmd->add_option("--seed", disperse.seed, "The seed (default: the table's, else 1)");
    disperse_cmd->add_option("--threads", disperse.threads, "Threads (default 1)")
        ->check(CLI::Range(1u, 1024u));
    disperse_cmd
        ->add_option("--sampling", disperse.sampling, "mc or lhs (default: the table's, else mc)")
        ->check(CLI::IsMember({"mc", "lhs"}));
    std::string shard;
    disperse_cmd
        ->add_option("--shard", shard,
                     "k/K: run only slice k of K of the case indices, into a database of its "
                     "own (paraload merge joins the K databases)")
        ->check(CLI::Validator(
            [](std::string& s) {
                std::uint64_t k = 0, n = 0;
                return parse_shard(s, k, n);
            },
            "k/K"));
    disperse_cmd->add_option("-o,--output", disperse.output, "The study database")->required();
    disperse_cmd->add_flag("-q,--quiet", disperse.quiet, "No progress");

    MergeArgs merge;
    CLI::App* merge_cmd = app.add_subcommand(
        "merge", "Join the shard databases of one study (disperse --shard k/K) into one");
    merge_cmd->add_option("SHARDS", merge.shards, "The shard databases")->required();
    merge_cmd->add_option("-o,--output", merge.output, "The study database to write (new)")
        ->required();
    merge_cmd->add_flag("-q,--quiet", merge.quiet, "Say nothing when the merge succeeds");

    RerunArgs rerun;
    CLI::App* rerun_cmd = app.add_subcommand(
        "rerun", "Write one case of a study as a case file that reproduces it (paraload run)");
    rerun_cmd->add_option("STUDY", rerun.study, "A study database written by paraload disperse")
        ->required();
    rerun_cmd->add_option("--case", rerun.case_index, "The case index (from 0)")
        ->required()
        ->check(CLI::NonNegativeNumber);
    rerun_cmd
        ->add_option("-o,--output", rerun.output,
                     "The case file to write (- for standard "
                     "output)")
        ->required();

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? kExitOk : kExitUsage;
    }
    try {
        if (*run_cmd) return run_command(run);
        if (*convert_cmd) return convert_command(convert);
        if (*schema_cmd) return schema_command(schema);
        if (*report_cmd) return report_command(report);
        if (*disperse_cmd) {
            if (!shard.empty()) parse_shard(shard, disperse.shard, disperse.shards);
            return disperse_command(disperse);
        }
        if (*merge_cmd) return merge_command(merge);
        if (*rerun_cmd) return rerun_command(rerun);
        return plot_command(plot);
    } catch (const paraload::InputError& e) {
        std::cerr << e.what() << '\n';
        return kExitBadInput;
    } catch (const std::invalid_argument& e) {
        // A plan that cannot run, an output over an input.
        std::cerr << (*run_cmd        ? "paraload run: "
                      : *disperse_cmd ? "paraload disperse: "
                      : *merge_cmd    ? "paraload merge: "
                      : *rerun_cmd    ? "paraload rerun: "
                      : *convert_cmd  ? "paraload convert: "
                                      : "paraload plot: ")
                  << e.what() << '\n';
        return kExitUsage;
    } catch (const OutputError& e) {
        std::cerr << "paraload: " << e.what() << '\n';
        return kExitOutput;
    } catch (const paraload::PlotError& e) {
        std::cerr << "paraload: " << e.what() << '\n';
        return kExitOutput;
    } catch (const std::filesystem::filesystem_error& e) {
        // Outside the checked writes: creating the plots' folder.
        std::cerr << "paraload: " << e.what() << '\n';
        return kExitOutput;
    } catch (const std::exception& e) {
        std::cerr << "paraload: internal error: " << e.what() << '\n';
        return kExitInternal;
    }
}
