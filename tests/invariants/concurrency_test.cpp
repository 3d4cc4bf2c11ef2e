// Many runs in one process on threads: every example (examples/*.toml and
// the sample deck) under each integrator its equations allow, run on four
// threads at once sharing one const Model, and all of them at once on a
// pool of threads, must give the serial run's outputs bit for bit: the
// listing, the CSV rows, every printed block, the peaks, the events, the
// diagnostics and the summary. Built as a binary of its own (concurrency_tests)
// so that .ci/tsan can run it under ThreadSanitizer with only the libraries.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "paraload/dynamics/model.hpp"
#include "paraload/integrate/integrator_settings.hpp"
#include "paraload/io/case/case_file.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/io/output/csv_writer.hpp"
#include "paraload/io/output/listing_writer.hpp"
#include "paraload/model_options.hpp"
#include "paraload/run/run_control.hpp"
#include "paraload/run/run_summary.hpp"

namespace paraload {
namespace {

constexpr int kThreads = 4;

// One run to repeat: a model (shared, const) and an integrator.
struct Job {
    std::string name;
    std::shared_ptr<const Model> model;
    IntegratorSettings integrator;
};

// Everything a run gives, as text; doubles in hexadecimal, so equal text is
// equal bits.
struct Outcome {
    std::string listing, csv, numbers;
};

std::string hex(double v) {
    char text[40];
    std::snprintf(text, sizeof text, "%a", v);
    return text;
}

void put_peak(std::ostringstream& out, const char* name, const Peak& p) {
    out << name << ' ' << hex(p.magnitude) << ' ' << hex(p.value) << ' ' << hex(p.time) << ' '
        << p.observed << '\n';
}

Outcome run_job(const Job& job) {
    SummaryRecorder recorder(*job.model);
    const StepObserver observer = recorder.observer();
    const RunResult r = run_case(*job.model, 1, job.integrator, &observer);
    const RunSummary s = recorder.finish(r, 0.);

    Outcome o;
    std::ostringstream listing, csv, n;
    write_listing(listing, job.model->input, r);
    write_csv_rows(csv, r);
    for (const PrintRecord& b : r.blocks) {
        for (const PrintColumn& c : kPrintColumnTable) n << hex(b.*c.field) << ' ';
        n << '\n';
    }
    for (const GeometryColumn& c : kGeometryColumnTable) n << hex(r.geometry.*c.field) << ' ';
    n << "\nend " << static_cast<int>(r.end_reason) << ' ' << r.final_block << " steps " << r.steps
      << " evaluations " << r.rhs_evaluations << " peak " << hex(r.peak_tension) << ' '
      << hex(r.peak_tension_time) << '\n';
    for (const Event& e : r.events)
        n << "event " << hex(e.time) << ' ' << event_kind_name(e.kind) << ' ' << e.description
          << ' ' << e.located << '\n';
    for (const Diagnostic& d : r.diagnostics)
        n << "diagnostic " << hex(d.time) << ' ' << d.code << ' ' << d.message << ' '
          << d.blocks_before << '\n';
    put_peak(n, "tension", s.tension);
    put_peak(n, "axial_load", s.axial_load);
    put_peak(n, "normal_load", s.normal_load);
    put_peak(n, "decel_axial_load", s.decel_axial_load);
    put_peak(n, "decel_normal_load", s.decel_normal_load);
    put_peak(n, "dynamic_pressure", s.dynamic_pressure);
    put_peak(n, "decel_dynamic_pressure", s.decel_dynamic_pressure);
    put_peak(n, "alpha", s.alpha);
    put_peak(n, "decel_alpha", s.decel_alpha);
    for (const BridleSlackInterval& i : s.bridle_slack)
        n << "bridle slack " << hex(i.start) << ' ' << hex(i.end) << ' ' << slack_leg_name(i.leg)
          << ' ' << i.open_at_end << '\n';
    for (const RiserSlackInterval& i : s.riser_slack)
        n << "riser slack " << hex(i.start) << ' ' << hex(i.end) << ' ' << i.open_at_end << '\n';
    n << "summary end " << hex(s.end_time) << ' ' << hex(s.end_altitude) << ' ' << hex(s.end_range)
      << " observed " << s.observed_states << " not converged " << s.not_converged_observed << ' '
      << s.not_converged_all_calls << '\n';
    o.listing = listing.str();
    o.csv = csv.str();
    o.numbers = n.str();
    return o;
}

// The first line where two outputs differ, for the failure message.
std::string first_difference(const std::string& a, const std::string& b) {
    std::istringstream ia(a), ib(b);
    std::string la, lb;
    for (int line = 1;; ++line) {
        const bool more_a = static_cast<bool>(std::getline(ia, la));
        const bool more_b = static_cast<bool>(std::getline(ib, lb));
        if (!more_a && !more_b) return "identical";
        if (!more_a || !more_b || la != lb)
            return "line " + std::to_string(line) + ":\n  serial:   " + (more_a ? la : "(end)") +
                   "\n  threaded: " + (more_b ? lb : "(end)");
    }
}

void expect_same(const Outcome& serial, const Outcome& threaded, const std::string& what) {
    EXPECT_TRUE(serial.listing == threaded.listing)
        << what << ": listing differs at " << first_difference(serial.listing, threaded.listing);
    EXPECT_TRUE(serial.csv == threaded.csv)
        << what << ": CSV differs at " << first_difference(serial.csv, threaded.csv);
    EXPECT_TRUE(serial.numbers == threaded.numbers)
        << what << ": results differ at " << first_difference(serial.numbers, threaded.numbers);
}

// Every example under each integrator: its own equations with RK4, then the
// manual equations (the file's switches re-applied, the lagged bridle off)
// with each adaptive integrator, which the 1973 call sequence does not allow.
std::vector<Job> example_jobs() {
    const std::filesystem::path examples =
        std::filesystem::path(PARALOAD_TEST_DATA) / ".." / "examples";
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(examples))
        if (entry.path().extension() == ".toml") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    files.push_back(examples / "sample.deck");

