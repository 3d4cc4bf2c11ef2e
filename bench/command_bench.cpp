// The whole `paraload run` command on the sample, start-up included: the
// process is spawned, runs and is waited for, its outputs going to
// /dev/null. Beside it the cost of spawning /bin/true, of startup_floor.cpp
// (the deck read and the listing's bytes written, nothing computed) and of
// `paraload --version`: the floors any such command has on this machine, so
// that what the run itself adds can be read off (docs/numerics.md,
// "Start-up").
#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cstdlib>
#include <ostream>
#include <streambuf>
#include <string>
#include <vector>

#include "paraload/dynamics/model.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/io/output/csv_writer.hpp"
#include "paraload/io/output/listing_writer.hpp"
#include "paraload/run/run_control.hpp"

extern char** environ;

namespace {

// Runs `argv` with standard output and error sent to /dev/null; false if it
// could not be started or did not exit with 0.
bool run_quietly(const std::vector<std::string>& argv) {
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    pid_t pid = 0;
    const int started = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (started != 0) return false;
    int status = 0;
    if (waitpid(pid, &status, 0) != pid) return false;
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

void spawn_benchmark(benchmark::State& state, const std::vector<std::string>& argv) {
    for (auto _ : state) {
        if (!run_quietly(argv)) {
            state.SkipWithError(("could not run " + argv[0]).c_str());
            return;
        }
    }
}

const std::string kParaload = PARALOAD_EXECUTABLE;
const std::string kFloor = PARALOAD_FLOOR_EXECUTABLE;
const std::string kDeck = PARALOAD_SAMPLE_DECK;

// A stream buffer that discards what is written to it and counts the bytes.
class NullBuffer : public std::streambuf {
  public:
    std::streamsize count = 0;

  protected:
    int overflow(int c) override {
        ++count;
        return c;
    }
    std::streamsize xsputn(const char*, std::streamsize n) override {
        count += n;
        return n;
    }
};

// The bytes of the sample's 1973 listing, as `paraload run` writes them.
std::streamsize sample_listing_bytes() {
    const paraload::Case c = paraload::read_deck_file(kDeck).runs.at(0);
    const paraload::Model m = paraload::build_model(c, paraload::ModelOptions::listing_1973());
    NullBuffer counter;
    std::ostream out(&counter);
    paraload::write_listing(out, c, paraload::run_case(m, 1));
    return counter.count;
}

void BM_SpawnTrue(benchmark::State& state) {
    spawn_benchmark(state, {"/bin/true"});
}
// startup_floor.cpp: the deck read and the listing's bytes written by a
// program linked as paraload is, with no computation.
void BM_StartupFloor(benchmark::State& state) {
    static const std::string bytes = std::to_string(sample_listing_bytes());
    state.counters["bytes"] = static_cast<double>(std::stol(bytes));
    spawn_benchmark(state, {kFloor, kDeck, bytes});
}
void BM_ParaloadVersion(benchmark::State& state) {
    spawn_benchmark(state, {kParaload, "--version"});
}
// The listing written (to /dev/null: `paraload run` writes none unless asked).
void BM_ParaloadRunSample1973(benchmark::State& state) {
    spawn_benchmark(state, {kParaload, "run", "--quiet", kDeck, "--listing", "/dev/null"});
}
void BM_ParaloadRunSampleManual(benchmark::State& state) {
    spawn_benchmark(state, {kParaload, "run", "--quiet", "--equations", "manual", kDeck,
                            "--listing", "/dev/null"});
}
// Listing, CSV and JSON summary all written.
void BM_ParaloadRunSampleAllOutputs(benchmark::State& state) {
    spawn_benchmark(state, {kParaload, "run", "--quiet", kDeck, "--listing", "/dev/null", "--csv",
                            "/dev/null", "--summary", "/dev/null"});
}

// The parts of the command in-process (warm): reading the deck, the run,
// writing its listing and its CSV to a stream that discards them (NullBuffer).
void BM_ReadSampleDeck(benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(paraload::read_deck_file(kDeck));
}
void BM_WriteSampleListing(benchmark::State& state) {
    const paraload::Case c = paraload::read_deck_file(kDeck).runs.at(0);
    const paraload::Model m = paraload::build_model(c, paraload::ModelOptions::listing_1973());
    const paraload::RunResult r = paraload::run_case(m, 1);
    NullBuffer null;
    std::ostream out(&null);
    for (auto _ : state) paraload::write_listing(out, c, r);
}
void BM_WriteSampleCsv(benchmark::State& state) {
    const paraload::Case c = paraload::read_deck_file(kDeck).runs.at(0);
    const paraload::Model m = paraload::build_model(c, paraload::ModelOptions::listing_1973());
    const paraload::RunResult r = paraload::run_case(m, 1);
    NullBuffer null;
    std::ostream out(&null);
    for (auto _ : state) paraload::write_csv_rows(out, r);
}

BENCHMARK(BM_ReadSampleDeck)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WriteSampleListing)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WriteSampleCsv)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SpawnTrue)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StartupFloor)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ParaloadVersion)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ParaloadRunSample1973)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ParaloadRunSampleManual)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ParaloadRunSampleAllOutputs)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
