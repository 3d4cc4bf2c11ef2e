// paraload rerun end to end: the case file it writes for a case of a study,
// run by paraload run, gives the study's stored outputs for that case bit for
// bit (its --summary JSON against the database's row), for cases with
// factors on whole tables, relative and absolute draws, an angle, a choice
// and correlated inputs; a case that failed in the study fails again; what
// cannot be rerun is refused.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <bit>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "../unit/study_temp_dir.hpp"
#include "paraload/run/run_result.hpp"
#include "paraload/study/case_runner.hpp"
#include "paraload/study/study_store.hpp"

using namespace paraload;
using namespace paraload::study;
namespace fs = std::filesystem;

namespace {

const std::string examples = std::string(PARALOAD_TEST_DATA) + "/../examples/";

struct Outcome {
    int status;
    std::string err;
};

std::string slurp(const std::string& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

Outcome run_paraload(const StudyTempDir& dir, const std::string& arguments) {
    const std::string err = dir.file("stderr.txt");
    const std::string command =
        std::string(PARALOAD_EXECUTABLE) + " " + arguments + " >/dev/null 2>" + err;
    const int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(err)};
}

std::uint64_t bits(double v) {
    return std::bit_cast<std::uint64_t>(v);
}

// The study's output `name` as the summary JSON of one run gives it.
double summary_value(const nlohmann::json& run, const std::string& name) {
    if (name == "bridle_slack_intervals" || name == "riser_slack_intervals")
        return static_cast<double>(run.at(name).size());
    if (name == "end_reason") {
        for (int r = 0; r <= 3; ++r)
            if (run.at(name).get<std::string>() == end_reason_name(static_cast<EndReason>(r)))
                return r;
        ADD_FAILURE() << "unknown end reason " << run.at(name);
        return -1;
    }
    // The study's evaluations leave out the printed rows' (rerun prints).
    if (name == "rhs_evaluations")
        return run.at(name).get<double>() - run.at("print_evaluations").get<double>();
    const nlohmann::json& v = run.at(name);
    return v.is_null() ? std::nan("") : v.get<double>();
}

// Reruns case `index` of `study` and runs the file with its time history
// and listing: the summary's values equal the stored row's, bit for bit
// (NaN: both absent), though the study recorded the summary alone.
void expect_rerun_reproduces(const StudyTempDir& dir, const std::string& study,
                             std::uint64_t index) {
    SCOPED_TRACE("case " + std::to_string(index));
    const std::string toml = dir.file("case" + std::to_string(index) + ".toml");
    const std::string json = dir.file("case" + std::to_string(index) + ".json");
    Outcome o =
        run_paraload(dir, "rerun " + study + " --case " + std::to_string(index) + " -o " + toml);
    ASSERT_EQ(o.status, 0) << o.err;
    const StudyInfo info = read_study_info(study);
    const std::string text = slurp(toml);
    // Every drawn input is commented in place.
    std::size_t notes = 0;
    for (std::size_t at = 0; (at = text.find("# drawn for case " + std::to_string(index) + ":",
                                             at)) != std::string::npos;
         ++at)
        ++notes;
    EXPECT_EQ(notes, info.inputs.size()) << text;
    EXPECT_EQ(text.find("\n[dispersions"), std::string::npos);

    o = run_paraload(dir, "run " + toml + " -q --summary " + json + " --csv " +
                              dir.file("case.csv") + " --listing " + dir.file("case.lst"));
    ASSERT_EQ(o.status, 0) << o.err;
    const auto row = read_case(study, index);
    ASSERT_TRUE(row.has_value());
    ASSERT_EQ(row->status, CaseStatus::ok) << row->message;
    const nlohmann::json summary = nlohmann::json::parse(slurp(json));
    ASSERT_EQ(summary.at("runs").size(), 1u);
    const nlohmann::json& run = summary.at("runs").at(0);
    ASSERT_EQ(info.outputs.size(), row->outputs.size());
    for (std::size_t k = 0; k < info.outputs.size(); ++k) {
        const double stored = row->outputs[k], rerun = summary_value(run, info.outputs[k]);
        if (std::isnan(stored))
            EXPECT_TRUE(std::isnan(rerun)) << info.outputs[k];
        else
            EXPECT_EQ(bits(stored), bits(rerun))
                << info.outputs[k] << ": stored " << stored << ", rerun " << rerun;
    }
}

// The sample dispersion study with more kinds of draw: the forebody's
// pitch (an angle, absolute), a choice of factor on its axial-force table,
// correlated with the decelerator's mass.
const char* const more_dispersions = R"(
[dispersions."initial.pitch"]
distribution = "normal"
sigma = "1 deg"

[dispersions."forebody.aero.axial"]
apply = "factor"
distribution = "choice"
values = [0.95, 1.0, 1.05]
weights = [1, 2, 1]

[dispersions.correlation]
inputs = ["forebody.aero.axial", "decelerator.mass"]
matrix = [[1, 0.5], [0.5, 1]]
)";

}  // namespace

