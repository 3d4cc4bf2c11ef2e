// paraload disperse over MPI ranks (built with PARALOAD_MPI): the hook
// disperse_command calls before it opens the study database.
#pragma once

#include <functional>
#include <optional>
#include <utility>

#include "commands.hpp"
#include "paraload/run/run_request.hpp"
#include "paraload/study/dispersions.hpp"
#include "paraload/study/study_driver.hpp"

namespace paraload::app {

// Under an MPI launcher with two ranks or more (`mpirun -n K paraload
// disperse ...`): runs the study over the ranks, rank 0 the one writer and
// the only one printing, and gives the exit status; an error on any rank
// ends every rank with its message and a non-zero status. std::nullopt
// when not built with MPI, not started by a launcher, or on one rank: the
// caller runs the study on threads, as without MPI. `cases` is the slice
// of the case indices to run, [first, second).
std::optional<int> disperse_on_mpi_ranks(
    const DisperseArgs& args, const study::StudyInfo& info, const CaseRun& nominal,
    const study::Dispersions& dispersions, study::Sampling sampling,
    std::pair<std::uint64_t, std::uint64_t> cases,
    const std::function<void(const study::StudyProgress&)>& progress);

}  // namespace paraload::app
