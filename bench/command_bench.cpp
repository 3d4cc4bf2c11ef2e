// The whole `paraload run` command on the sample, start-up included: the
// process is spawned, runs and is waited for, its outputs going to
// /dev/null. Beside it the cost of spawning /bin/true and `paraload
// --version`, the floor any command has on this machine, so that what the
// run itself adds can be read off (docs/numerics.md, "Speed").
#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cstdlib>
#include <string>
#include <vector>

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
const std::string kDeck = PARALOAD_SAMPLE_DECK;

void BM_SpawnTrue(benchmark::State& state) {
    spawn_benchmark(state, {"/bin/true"});
}
void BM_ParaloadVersion(benchmark::State& state) {
    spawn_benchmark(state, {kParaload, "--version"});
}
// The listing on standard output, as `paraload run` writes it by default.
void BM_ParaloadRunSample1973(benchmark::State& state) {
    spawn_benchmark(state, {kParaload, "run", "--quiet", kDeck});
}
void BM_ParaloadRunSampleManual(benchmark::State& state) {
    spawn_benchmark(state, {kParaload, "run", "--quiet", "--equations", "manual", kDeck});
}
// Listing, CSV and JSON summary all written.
void BM_ParaloadRunSampleAllOutputs(benchmark::State& state) {
    spawn_benchmark(state, {kParaload, "run", "--quiet", kDeck, "--csv", "/dev/null", "--summary",
                            "/dev/null"});
}

BENCHMARK(BM_SpawnTrue)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ParaloadVersion)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ParaloadRunSample1973)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ParaloadRunSampleManual)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ParaloadRunSampleAllOutputs)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