TEST(StudyRerun, TheSampleStudysCasesAreReproducedBitForBit) {
    StudyTempDir dir("paraload_study_rerun");
    const std::string study = dir.file("study.db");
    // Factors on the inflation area and time and on the spring-constant
    // table in every case, relative masses and damping, an absolute altitude.
    ASSERT_EQ(
        run_paraload(dir, "disperse " + examples + "sample_dispersion.toml -n 12 -q -o " + study)
            .status,
        0);
    for (const std::uint64_t index : {0u, 5u, 11u}) expect_rerun_reproduces(dir, study, index);
    // The speed's draw moved the decelerator's speed too, noted in place.
    EXPECT_NE(slurp(dir.file("case5.toml")).find("# moved with initial.speed for case 5: "),
              std::string::npos);
}

TEST(StudyRerun, AnglesChoicesAndCorrelatedDrawsAreReproducedBitForBit) {
    StudyTempDir dir("paraload_study_rerun");
    const std::string file = dir.file("more.toml");
    { std::ofstream(file) << slurp(examples + "sample_dispersion.toml") << more_dispersions; }
    const std::string study = dir.file("study.db");
    ASSERT_EQ(run_paraload(dir, "disperse " + file + " -n 8 --sampling mc -q -o " + study).status,
              0);
    const auto rows = read_cases(study);
    ASSERT_EQ(rows.size(), 8u);
    for (const std::uint64_t index : {1u, 6u}) expect_rerun_reproduces(dir, study, index);
}

// Inflation by stages: a reefing cutter's time (a disreef trigger's value,
// written back in its stage's disreef) and a stage's fill constant.
TEST(StudyRerun, ACutterTimeAndAFillConstantAreReproducedBitForBit) {
    StudyTempDir dir("paraload_study_rerun");
    const std::string file = dir.file("reefed.toml");
    {
        std::ofstream(file) << slurp(examples + "reefed_main.toml") << R"(
[dispersions."decelerator.opening.stages[1].disreef.time_from_line_stretch"]
distribution = "normal"
sigma = "0.5 s"
[dispersions."decelerator.opening.stages[2].fill_constant"]
apply = "relative"
distribution = "uniform"
lower = "-10 %"
upper = "10 %"
)";
    }
    const std::string study = dir.file("study.db");
    ASSERT_EQ(run_paraload(dir, "disperse " + file + " -n 6 -q -o " + study).status, 0);
    for (const std::uint64_t index : {2u, 5u}) expect_rerun_reproduces(dir, study, index);
    EXPECT_NE(
        slurp(dir.file("case2.toml"))
            .find("# drawn for case 2: ", slurp(dir.file("case2.toml")).find("[[decelerator")),
        std::string::npos);
}

TEST(StudyRerun, ARerunOfAShardsCaseMatchesTheWholeStudys) {
    StudyTempDir dir("paraload_study_rerun");
    const std::string shard = dir.file("shard.db");
    ASSERT_EQ(run_paraload(dir, "disperse " + examples +
                                    "sample_dispersion.toml -n 12 --shard 2/2 -q "
                                    "-o " +
                                    shard)
                  .status,
              0);
    expect_rerun_reproduces(dir, shard, 7);
    // A case in the other shard: no row here, and the message says where.
    const Outcome o =
        run_paraload(dir, "rerun " + shard + " --case 2 -o " + dir.file("other.toml"));
    EXPECT_EQ(o.status, 1);
    EXPECT_NE(o.err.find("another shard"), std::string::npos) << o.err;
    EXPECT_FALSE(fs::exists(dir.file("other.toml")));
}

