#include "disperse_mpi.hpp"

#include <algorithm>
#include <cstdlib>
#include <iostream>

#ifdef PARALOAD_WITH_MPI
#include <memory>
#include <string>

#include "paraload/mpi/mpi_study.hpp"
#include "paraload/study/case_runner.hpp"
#include "paraload/study/study_store.hpp"
#endif

namespace paraload::app {

#ifndef PARALOAD_WITH_MPI

// Without MPI, the ranks a launcher started would each run the whole study
// into the same database: refused, once (rank 0 prints).
std::optional<int> disperse_on_mpi_ranks(const DisperseArgs&, const study::StudyInfo&,
                                         const CaseRun&, const study::Dispersions&, study::Sampling,
                                         std::pair<std::uint64_t, std::uint64_t>,
                                         const std::function<void(const study::StudyProgress&)>&) {
    const auto number = [](const char* name) {
        const char* value = std::getenv(name);
        return value ? std::atol(value) : 0L;
    };
    const long ranks = std::max(number("OMPI_COMM_WORLD_SIZE"), number("PMI_SIZE"));
    if (ranks <= 1) return std::nullopt;
    if (number("OMPI_COMM_WORLD_RANK") == 0 && number("PMI_RANK") == 0)
        std::cerr << "paraload disperse: started on " << ranks
                  << " MPI ranks, but this paraload is built without MPI: build it with "
                     "-DPARALOAD_MPI=ON, or run one process with --threads\n";
    return kExitUsage;
}

#else

std::optional<int> disperse_on_mpi_ranks(
    const DisperseArgs& a, const study::StudyInfo& info, const CaseRun& nominal,
    const study::Dispersions& dispersions, study::Sampling sampling,
    std::pair<std::uint64_t, std::uint64_t> cases,
    const std::function<void(const study::StudyProgress&)>& progress) {
    if (!mpi::started_by_mpi_launcher()) return std::nullopt;
    const study::DispersionSampler sampler(dispersions, info.seed, info.case_count, sampling);
    const study::StudyCaseRunner case_runner(nominal, dispersions);
    const study::CaseRunner runner = [&](std::uint64_t, std::span<const double> draws) {
        return case_runner(draws);
    };

    mpi::MpiSession session;
    if (session.size() == 1) return std::nullopt;
    const bool writer = session.rank() == 0;
    if (a.threads > 1) {
        if (writer)
            std::cerr << "paraload disperse: --threads " << a.threads << " under mpirun with "
                      << session.size()
                      << " ranks: a rank runs one thread; start more ranks instead (mpirun -n "
                      << session.size() * static_cast<int>(a.threads) << ")\n";
        return kExitUsage;
    }

    // Rank 0 opens the database; every rank learns whether it could.
    std::unique_ptr<study::StudyStore> store;
    if (writer) {
        try {
            store = std::make_unique<study::StudyStore>(a.output, info);
        } catch (const study::StudyStoreError& e) {
            std::cerr << "paraload disperse: " << e.what() << '\n';
        }
    }
    if (!session.agree(store != nullptr)) return kExitUsage;

    try {
        if (!writer) {
            mpi::run_study_as_worker(session, sampler, runner, info.outputs.size());
            return kExitOk;
        }
        study::StudyRunOptions options;
        // An empty slice as [N, N): the driver's end 0 would mean every case.
        const bool empty = cases.first == cases.second;
        options.begin = empty ? info.case_count : cases.first;
        options.end = empty ? info.case_count : cases.second;
        if (!a.quiet) options.progress = progress;
        const study::StudyProgress p =
            mpi::run_study_as_writer(session, *store, sampler, runner, options);
        if (!a.quiet)
            std::cerr << a.output << ": " << store->row_count() << " of " << a.cases
                      << " cases stored (" << p.done << " run now on " << session.size()
                      << " ranks, " << p.failed << " failed)\n";
        return kExitOk;
    } catch (const std::exception& e) {
        std::cerr << "paraload disperse: rank " << session.rank() << " of " << session.size()
                  << ": " << e.what() << '\n';
        // The rows committed stay, as when the study is killed; a re-run
        // completes it.
        if (store) {
            try {
                store->commit();
            } catch (...) {
            }
        }
        session.abort(dynamic_cast<const study::StudyStoreError*>(&e) ? kExitOutput
                                                                      : kExitInternal);
    }
}

#endif

}  // namespace paraload::app
