#include "paraload/mpi/mpi_study.hpp"

#include <mpi.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <deque>
#include <list>
#include <stdexcept>
#include <thread>
#include <vector>

#include "paraload/study/case_row_codec.hpp"

namespace paraload::mpi {

namespace {

// Rank 0 to a worker: up to kMaxBatch case indices (none: stop). A worker
// to rank 0: the encoded rows of one batch.
constexpr int kTagAssign = 1;
constexpr int kTagRows = 2;
// A batch is at most 64 cases (0.2-0.6 s of the example's cases): few
// messages, and the last batches are shorter (see batch_size).
constexpr std::size_t kMaxBatch = 64;
// A rank with nothing to run polls at this interval (a case takes 1 ms or
// more): a blocking MPI call spins, taking a core from another rank when
// the ranks outnumber the cores.
constexpr auto kPollInterval = std::chrono::microseconds(100);

void check(int rc, const char* what) {
    // MPI's default handler aborts first; this is for one that returns.
    if (rc != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

}  // namespace

bool started_by_mpi_launcher() {
    for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
        if (std::getenv(name)) return true;
    return false;
}

MpiSession::MpiSession() {
    check(MPI_Init(nullptr, nullptr), "MPI_Init");
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
    MPI_Finalize();
}

bool MpiSession::agree(bool go) const {
    int value = go ? 1 : 0;
    check(MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Bcast");
    return value == 1;
}

void MpiSession::abort(int exit_code) const {
    MPI_Abort(MPI_COMM_WORLD, exit_code);
    std::_Exit(exit_code);  // MPI_Abort does not return; in case it does
}

study::StudyProgress run_study_as_writer(const MpiSession& session, study::StudyStore& store,
                                         const study::DispersionSampler& sampler,
                                         const study::CaseRunner& runner,
                                         const study::StudyRunOptions& options) {
    const study::StudyInfo& info = store.info();
    const std::vector<std::uint64_t> todo = study::cases_to_run(store, sampler, options);
    const auto ranks = static_cast<std::size_t>(session.size());

    study::StudyProgress progress;
    progress.total = todo.size();
    const auto record = [&](study::CaseRow row) {
        ++progress.done;
        if (row.status != study::CaseStatus::ok) ++progress.failed;
        store.add(std::move(row));
        if (options.progress) options.progress(progress);
    };

    // Guided scheduling: a batch is a share of what is left, so that the
    // ranks finish together, and at most kMaxBatch.
    std::size_t next = 0;
    const auto batch_size = [&] {
        const std::size_t left = todo.size() - next;
        return std::clamp<std::size_t>(left / (2 * ranks), 1, std::min(left, kMaxBatch));
    };
    struct Worker {
        int batches_out = 0;  // assigned, rows not back yet
        bool stopped = false;
    };
    std::vector<Worker> workers(ranks);
    const auto assign = [&](int r) {
        Worker& w = workers[static_cast<std::size_t>(r)];
        if (w.stopped) return;
        std::size_t n = 0;
        if (next < todo.size()) {
            n = batch_size();
            ++w.batches_out;
        } else {
            w.stopped = true;
        }
        check(MPI_Send(todo.data() + next, static_cast<int>(n), MPI_UINT64_T, r, kTagAssign,
                       MPI_COMM_WORLD),
              "MPI_Send");
        next += n;
    };
    const auto all_finished = [&] {
        for (std::size_t r = 1; r < ranks; ++r)
            if (!workers[r].stopped || workers[r].batches_out > 0) return false;
        return true;
    };
    // Two batches a worker: it runs one while the next is on its way.
    for (int r = 1; r < session.size(); ++r) {
        assign(r);
        assign(r);
    }

    std::vector<std::byte> bytes;
    const auto serve = [&] {
        while (true) {
            int waiting = 0;
            MPI_Status status;
            check(MPI_Iprobe(MPI_ANY_SOURCE, kTagRows, MPI_COMM_WORLD, &waiting, &status),
                  "MPI_Iprobe");
            if (!waiting) return;
            int count = 0;
            MPI_Get_count(&status, MPI_BYTE, &count);
            bytes.resize(static_cast<std::size_t>(count));
            check(MPI_Recv(bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, kTagRows,
                           MPI_COMM_WORLD, MPI_STATUS_IGNORE),
                  "MPI_Recv");
            for (study::CaseRow& row : study::decode_rows(bytes)) record(std::move(row));
            --workers[static_cast<std::size_t>(status.MPI_SOURCE)].batches_out;
            assign(status.MPI_SOURCE);
        }
    };

    // Rank 0 runs cases too, one at a time, answering the workers between
    // them; with nothing left to run it polls for their rows.
    while (true) {
        serve();
        if (next < todo.size()) {
            record(study::run_case(todo[next++], sampler, runner, info.outputs.size()));
        } else if (all_finished()) {
            break;
        } else {
            std::this_thread::sleep_for(kPollInterval);
        }
    }
    store.commit();
    return progress;
}

void run_study_as_worker([[maybe_unused]] const MpiSession& session,
                         const study::DispersionSampler& sampler, const study::CaseRunner& runner,
                         std::size_t output_count) {
    std::deque<std::vector<std::uint64_t>> batches;
    bool stop = false;
    std::array<std::uint64_t, kMaxBatch> incoming{};
    MPI_Request receive = MPI_REQUEST_NULL;
    const auto post_receive = [&] {
        check(MPI_Irecv(incoming.data(), static_cast<int>(incoming.size()), MPI_UINT64_T, 0,
                        kTagAssign, MPI_COMM_WORLD, &receive),
              "MPI_Irecv");
    };
    // Moves an arrived batch (or the stop) out of the receive.
    const auto take_arrival = [&](bool wait) {
        if (stop) return;
        int arrived = 0;
        MPI_Status status;
        // Waiting, a worker polls gently too: MPI_Wait would spin.
        while (true) {
            check(MPI_Test(&receive, &arrived, &status), "MPI_Test");
            if (arrived || !wait) break;
            std::this_thread::sleep_for(kPollInterval);
        }
        if (!arrived) return;
        int n = 0;
        MPI_Get_count(&status, MPI_UINT64_T, &n);
        if (n == 0) {
            stop = true;
            return;
        }
        batches.emplace_back(incoming.begin(), incoming.begin() + n);
        post_receive();
    };

    struct Send {
        std::vector<std::byte> bytes;
        MPI_Request request = MPI_REQUEST_NULL;
    };
    std::list<Send> sends;  // a list: the buffers stay where MPI has them
    const auto reap_sends = [&] {
        for (auto it = sends.begin(); it != sends.end();) {
            int done = 0;
            check(MPI_Test(&it->request, &done, MPI_STATUS_IGNORE), "MPI_Test");
            it = done ? sends.erase(it) : std::next(it);
        }
    };

    post_receive();
    while (true) {
        while (!stop && batches.empty()) take_arrival(true);
        if (batches.empty()) break;  // stopped, and every batch run
        const std::vector<std::uint64_t> batch = std::move(batches.front());
        batches.pop_front();
        Send& send = sends.emplace_back();
        for (std::uint64_t index : batch) {
            study::encode_row(study::run_case(index, sampler, runner, output_count), send.bytes);
            take_arrival(false);
        }
        check(MPI_Isend(send.bytes.data(), static_cast<int>(send.bytes.size()), MPI_BYTE, 0,
                        kTagRows, MPI_COMM_WORLD, &send.request),
              "MPI_Isend");
        reap_sends();
    }
    for (Send& s : sends) check(MPI_Wait(&s.request, MPI_STATUS_IGNORE), "MPI_Wait");
}

}  // namespace paraload::mpi
