// The dispersion study's speed and size targets (issue 14; docs/dispersion.md,
// "Speed and size") on examples/sample_dispersion.toml:
//
//   memory     peak RSS of `paraload disperse` (a child process, wait4) at two
//              study sizes, each running the same number of cases (--shard);
//   whole      a study at 1 thread, everything included (reading the case,
//              the sampler, the runs, the database): cases per core-hour by
//              the process's CPU time and by the wall clock;
//   store      the same rows (read back from that study) written again into
//              a new database, alone: the database's share of the study;
//   threads    the same study at 2 threads: wall-clock efficiency 1 -> 2,
//              with the load average before and after (a shared machine);
//   size       a database of --store-rows rows (the study's real rows,
//              cycled with new case indices): bytes per case;
//   accuracy   --accuracy-cases cases with the case file's integrator
//              against the same cases at rtol = atol = 1e-9: the largest
//              relative difference in peak tension (and 1e-8 against 1e-9
//              on a few cases: how far the reference is from converged).
//
//   study_bench [--cases N] [--accuracy-cases M] [--store-rows R]
//               [--rss-small N1] [--rss-large N2] [--rss-run K] [--dir DIR]
//               [--repeat R]      (each study R times, the best wall time kept)
//               [--case FILE]     (a case file with [dispersions]; default the example)
//               [--integrator M] [--rtol X] [--atol X]   (the study's, over the case file's)
//
// The memory section runs first, while this process is small: a child's
// peak RSS cannot be below what it inherits at fork.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "paraload/io/read_input_file.hpp"
#include "paraload/study/case_runner.hpp"
#include "paraload/study/study_case.hpp"
#include "paraload/study/study_driver.hpp"
#include "paraload/study/study_store.hpp"

namespace {

using namespace paraload;
namespace fs = std::filesystem;

struct Options {
    std::uint64_t cases = 2000;
    std::uint64_t accuracy_cases = 1000;
    std::uint64_t store_rows = 1000000;
    std::uint64_t rss_small = 10000, rss_large = 1000000, rss_run = 500;
    std::uint64_t repeat = 1;  // the studies at 1 and 2 threads: the best wall of each
    std::string dir;
    std::string case_file = PARALOAD_DISPERSION_EXAMPLE;
    RunOverrides integrator;  // the study's integrator, over the case file's
};

double tolerance_value(const char* flag, const char* text) {
    char* end = nullptr;
    const double v = std::strtod(text, &end);
    if (end == text || *end != '\0' || !(v > 0) || !std::isfinite(v))
        throw std::invalid_argument(std::string(flag) +
                                    ": expected a positive finite number, found '" + text + "'");
    return v;
}

std::uint64_t number(const char* flag, const char* text) {
    char* end = nullptr;
    const unsigned long long v = std::strtoull(text, &end, 10);
    if (end == text || *end != '\0' || v == 0)
        throw std::invalid_argument(std::string(flag) + ": expected a positive integer, found '" +
                                    text + "'");
    return v;
}

IntegrationMethod method(const std::string& name) {
    if (name == "rk4") return IntegrationMethod::rk4;
    if (name == "dopri5") return IntegrationMethod::dopri5;
    if (name == "ros34pw2") return IntegrationMethod::ros34pw2;
    throw std::invalid_argument("--integrator: expected rk4, dopri5 or ros34pw2, found '" + name +
                                "'");
}

Options parse(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (i + 1 >= argc) throw std::invalid_argument(a + ": expected a value after it");
        const char* v = argv[++i];
        if (a == "--cases")
            o.cases = number("--cases", v);
        else if (a == "--accuracy-cases")
            o.accuracy_cases = number("--accuracy-cases", v);
        else if (a == "--store-rows")
            o.store_rows = number("--store-rows", v);
        else if (a == "--rss-small")
            o.rss_small = number("--rss-small", v);
        else if (a == "--rss-large")
            o.rss_large = number("--rss-large", v);
        else if (a == "--rss-run")
            o.rss_run = number("--rss-run", v);
        else if (a == "--repeat")
            o.repeat = number("--repeat", v);
        else if (a == "--dir")
            o.dir = v;
        else if (a == "--case")
            o.case_file = v;
        else if (a == "--rtol")
            o.integrator.rtol = tolerance_value("--rtol", v);
        else if (a == "--atol")
            o.integrator.atol = tolerance_value("--atol", v);
        else if (a == "--integrator")
            o.integrator.method = method(v);
        else
            throw std::invalid_argument("unknown option " + a);
    }
    if (o.rss_run > o.rss_small || o.rss_small > o.rss_large)
        throw std::invalid_argument("expected --rss-run <= --rss-small <= --rss-large");
    return o;
}

