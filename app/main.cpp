// paraload: the command line. Argument parsing only; everything else is the
// library.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "paraload/dynamics/model.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/io/input_error.hpp"
#include "paraload/io/output/csv_writer.hpp"
#include "paraload/io/output/listing_writer.hpp"
#include "paraload/model_options.hpp"
#include "paraload/run/run_control.hpp"

namespace {

// Exit codes (README, "Exit codes").
constexpr int kExitOk = 0;
constexpr int kExitBadInput = 1;
constexpr int kExitUsage = 2;
constexpr int kExitNumericalFailure = 3;
constexpr int kExitInternal = 4;

// An output file written under a temporary name and put in place only when
// every run succeeded, so a failed run never leaves a file that looks
// complete: it becomes FILE.partial, and a FILE from an earlier run is removed.
class OutputFile {
  public:
    explicit OutputFile(std::string path) : path_(std::move(path)), temp_(path_ + ".tmp") {
        out_.open(temp_, std::ios::binary | std::ios::trunc);
        if (!out_) throw std::runtime_error("cannot write " + path_);
    }
    std::ostream& stream() { return out_; }
    // Returns the name the file ended up with.
    std::string finish(bool complete) {
        out_.close();
        std::error_code ec;
        if (complete) {
            std::filesystem::rename(temp_, path_, ec);
            return path_;
        }
        std::filesystem::remove(path_, ec);
        std::filesystem::rename(temp_, path_ + ".partial", ec);
        return path_ + ".partial";
    }

  private:
    std::string path_, temp_;
    std::ofstream out_;
};

struct RunArgs {
    std::string deck;
    std::string csv;
    std::string listing;
    std::string equations = "1973";
    std::string rcs;
    std::vector<std::string> switches;
};

paraload::ModelOptions options_from(const RunArgs& a) {
    using paraload::EquationSet;
    auto o = paraload::ModelOptions::for_set(a.equations == "manual" ? EquationSet::manual
                                                                     : EquationSet::listing_1973);
    if (!a.rcs.empty()) o.reaction_control = a.rcs == "on";
    for (const std::string& s : a.switches) {
        const auto eq = s.find('=');
        const std::string name = s.substr(0, eq);
        const std::string value = eq == std::string::npos ? "" : s.substr(eq + 1);
        if (value != "on" && value != "off")
            throw CLI::ValidationError("--switch", "expected NAME=on|off, found '" + s + "'");
        if (auto err = paraload::set_switch(o, name, value == "on"))
            throw CLI::ValidationError("--switch", *err);
    }
    return o;
}

std::string summary_line(const std::string& deck, const paraload::RunResult& r) {
    using paraload::EndReason;
    const char* why = r.end_reason == EndReason::end_time       ? "time (T > TTT)"
                      : r.end_reason == EndReason::end_altitude ? "altitude (Z < HHH)"
                                                                : "numerical failure";
    char buf[400];
    const double t_end = r.blocks.empty() ? 0. : r.blocks.back().time;
    std::snprintf(buf, sizeof buf,
                  "%s: run %d: ended by %s at T = %.3f s; peak riser tension %.1f N at T = %.3f "
                  "s; %ld steps, %ld evaluations",
                  deck.c_str(), r.run_number, why, t_end, r.peak_tension, r.peak_tension_time,
                  r.steps, r.rhs_evaluations);
    return buf;
}

int run_command(const RunArgs& a) {
    const paraload::ModelOptions options = options_from(a);
    // Read and check the whole deck before anything runs or is written.
    const paraload::Deck deck = paraload::read_deck_file(a.deck);

    std::optional<OutputFile> csv, listing;
    if (!a.csv.empty()) csv.emplace(a.csv);
    if (!a.listing.empty()) listing.emplace(a.listing);
    std::ostream& list_out = listing ? listing->stream() : std::cout;
    if (csv) paraload::write_csv_header(csv->stream());

    bool failed = false;
    int run_number = 0;
    for (const paraload::Case& c : deck.runs) {
        ++run_number;
        const paraload::Model model = paraload::build_model(c, options);
        const paraload::RunResult result = paraload::run_case(model, run_number);
        paraload::write_listing(list_out, model.input, result);
        if (csv) paraload::write_csv_rows(csv->stream(), result);
        std::cerr << summary_line(a.deck, result) << '\n';
        for (const auto& d : result.diagnostics) {
            if (d.severity == paraload::Diagnostic::Severity::fatal) {
                std::cerr << a.deck << ": run " << run_number << ": " << d.message << '\n';
                failed = true;
            }
        }
        if (failed) break;
    }
    for (auto* f : {&csv, &listing}) {
        if (!*f) continue;
        const std::string name = (*f)->finish(!failed);
        if (failed) std::cerr << "incomplete output left in " << name << '\n';
    }
    return failed ? kExitNumericalFailure : kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "paraload: loads and trajectory of a forebody and its decelerator joined by an elastic "
        "tether (ZK886, NASA-CR-124259)"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "paraload 0.1.0");

    RunArgs run;
    CLI::App* cmd = app.add_subcommand(
        "run", "Run every case of a 1973 card deck; the listing goes to standard output");
    cmd->add_option("DECK", run.deck, "The 1973 input deck (80-column cards, 8F10.0)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("--csv", run.csv,
                    "Write one row per printed block: RUN and the listing's 84 quantities "
                    "(the manual's names and units), at full precision");
    cmd->add_option("--listing", run.listing,
                    "Write the listing to this file instead of standard output");
    cmd->add_option("--equations", run.equations,
                    "1973: the program as listed, bugs included (default for decks); "
                    "manual: the manual's equations (docs/deviations.md)")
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
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? kExitOk : kExitUsage;
    }
    try {
        return run_command(run);
    } catch (const paraload::InputError& e) {
        std::cerr << e.what() << '\n';
        return kExitBadInput;
    } catch (const CLI::ValidationError& e) {
        std::cerr << "paraload run: " << e.what() << '\n';
        return kExitUsage;
    } catch (const std::exception& e) {
        std::cerr << "paraload: internal error: " << e.what() << '\n';
        return kExitInternal;
    }
}
