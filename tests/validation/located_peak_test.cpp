// What an adaptive run reports as its peak riser tension, its last CSV row
// and its end, on the manual's sample (examples/sample_manual.toml, dopri5
// at the default tolerance): the summary's peak is the run's located one,
// never below a step, event or printed row, within 1e-5 of the converged
// value; the summary, the JSON and the plot agree; the CSV does not repeat
// its last row; the end at T = TTT is not called T > TTT.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "paraload/dynamics/model.hpp"
#include "paraload/integrate/integrator_settings.hpp"
#include "paraload/io/case/case_file.hpp"
#include "paraload/io/output/csv_writer.hpp"
#include "paraload/io/output/plots.hpp"
#include "paraload/io/output/summary_json.hpp"
#include "paraload/run/run_control.hpp"
#include "paraload/run/run_summary.hpp"

namespace paraload {
namespace {

const std::string kSample = std::string(PARALOAD_TEST_DATA) + "/../examples/sample_manual.toml";

struct Outcome {
    RunResult result;
    RunSummary summary;
    double largest_observed = 0;
};

Outcome run_sample(const Model& m, const IntegratorSettings& s) {
    Outcome o;
    SummaryRecorder recorder(m);
    StepObserver seen{[&](double t, const State& x, const Evaluation& e) {
        recorder.on_step(t, x, e);
        o.largest_observed = std::max(o.largest_observed, e.tether.tension);
    }};
    o.result = run_case(m, 1, s, &seen);
    o.summary = recorder.finish(o.result, 0.);
    return o;
}

class LocatedPeak : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        const CaseFile f = read_case_file(kSample);
        model_ = new Model(build_model(f.runs.front().input, f.runs.front().options));
        sample_ = new Outcome(run_sample(*model_, IntegratorSettings::dopri5(1e-6, 1e-6)));
        converged_ = new Outcome(run_sample(*model_, IntegratorSettings::dopri5(1e-11, 1e-11)));
    }
    static void TearDownTestSuite() {
        delete converged_;
        delete sample_;
        delete model_;
    }
    static Model* model_;
    static Outcome* sample_;
    static Outcome* converged_;
};
Model* LocatedPeak::model_ = nullptr;
Outcome* LocatedPeak::sample_ = nullptr;
Outcome* LocatedPeak::converged_ = nullptr;

TEST_F(LocatedPeak, NeverBelowAStepOrARow) {
    const Peak& p = sample_->summary.tension;
    ASSERT_TRUE(p.observed);
    EXPECT_GE(p.magnitude, sample_->largest_observed);
    for (const PrintRecord& b : sample_->result.blocks) EXPECT_GE(p.magnitude, b.riser_tension);
}

TEST_F(LocatedPeak, WithinTheToleranceOfTheConvergedPeak) {
    const Peak& p = sample_->summary.tension;
    const Peak& c = converged_->summary.tension;
    EXPECT_NEAR(p.magnitude / c.magnitude, 1., 1e-5);
    EXPECT_NEAR(p.time, c.time, 2e-3);
}

TEST_F(LocatedPeak, SummaryJsonAndPlotAgree) {
    const Peak& p = sample_->summary.tension;
    std::ostringstream json;
    write_summary_json(json, {sample_->summary}, {"sample", "manual", {}});
    const auto j = nlohmann::json::parse(json.str());
    EXPECT_EQ(j.at("runs").at(0).at("peak_tension_N").get<double>(), p.magnitude);
    EXPECT_EQ(j.at("runs").at(0).at("peak_tension_time_s").get<double>(), p.time);
    const PlotData d = plot_data(sample_->result, model_->input);
    ASSERT_TRUE(d.peak_tension.has_value());
    EXPECT_EQ(*d.peak_tension, p.magnitude);
    EXPECT_EQ(*d.peak_tension_time, p.time);
}

TEST_F(LocatedPeak, LastCsvRowOnce) {
    std::ostringstream csv;
    write_csv_rows(csv, sample_->result);
    std::istringstream in(csv.str());
    std::string line, previous;
    long rows = 0;
    while (std::getline(in, line)) {
        EXPECT_NE(line, previous) << "row " << rows << " repeated";
        previous = line;
        ++rows;
    }
    // 0 to 14 s every 0.05 s, the end at T = TTT = 14 s on the schedule.
    EXPECT_EQ(rows, 281);
}

TEST_F(LocatedPeak, EndAtTttIsNotPastIt) {
    std::ostringstream text;
    print_summary(text, sample_->summary);
    EXPECT_NE(text.str().find("ended by time (T = TTT) at T = 14.000 s"), std::string::npos)
        << text.str();
    // A fixed step ends on the first step past TTT.
    const Outcome rk4 = run_sample(*model_, IntegratorSettings::rk4());
    std::ostringstream fixed;
    print_summary(fixed, rk4.summary);
    EXPECT_NE(fixed.str().find("ended by time (T > TTT)"), std::string::npos) << fixed.str();
}

}  // namespace
}  // namespace paraload