double wall_now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

double cpu_now() {  // the process's CPU time, every thread's
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::string load_average() {
    double l[3] = {0, 0, 0};
    if (getloadavg(l, 3) != 3) return "unknown";
    char s[64];
    std::snprintf(s, sizeof s, "%.2f %.2f %.2f", l[0], l[1], l[2]);
    return s;
}

double self_peak_mb() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) / 1024.0;  // KiB on Linux
}

// Runs the command; its peak RSS in MB, and its CPU seconds. Throws if it fails.
std::pair<double, double> child_peak(const std::vector<std::string>& args) {
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
        execv(argv[0], argv.data());
        _exit(127);
    }
    int status = 0;
    rusage u{};
    if (wait4(pid, &status, 0, &u) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw std::runtime_error(args[0] + " failed (status " + std::to_string(status) + ")");
    const double cpu = static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
                       1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
    return {static_cast<double>(u.ru_maxrss) / 1024.0, cpu};
}

std::uintmax_t database_bytes(const std::string& path) {
    std::uintmax_t total = 0;
    for (const char* suffix : {"", "-wal", "-shm"})
        if (fs::exists(path + suffix)) total += fs::file_size(path + suffix);
    return total;
}

struct Study {
    study::StudyCase study_case;
    std::string text;
};

// The case file the bench runs (--case, else the example).
std::string case_file;

Study read_example() {
    std::string why;
    const auto text = read_input_file(case_file, why);
    if (!text) throw std::runtime_error(case_file + ": " + why);
    return {study::read_study_case(*text, case_file), *text};
}

study::StudyInfo study_info(const Study& s, std::uint64_t case_count) {
    const auto& d = s.study_case.dispersions;
    study::StudyInfo info;
    info.case_text = s.text;
    info.options = "{\"command\": \"study_bench\"}";
    info.version = "0.1.0";
    info.seed = d.seed.value_or(1);
    info.case_count = case_count;
    info.sampling =
        std::string(study::sampling_name(d.sampling.value_or(study::Sampling::monte_carlo)));
    for (const auto& in : d.inputs) info.inputs.push_back(in.path);
    info.outputs = study::case_output_names();
    return info;
}

struct Timing {
    double wall = 0, cpu = 0;
};

void remove_database(const std::string& path) {
    for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(path + suffix);
}

// The whole study, as `paraload disperse` runs it: read, sample, run, store.
Timing whole_study(const std::string& db, std::uint64_t n, unsigned threads,
                   const RunOverrides& integrator) {
    remove_database(db);
    const double w0 = wall_now(), c0 = cpu_now();
    {  // closing the database (its last commit, the WAL's checkpoint) included
        const Study s = read_example();
        const auto& d = s.study_case.dispersions;
        study::StudyStore store(db, study_info(s, n));
        const study::DispersionSampler sampler(d, d.seed.value_or(1), n,
                                               d.sampling.value_or(study::Sampling::monte_carlo));
        const study::StudyCaseRunner runner(s.study_case.nominal, d, integrator);
        study::StudyRunOptions options;
        options.threads = threads;
        const auto p = study::run_study(
            store, sampler,
            [&](std::uint64_t, std::span<const double> draws) { return runner(draws); }, options);
        if (p.done != n)
            throw std::runtime_error("the study ran " + std::to_string(p.done) + " cases");
    }
    return {wall_now() - w0, cpu_now() - c0};
}

// The rows into a new database, cycled to `count` rows: the store alone.
Timing store_alone(const std::string& db, const Study& s, const std::vector<study::CaseRow>& rows,
                   std::uint64_t count) {
    const double w0 = wall_now(), c0 = cpu_now();
    {
        study::StudyStore store(db, study_info(s, count));
        for (std::uint64_t i = 0; i < count; ++i) {
            study::CaseRow row = rows[i % rows.size()];
            row.case_index = i;
            store.add(std::move(row));
        }
    }  // the destructor commits the last batch and closes (checkpointing the WAL)
    return {wall_now() - w0, cpu_now() - c0};
}

struct Accuracy {
    double max_relative = 0;
    std::uint64_t worst_case = 0, compared = 0, status_differs = 0;
    double cpu_default = 0, cpu_reference = 0;
};

