// A dispersion study over MPI ranks (`mpirun -n K paraload disperse ...`):
// rank 0 is the one writer, which opens the study database, hands out the
// case indices it is missing in batches to the other ranks as they ask
// (dynamic scheduling: a slow case does not hold a rank idle), runs cases
// itself between messages, and stores every row as the threaded driver
// does. The workers run each case with run_case() (study_driver.hpp), the
// same function the threads use, and send the rows back bit for bit
// (case_row_codec.hpp). Case i's draws depend on (seed, i, input) only, so
// the database is the threaded run's, row for row and bit for bit.
//
// Built only with PARALOAD_MPI (OpenMPI from Debian); the rest of the
// library does not know MPI.
#pragma once

#include <cstddef>

#include "paraload/study/study_driver.hpp"

namespace paraload::mpi {

// True when an MPI launcher (mpirun, mpiexec, srun with PMI or PMIx) started
// this process, told by the environment it sets. Without one, MPI is not
// initialised at all: a singleton MPI_Init would start OpenMPI's runtime
// for nothing.
bool started_by_mpi_launcher();

// MPI from construction (MPI_Init) to destruction (MPI_Finalize), on
// MPI_COMM_WORLD.
class MpiSession {
  public:
    MpiSession();
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;

    int rank() const { return rank_; }
    int size() const { return size_; }
    // Rank 0's `go` on every rank (collective: every rank calls it).
    bool agree(bool go) const;
    // Ends every rank of the study with `exit_code` (MPI_Abort).
    [[noreturn]] void abort(int exit_code) const;

  private:
    int rank_ = 0, size_ = 1;
};

// Rank 0 of a session of two ranks or more: runs the cases of the options'
// [begin, end) that `store` has no row for, on every rank, and stores their
// rows; returns the progress at the end, the rows committed. The options'
// thread count is not used (one thread a rank).
study::StudyProgress run_study_as_writer(const MpiSession& session, study::StudyStore& store,
                                         const study::DispersionSampler& sampler,
                                         const study::CaseRunner& runner,
                                         const study::StudyRunOptions& options);

// Every other rank: runs the cases rank 0 hands out until it says stop.
void run_study_as_worker(const MpiSession& session, const study::DispersionSampler& sampler,
                         const study::CaseRunner& runner, std::size_t output_count);

}  // namespace paraload::mpi