TEST(StudyRerun, AFailedCaseFailsAgainOrIsRefusedWhenItsDrawsCannotBeWritten) {
    StudyTempDir dir("paraload_study_rerun");
    // The rate the reaction control switches on at, drawn about the rate it
    // switches off at (8 deg/s): a case below it is refused by the case's
    // validation (THEDU >= THEDL), after its draws were set.
    const std::string file = dir.file("failing.toml");
    {
        std::ofstream(file) << slurp(examples + "sample_dispersion.toml") << R"(
[dispersions."reaction_control.rate_on"]
distribution = "uniform"
lower = "7 deg/s"
upper = "10 deg/s"

[dispersions."decelerator.reference_length"]
distribution = "normal"
sigma = "100 ft"
)";
    }
    const std::string study = dir.file("study.db");
    ASSERT_EQ(run_paraload(dir, "disperse " + file + " -n 40 -q -o " + study).status, 0);
    int validated = 0, refused = 0;
    for (const CaseRow& row : read_cases(study)) {
        if (row.status != CaseStatus::failed) continue;
        const std::string toml = dir.file("failed.toml");
        fs::remove(toml);
        const Outcome o = run_paraload(
            dir, "rerun " + study + " --case " + std::to_string(row.case_index) + " -o " + toml);
        if (o.status == 0) {
            // Written, and paraload run refuses it as the study did.
            EXPECT_NE(o.err.find("recorded the case as failed"), std::string::npos) << o.err;
            const Outcome run = run_paraload(dir, "run " + toml + " -q");
            EXPECT_EQ(run.status, 1) << run.err;
            if (row.message.find("THEDU") != std::string::npos) {
                EXPECT_NE(run.err.find("THEDU"), std::string::npos) << run.err;
            }
            ++validated;
        } else {
            // A draw the schema refuses (a negative length): no case file.
            EXPECT_EQ(o.status, 1) << o.err;
            EXPECT_NE(o.err.find("its draws are refused"), std::string::npos) << o.err;
            EXPECT_FALSE(fs::exists(toml));
            ++refused;
        }
    }
    EXPECT_GT(validated, 0);
    EXPECT_GT(refused, 0);
}

TEST(StudyRerun, WhatCannotBeRerunIsRefused) {
    StudyTempDir dir("paraload_study_rerun");
    const std::string study = dir.file("study.db");
    ASSERT_EQ(
        run_paraload(dir, "disperse " + examples + "sample_dispersion.toml -n 4 -q -o " + study)
            .status,
        0);
    const std::string out = dir.file("case.toml");
    Outcome o = run_paraload(dir, "rerun " + study + " --case 4 -o " + out);
    EXPECT_EQ(o.status, 2);
    EXPECT_NE(o.err.find("0 to 3, found 4"), std::string::npos) << o.err;
    for (const char* bad : {"-1", "x", "1.5"}) {
        o = run_paraload(dir, "rerun " + study + " --case " + bad + " -o " + out);
        EXPECT_EQ(o.status, 2) << bad << ": " << o.err;
    }
    o = run_paraload(dir, "rerun " + study + " --case 1 -o " + study);
    EXPECT_EQ(o.status, 2);
    EXPECT_NE(o.err.find("refusing to overwrite"), std::string::npos) << o.err;
    EXPECT_EQ(read_cases(study).size(), 4u);
    o = run_paraload(dir, "rerun " + dir.file("missing.db") + " --case 1 -o " + out);
    EXPECT_EQ(o.status, 1);
    const std::string text = dir.file("text.db");
    { std::ofstream(text) << "not a database\n"; }
    o = run_paraload(dir, "rerun " + text + " --case 1 -o " + out);
    EXPECT_EQ(o.status, 1);
    EXPECT_NE(o.err.find(text), std::string::npos) << o.err;
    EXPECT_FALSE(fs::exists(out));
    // To standard output: the same text as to a file.
    const std::string file = dir.file("file.toml");
    ASSERT_EQ(run_paraload(dir, "rerun " + study + " --case 1 -o " + file).status, 0);
    const std::string command = std::string(PARALOAD_EXECUTABLE) + " rerun " + study +
                                " --case 1 -o - > " + out + " 2>/dev/null";
    ASSERT_EQ(std::system(command.c_str()), 0);
    EXPECT_EQ(slurp(out), slurp(file));
}