Accuracy compare_peak_tension(const Study& s, std::uint64_t n, RunOverrides test,
                              RunOverrides reference) {
    const auto& d = s.study_case.dispersions;
    const study::DispersionSampler sampler(d, d.seed.value_or(1), n,
                                           d.sampling.value_or(study::Sampling::monte_carlo));
    const study::StudyCaseRunner run_test(s.study_case.nominal, d, std::move(test));
    const study::StudyCaseRunner run_reference(s.study_case.nominal, d, std::move(reference));
    Accuracy a;
    for (std::uint64_t i = 0; i < n; ++i) {
        const std::vector<double> draws = sampler.values(i);
        double c0 = cpu_now();
        const study::CaseOutcome t = run_test(draws);
        a.cpu_default += cpu_now() - c0;
        c0 = cpu_now();
        const study::CaseOutcome r = run_reference(draws);
        a.cpu_reference += cpu_now() - c0;
        if (t.status != r.status) ++a.status_differs;
        if (t.status != study::CaseStatus::ok || r.status != study::CaseStatus::ok) continue;
        double rel = std::abs(t.outputs[0] - r.outputs[0]) / std::abs(r.outputs[0]);
        if (!std::isfinite(rel)) rel = INFINITY;  // a peak that is not a number: the worst
        ++a.compared;
        if (rel > a.max_relative) {
            a.max_relative = rel;
            a.worst_case = i;
        }
    }
    return a;
}

RunOverrides tolerance(double tol) {
    RunOverrides o;
    o.rtol = tol;
    o.atol = tol;
    return o;
}