    std::vector<Job> jobs;
    for (const auto& file : files) {
        std::vector<CaseRun> runs;
        if (file.extension() == ".toml") {
            runs = read_case_file(file.string()).runs;
        } else {
            for (const Case& c : read_deck_file(file.string()).runs)
                runs.push_back({c, ModelOptions::listing_1973(), {}, {}});
        }
        int run_number = 0;
        for (const CaseRun& run : runs) {
            ++run_number;
            const std::string name =
                file.filename().string() + " run " + std::to_string(run_number);
            ModelOptions manual = ModelOptions::for_set(EquationSet::manual);
            for (const auto& [name_of_switch, value] : run.switches)
                set_switch(manual, name_of_switch, value);
            // The adaptive integrators need the pure call sequence.
            manual.lagged_bridle_iteration = false;
            auto own = std::make_shared<const Model>(build_model(run.input, run.options));
            auto pure = std::make_shared<const Model>(build_model(run.input, manual));
            struct Variant {
                std::shared_ptr<const Model> model;
                IntegrationMethod method;
            };
            for (const Variant& v :
                 {Variant{own, IntegrationMethod::rk4}, Variant{pure, IntegrationMethod::dopri5},
                  Variant{pure, IntegrationMethod::ros34pw2}}) {
                IntegratorSettings s = default_integrator(v.model->options);
                s.method = v.method;
                if (integrator_problem(s, v.model->options)) continue;
                jobs.push_back({name + " " + std::string(method_name(v.method)) + " (" +
                                    std::string(equation_set_name(v.model->options.equations)) +
                                    ")",
                                v.model, s});
            }
        }
    }
    return jobs;
}

class Concurrency : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        jobs_ = new std::vector<Job>(example_jobs());
        serial_ = new std::vector<Outcome>();
        for (const Job& job : *jobs_) serial_->push_back(run_job(job));
    }
    static void TearDownTestSuite() {
        delete jobs_;
        delete serial_;
    }
    static std::vector<Job>* jobs_;
    static std::vector<Outcome>* serial_;
};
std::vector<Job>* Concurrency::jobs_ = nullptr;
std::vector<Outcome>* Concurrency::serial_ = nullptr;

TEST_F(Concurrency, CoversEveryExampleUnderEveryIntegrator) {
    // Four example files, the RK4 run of each and both adaptive ones under
    // the manual equations: a missing example or integrator shows here.
    int rk4 = 0, dopri5 = 0, ros34pw2 = 0;
    for (const Job& job : *jobs_) {
        rk4 += job.integrator.method == IntegrationMethod::rk4;
        dopri5 += job.integrator.method == IntegrationMethod::dopri5;
        ros34pw2 += job.integrator.method == IntegrationMethod::ros34pw2;
    }
    EXPECT_GE(rk4, 4);
    EXPECT_EQ(dopri5, rk4);
    EXPECT_EQ(ros34pw2, rk4);
    // The serial runs printed something to compare.
    for (std::size_t i = 0; i < jobs_->size(); ++i)
        EXPECT_FALSE((*serial_)[i].csv.empty()) << (*jobs_)[i].name;
}

TEST_F(Concurrency, FourThreadsOnOneConstModelGiveTheSerialResults) {
    for (std::size_t i = 0; i < jobs_->size(); ++i) {
        const Job& job = (*jobs_)[i];
        std::vector<Outcome> outcomes(kThreads);
        std::vector<std::thread> threads;
        for (int t = 0; t < kThreads; ++t)
            threads.emplace_back([&, t] { outcomes[static_cast<std::size_t>(t)] = run_job(job); });
        for (std::thread& t : threads) t.join();
        for (int t = 0; t < kThreads; ++t)
            expect_same((*serial_)[i], outcomes[static_cast<std::size_t>(t)],
                        job.name + ", thread " + std::to_string(t));
    }
}

TEST_F(Concurrency, DifferentModelsAtOnceGiveTheSerialResults) {
    // Every job on a pool of threads: neighbours in the list, and so the runs
    // side by side, are different models and integrators.
    const std::size_t n = jobs_->size();
    std::vector<Outcome> outcomes(n);
    std::atomic<std::size_t> next{0};
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t)
        threads.emplace_back([&] {
            for (std::size_t i; (i = next.fetch_add(1)) < n;) outcomes[i] = run_job((*jobs_)[i]);
        });
    for (std::thread& t : threads) t.join();
    for (std::size_t i = 0; i < n; ++i) expect_same((*serial_)[i], outcomes[i], (*jobs_)[i].name);
}

}  // namespace
}  // namespace paraload
