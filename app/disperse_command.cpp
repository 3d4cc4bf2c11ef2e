// paraload disperse: a dispersion study of a case file's [dispersions]
// table into an SQLite database (docs/dispersion.md). Re-running the same
// command on the database completes a killed study; another study on it is
// refused with what differs.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <mutex>

#include "commands.hpp"
#include "disperse_mpi.hpp"
#include "paraload/io/read_input_file.hpp"
#include "paraload/study/case_runner.hpp"
#include "paraload/study/study_case.hpp"
#include "paraload/study/study_driver.hpp"
#include "paraload/study/study_store.hpp"

namespace paraload::app {
namespace {

// Cases done, failures and the time left: rewritten in place on a
// terminal, a line every few seconds when not.
class StudyProgressLine {
  public:
    StudyProgressLine() : terminal_(isatty(fileno(stderr)) == 1) {}
    void update(const study::StudyProgress& p) {
        const auto now = std::chrono::steady_clock::now();
        const bool last = p.done == p.total;
        const double since = std::chrono::duration<double>(now - shown_).count();
        if (!last && since < (terminal_ ? 0.2 : 5.0)) return;
        shown_ = now;
        const double elapsed = std::chrono::duration<double>(now - start_).count();
        const double left = p.done > 0 ? elapsed / static_cast<double>(p.done) *
                                             static_cast<double>(p.total - p.done)
                                       : 0;
        std::fprintf(
            stderr, "%scases %llu/%llu, %llu failed, ETA %.0f s%s", terminal_ ? "\r" : "",
            static_cast<unsigned long long>(p.done), static_cast<unsigned long long>(p.total),
            static_cast<unsigned long long>(p.failed), left, terminal_ && !last ? "" : "\n");
    }

  private:
    bool terminal_;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), shown_{};
};

}  // namespace

int disperse_command(const DisperseArgs& a) {
    std::string why;
    const auto text = read_input_file(a.input, why);
    if (!text) {
        std::cerr << "paraload disperse: " << a.input << ": " << why << '\n';
        return kExitBadInput;
    }
    // As paraload rerun reads the study's stored text (study_case.hpp).
    const study::StudyCase study_case = study::read_study_case(*text, a.input);
    const study::Dispersions& dispersions = study_case.dispersions;
    const std::uint64_t seed = a.seed ? *a.seed : dispersions.seed.value_or(1);
    const study::Sampling sampling =
        !a.sampling.empty() ? *study::sampling_from_name(a.sampling)
                            : dispersions.sampling.value_or(study::Sampling::monte_carlo);

    study::StudyInfo info;
    info.case_text = *text;
    info.options = "{\"command\": \"disperse\"}";
    info.version = "0.1.0";
    info.seed = seed;
    info.case_count = a.cases;
    info.sampling = std::string(study::sampling_name(sampling));
    for (const study::DispersedInput& d : dispersions.inputs) info.inputs.push_back(d.path);
    info.outputs = study::case_output_names();
    // A slice of the indices into a database of its own (paraload merge joins them).
    std::pair<std::uint64_t, std::uint64_t> range{0, a.cases};
    if (a.shards > 0) {
        range = study::shard_range(a.shard, a.shards, a.cases);
        info.shard = std::to_string(a.shard) + "/" + std::to_string(a.shards);
    }

    try {
        // Under mpirun, two ranks or more: the study over the ranks.
        StudyProgressLine ranks_line;
        if (const auto status =
                disperse_on_mpi_ranks(a, info, study_case.nominal, dispersions, sampling, range,
                                      [&](const study::StudyProgress& p) { ranks_line.update(p); }))
            return *status;
        study::StudyStore store(a.output, info);
        const study::DispersionSampler sampler(dispersions, seed, a.cases, sampling);
        const study::StudyCaseRunner runner(study_case.nominal, dispersions);
        StudyProgressLine line;
        study::StudyRunOptions options;
        options.threads = a.threads;
        options.begin = range.first;
        options.end = range.second;
        if (!a.quiet) options.progress = [&](const study::StudyProgress& p) { line.update(p); };
        // An empty slice (more shards than cases) is an empty study; the
        // driver's end 0 would mean every case.
        const study::StudyProgress p =
            range.first == range.second
                ? study::StudyProgress{}
                : study::run_study(
                      store, sampler,
                      [&](std::uint64_t, std::span<const double> draws) { return runner(draws); },
                      options);
        if (!a.quiet && a.shards > 0)
            std::cerr << a.output << ": shard " << info.shard << ", cases " << range.first << " to "
                      << range.second << " (exclusive) of " << a.cases << ": " << store.row_count()
                      << " of " << range.second - range.first << " stored (" << p.done
                      << " run now, " << p.failed << " failed)\n";
        else if (!a.quiet)
            std::cerr << a.output << ": " << store.row_count() << " of " << a.cases
                      << " cases stored (" << p.done << " run now, " << p.failed << " failed)\n";
        return kExitOk;
    } catch (const study::StudyStoreError& e) {
        std::cerr << "paraload disperse: " << e.what() << '\n';
        return kExitUsage;
    }
}

}  // namespace paraload::app