void run(const Options& o) {
    const std::string dir =
        o.dir.empty()
            ? (fs::temp_directory_path() / ("study_bench." + std::to_string(getpid()))).string()
            : o.dir;
    fs::create_directories(dir);
    case_file = o.case_file;
    std::printf("case file: %s\n", case_file.c_str());
    std::printf("the study's integrator: the case file's%s%s%s\n",
                o.integrator.method ? ", method overridden" : "",
                o.integrator.rtol ? (", rtol " + std::to_string(*o.integrator.rtol)).c_str() : "",
                o.integrator.atol ? (", atol " + std::to_string(*o.integrator.atol)).c_str() : "");
    std::printf("machine: %u hardware threads, load average %s (1, 5, 15 min)\n",
                std::max(1u, std::thread::hardware_concurrency()), load_average().c_str());

    // Memory: the command at two study sizes, the same cases run in each.
    std::printf("\nmemory (paraload disperse, --rss-run %llu cases of each study):\n",
                static_cast<unsigned long long>(o.rss_run));
    std::printf("  this process before: %.1f MB (a child's floor)\n", self_peak_mb());
    for (const std::uint64_t n : {o.rss_small, o.rss_large}) {
        const std::string db = dir + "/rss_" + std::to_string(n) + ".db";
        remove_database(db);
        const std::uint64_t shards = n / o.rss_run;
        const auto [mb, cpu] =
            child_peak({PARALOAD_EXECUTABLE, "disperse", case_file, "-n", std::to_string(n),
                        "--shard", "1/" + std::to_string(shards), "--quiet", "-o", db});
        std::printf("  N = %llu (shard 1/%llu): peak RSS %.1f MB, CPU %.2f s\n",
                    static_cast<unsigned long long>(n), static_cast<unsigned long long>(shards), mb,
                    cpu);
    }

    // The whole study at 1 thread.
    const std::string db1 = dir + "/study_1.db", db2 = dir + "/study_2.db";
    const std::string load_before = load_average();
    // The run with the best wall time of R (the CPU time is that run's).
    const auto best = [&](const std::string& db, unsigned threads) {
        Timing b{INFINITY, INFINITY};
        for (std::uint64_t r = 0; r < o.repeat; ++r) {
            const Timing t = whole_study(db, o.cases, threads, o.integrator);
            if (t.wall < b.wall) b = t;
        }
        return b;
    };
    const Timing one = best(db1, 1);
    const double n = static_cast<double>(o.cases);
    std::printf("\nwhole study, %llu cases, 1 thread (read, sample, run, store), best of %llu:\n",
                static_cast<unsigned long long>(o.cases),
                static_cast<unsigned long long>(o.repeat));
    std::printf("  wall %.2f s, CPU %.2f s: %.3g cases per core-hour by CPU, %.3g by wall\n",
                one.wall, one.cpu, n / one.cpu * 3600, n / one.wall * 3600);
    std::printf("  %.3f ms CPU a case\n", 1e3 * one.cpu / n);

    // The store alone, on the same rows.
    const Study s = read_example();
    const std::vector<study::CaseRow> rows = study::read_cases(db1);
    const std::string db_store = dir + "/store_only.db";
    remove_database(db_store);
    const Timing store = store_alone(db_store, s, rows, o.cases);
    std::printf("\nstore alone, the same %llu rows into a new database:\n",
                static_cast<unsigned long long>(o.cases));
    std::printf("  wall %.4f s, CPU %.4f s: %.2f %% of the study's wall, %.2f %% of its CPU\n",
                store.wall, store.cpu, 100 * store.wall / one.wall, 100 * store.cpu / one.cpu);

    // Two threads.
    const Timing two = best(db2, 2);
    const std::string load_after = load_average();
    std::printf("\nthreads, %llu cases:\n", static_cast<unsigned long long>(o.cases));
    std::printf("  1 thread wall %.2f s, 2 threads wall %.2f s: efficiency %.1f %%\n", one.wall,
                two.wall, 100 * one.wall / (2 * two.wall));
    std::printf("  CPU 1 thread %.2f s, 2 threads %.2f s: ratio %.3f (the work threads add)\n",
                one.cpu, two.cpu, two.cpu / one.cpu);
    std::printf("  load average before %s, after %s\n", load_before.c_str(), load_after.c_str());
    const std::vector<study::CaseRow> rows2 = study::read_cases(db2);
    bool same = rows.size() == rows2.size();
    for (std::size_t i = 0; same && i < rows.size(); ++i) same = rows[i].identical(rows2[i]);
    std::printf("  the 2-thread table equals the 1-thread table bit for bit: %s\n",
                same ? "yes" : "NO");
    if (!same) throw std::runtime_error("the 2-thread study differs from the 1-thread study");

    // Size.
    const std::string db_size = dir + "/size.db";
    remove_database(db_size);
    const Timing size_time = store_alone(db_size, s, rows, o.store_rows);
    const double bytes = static_cast<double>(database_bytes(db_size));
    std::printf("\nsize, %llu rows (the study's rows cycled):\n",
                static_cast<unsigned long long>(o.store_rows));
    std::printf(
        "  %.0f bytes, %.1f bytes a case, %.3f GB at 1e6 cases; written in %.2f s wall "
        "(%.1f us a row)\n",
        bytes, bytes / static_cast<double>(o.store_rows),
        bytes / static_cast<double>(o.store_rows) * 1e6 / 1e9, size_time.wall,
        1e6 * size_time.wall / static_cast<double>(o.store_rows));
    const double study_bytes = static_cast<double>(database_bytes(db1));
    std::printf("  the %llu-case study's own database: %.0f bytes, %.1f a case\n",
                static_cast<unsigned long long>(o.cases), study_bytes, study_bytes / n);

    // Accuracy.
    const Accuracy a = compare_peak_tension(s, o.accuracy_cases, o.integrator, tolerance(1e-9));
    std::printf(
        "\naccuracy, %llu cases, the study's integrator against the case file's method at "
        "rtol = atol = 1e-9:\n",
        static_cast<unsigned long long>(o.accuracy_cases));
    std::printf(
        "  peak tension: max relative difference %.3g (case %llu), %llu cases compared, "
        "%llu with a different status\n",
        a.max_relative, static_cast<unsigned long long>(a.worst_case),
        static_cast<unsigned long long>(a.compared),
        static_cast<unsigned long long>(a.status_differs));
    std::printf("  CPU %.3f ms a case (default), %.3f ms (1e-9)\n",
                1e3 * a.cpu_default / static_cast<double>(o.accuracy_cases),
                1e3 * a.cpu_reference / static_cast<double>(o.accuracy_cases));
    const std::uint64_t few = std::min<std::uint64_t>(o.accuracy_cases, 50);
    const Accuracy r = compare_peak_tension(s, few, tolerance(1e-8), tolerance(1e-9));
    std::printf("  the reference: 1e-8 against 1e-9 on %llu cases, max relative difference %.3g\n",
                static_cast<unsigned long long>(few), r.max_relative);

    fs::remove_all(dir);
}

}  // namespace

int main(int argc, char** argv) {
    try {
        run(parse(argc, argv));
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "study_bench: " << e.what() << '\n';
        return 1;
    }
}
