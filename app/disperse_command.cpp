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
#include "paraload/study/study_setup.hpp"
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
    const study::StudySetup setup =
        study::set_up_study(*text, a.input, {a.cases, a.seed, a.sampling, a.shard, a.shards});
    const study::StudyInfo& info = setup.info;
    const auto& range = setup.range;

    try {
        // Under mpirun, two ranks or more: the study over the ranks.
        StudyProgressLine ranks_line;
        if (const auto status = disperse_on_mpi_ranks(
                a, info, setup.study_case.nominal, setup.study_case.dispersions, setup.sampling,
                range, [&](const study::StudyProgress& p) { ranks_line.update(p); }))
            return *status;
        study::StudyStore store(a.output, info);
        StudyProgressLine line;
        study::StudyRunOptions options;
        options.threads = a.threads;
        if (!a.quiet) options.progress = [&](const study::StudyProgress& p) { line.update(p); };
        const study::StudyProgress p = study::run_set_up_study(store, setup, options);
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
