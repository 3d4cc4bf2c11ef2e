// The paraload subcommands. Each takes its parsed arguments and returns the
// process exit status (README, "Exit codes").
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace paraload::app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 1;
inline constexpr int kExitUsage = 2;
inline constexpr int kExitNumericalFailure = 3;
inline constexpr int kExitInternal = 4;
// An output cannot be written (the path and the OS's reason are printed),
// the plots' folder cannot be used or gnuplot cannot be run.
inline constexpr int kExitOutput = 5;
// A run ended under a warning that its results are not reliable.
inline constexpr int kExitUnreliable = 6;
// SIGINT and SIGTERM: 128 + the signal (interrupt.hpp).

struct RunArgs {
    std::string input;  // a card deck, a case file, `-` (standard input), or empty: the sample
    std::string csv, listing, summary, plots;
    std::string equations;  // "1973" | "manual" | empty: as the input says
    std::string rcs;        // "on" | "off" | empty
    std::vector<std::string> switches;
    bool quiet = false;
    // Integration (docs/numerics.md): empty / zero = the default for the
    // equations (rk4 with the 1973 call sequence, dopri5 at 1e-6 otherwise).
    std::string integrator, rk4_stability;
    double rtol = 0, atol = 0, max_step = 0;
    long max_evaluations = 0;  // 0: not given
    bool stats = false;
};
int run_command(const RunArgs& args);

struct ConvertArgs {
    std::string deck;
    std::string output;
};
int convert_command(const ConvertArgs& args);

struct PlotArgs {
    std::string csv;
    std::string output_dir;
};
int plot_command(const PlotArgs& args);

struct SchemaArgs {
    bool json = false, markdown = false;
};
int schema_command(const SchemaArgs& args);

struct ReportArgs {
    std::string study;       // the study database
    std::string output_dir;  // report.json, report.html, figures/
    double confidence = 0.90;
    double percentile = 0.99865;  // whose needed case count is stated
    std::string worst_output;
    std::size_t worst_count = 10;
    std::string gnuplot = "gnuplot";
    bool quiet = false;
};
int report_command(const ReportArgs& args);

struct DisperseArgs {
    std::string input;   // the case file with its [dispersions] table
    std::string output;  // the study database
    std::uint64_t cases = 0;
    std::optional<std::uint64_t> seed;  // else the table's, else 1
    unsigned threads = 1;
    std::string sampling;                 // "mc", "lhs"; else the table's, else mc
    std::uint64_t shard = 0, shards = 0;  // slice k of K (--shard k/K); 0: the whole study
    bool quiet = false;
};
int disperse_command(const DisperseArgs& args);

struct MergeArgs {
    std::vector<std::string> shards;  // shard databases of one study
    std::string output;               // the new study database
    bool quiet = false;
};
int merge_command(const MergeArgs& args);

struct RerunArgs {
    std::string study;
    std::uint64_t case_index = 0;
    std::string output;  // the case file; `-`: standard output
};
int rerun_command(const RerunArgs& args);

}  // namespace paraload::app
