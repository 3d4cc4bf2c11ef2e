// The opening's flags dispersed in a study (issue 15): the schema's flag
// rows described and set through the study's view of the schema, a flag
// the case cannot run with refused at the dispersion's line, and a study of
// examples/reefed_main.toml drawing a skipped stage and n's reference,
// stored as 0/1 columns, each drawn case rerun bit for bit.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "paraload/input/access.hpp"
#include "paraload/io/case/case_file.hpp"
#include "paraload/study/case_runner.hpp"
#include "paraload/study/schema_inputs.hpp"
#include "paraload/study/study_store.hpp"
#include "text_file.hpp"

namespace paraload {
namespace {

using paraload::test::read_text;

const std::string kExamples = std::string(PARALOAD_TEST_DATA) + "/../examples";

const std::string kSkipped = "decelerator.opening.stages[2].skipped";
const std::string kFillTo = "decelerator.opening.stages[1].fill_constant_to";

// reefed_main, ended at 20 s: past the first disreef (10 s), where the
// second stage starts or is skipped. The first stage overinflated to 1.2
// times its area, so that its n measured to the peak or to the steady area
// differ.
std::string example() {
    std::string text = read_text(kExamples + "/reefed_main.toml");
    for (const auto& [from, to] : {std::pair{"end_time = \"45 s\"", "end_time = \"20 s\""},
                                   std::pair{"overinflation = 1\n", "overinflation = 1.2\n"}}) {
        const auto at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        text.replace(at, std::strlen(from), to);
    }
    return text;
}

const char* const kFlagDispersions = R"(
[dispersions."decelerator.opening.stages[2].skipped"]
distribution = "bernoulli"
probability = 0.3

[dispersions."decelerator.opening.stages[1].fill_constant_to"]
distribution = "bernoulli"
probability = 0.5
)";

std::string refusal(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "(accepted)";
}

int run_paraload(const std::string& arguments) {
    const std::string command = std::string(PARALOAD_EXECUTABLE) + " " + arguments;
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool same_bits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0 || (std::isnan(a) && std::isnan(b));
}

TEST(OpeningFlagDispersion, TheSchemasFlagsAreDescribedAndSet) {
    Case c = parse_case_toml(example(), "reefed.toml").runs.at(0).input;
    study::SchemaInputs inputs(c);
    for (const std::string& path :
         {kSkipped, kFillTo, std::string("decelerator.opening.include_enclosed_air"),
          std::string("decelerator.opening.momentum_force")}) {
        const auto info = inputs.describe(path);
        ASSERT_TRUE(info) << path;
        EXPECT_TRUE(info->is_flag) << path;
        EXPECT_EQ(info->nominal, get_flag(c, path) ? 1 : 0) << path;
    }
    EXPECT_EQ(inputs.describe("decelerator.opening.include_enclosed_air")->nominal, 1);
    EXPECT_EQ(inputs.describe(kFillTo)->off_word, "steady");
    EXPECT_EQ(inputs.describe(kFillTo)->on_word, "peak");
    EXPECT_EQ(inputs.describe(kSkipped)->on_word, "true");

    inputs.set_flag(kSkipped, true);
    EXPECT_TRUE(c.decelerator.opening->stages.at(1).skipped);
    inputs.set_flag(kFillTo, true);
    EXPECT_EQ(std::get<std::string>(get_input(c, kFillTo)), "peak");
    // A flag is not a number, nor a number a flag.
    EXPECT_NE(refusal([&] { set_flag(c, "decelerator.mass", true); }).find("found a flag"),
              std::string::npos);
    EXPECT_NE(refusal([&] { set_input(c, kSkipped, 1.0); }).find("found a number"),
              std::string::npos);

    // What the case cannot run with, in the case's own words.
    EXPECT_EQ(inputs.why_refused(kSkipped, true), "");
    const std::string last = inputs.why_refused("decelerator.opening.stages[3].skipped", true);
    EXPECT_EQ(last, "expected the last stage (full open) not skipped, found skipped = true");
    EXPECT_EQ(inputs.why_refused("decelerator.opening.stages[3].skipped", false), "");
}

TEST(OpeningFlagDispersion, AFlagTheCaseCannotRunWithIsRefusedAtItsLine) {
    const std::string text = example();
    const int line = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 2;
    Case c = parse_case_toml(text, "case.toml").runs.at(0).input;
    study::SchemaInputs inputs(c);
    const std::string with = text +
                             "\n[dispersions.\"decelerator.opening.stages[3].skipped\"]\n"
                             "distribution = \"bernoulli\"\nprobability = 0.01\n";
    const std::string m = refusal([&] { study::read_dispersions(with, "case.toml", inputs); });
    EXPECT_NE(m.find("case.toml:line " + std::to_string(line + 2) +
                     ":field dispersions.decelerator.opening.stages[3].skipped.probability: "
                     "expected probability = 0 (the case cannot run with "
                     "decelerator.opening.stages[3].skipped = true: "),
              std::string::npos)
        << m;
    // A flag takes a bernoulli alone, reported at `distribution`.
    const std::string normal =
        text + "\n[dispersions.\"" + kFillTo + "\"]\ndistribution = \"normal\"\nsigma = 1\n";
    const std::string n = refusal([&] { study::read_dispersions(normal, "case.toml", inputs); });
    EXPECT_NE(n.find("case.toml:line " + std::to_string(line + 1) + ":field dispersions." +
                     kFillTo + ".distribution: expected \"bernoulli\" for a flag (" + kFillTo +
                     " is steady or peak"),
              std::string::npos)
        << n;
    // A stage's disreef list is no flag nor number.
    const std::string list = text +
                             "\n[dispersions.\"decelerator.opening.stages[1].disreef\"]\n"
                             "distribution = \"bernoulli\"\nprobability = 0.5\n";
    EXPECT_NE(
        refusal([&] { study::read_dispersions(list, "case.toml", inputs); }).find("which is none"),
        std::string::npos);
}

// A skipped second stage changes the run; its draw is the case's.
TEST(OpeningFlagDispersion, TheRunnerAppliesTheDrawnFlag) {
    const std::string text = example() + kFlagDispersions;
    const CaseFile file = parse_case_toml(text, "case.toml");
    Case c = file.runs.at(0).input;
    study::SchemaInputs inputs(c);
    const study::Dispersions d = study::read_dispersions(text, "case.toml", inputs);
    ASSERT_EQ(d.inputs.size(), 2u);
    const study::StudyCaseRunner runner(file.runs.at(0), d);
    const Case skipped = runner.dispersed_case(std::vector<double>{1, 0});
    EXPECT_TRUE(skipped.decelerator.opening->stages.at(1).skipped);
    EXPECT_FALSE(skipped.decelerator.opening->stages.at(0).fill_to_peak);
    const study::CaseOutcome with = runner(std::vector<double>{1, 0});
    const study::CaseOutcome without = runner(std::vector<double>{0, 0});
    ASSERT_EQ(with.status, study::CaseStatus::ok) << with.message;
    ASSERT_EQ(without.status, study::CaseStatus::ok) << without.message;
    EXPECT_NE(with.outputs.at(0), without.outputs.at(0));  // the peak tension
}

// paraload disperse → a 0/1 column per flag, each combination of flags
// giving one outcome; paraload rerun of a drawn case writes the flags back
// and runs to the study's outputs bit for bit; the same seed on two threads
// gives the same table.
TEST(OpeningFlagDispersion, AStudyDrawsFlagsAndRerunsThemBitForBit) {
    namespace fs = std::filesystem;
    const fs::path dir =
        fs::temp_directory_path() / ("paraload_flag_study_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string file = (dir / "reefed.toml").string();
    std::ofstream(file) << example() << kFlagDispersions;
    const std::string db = (dir / "s.db").string(), db2 = (dir / "s2.db").string();
    const int n = 24;
    const std::string common = " -n " + std::to_string(n) + " --seed 15 -q ";
    ASSERT_EQ(run_paraload("disperse " + file + common + "--threads 1 -o " + db), 0);
    ASSERT_EQ(run_paraload("disperse " + file + common + "--threads 2 -o " + db2), 0);
    const study::StudyInfo info = study::read_study_info(db);
    EXPECT_EQ(info.inputs, (std::vector<std::string>{kSkipped, kFillTo}));
    const auto cases = study::read_cases(db);
    const auto again = study::read_cases(db2);
    ASSERT_EQ(cases.size(), static_cast<std::size_t>(n));
    ASSERT_EQ(again.size(), cases.size());

    // One outcome per combination of the two flags, different outcomes for
    // different combinations.
    std::map<std::pair<double, double>, const study::CaseRow*> first;
    int skipped = 0, skipped_case = -1, unskipped_case = -1;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const study::CaseRow& k = cases[i];
        ASSERT_EQ(k.status, study::CaseStatus::ok) << k.message;
        ASSERT_EQ(k.inputs.size(), 2u);
        for (const double v : k.inputs) ASSERT_TRUE(v == 0 || v == 1) << v;
        ASSERT_EQ(k.inputs, again[i].inputs);
        for (std::size_t j = 0; j < k.outputs.size(); ++j)
            ASSERT_TRUE(same_bits(k.outputs[j], again[i].outputs[j]));
        skipped += k.inputs[0] == 1;
        if (k.inputs[0] == 1 && skipped_case < 0) skipped_case = static_cast<int>(i);
        if (k.inputs[0] == 0 && unskipped_case < 0) unskipped_case = static_cast<int>(i);
        const auto key = std::pair{k.inputs[0], k.inputs[1]};
        if (!first.count(key)) first[key] = &k;
        for (std::size_t j = 0; j < k.outputs.size(); ++j)
            EXPECT_TRUE(same_bits(k.outputs[j], first[key]->outputs[j]))
                << "case " << i << " output " << study::case_output_names().at(j);
    }
    ASSERT_GT(skipped, 0);
    ASSERT_LT(skipped, n);
    for (const auto& [a, ra] : first)
        for (const auto& [b, rb] : first)
            if (a != b) {
                EXPECT_NE(ra->outputs.at(0), rb->outputs.at(0));  // the peak tension
            }

    // Rerun a skipped and an unskipped case.
    for (const int index : {skipped_case, unskipped_case}) {
        const study::CaseRow& k = cases.at(static_cast<std::size_t>(index));
        const std::string rerun = (dir / ("case" + std::to_string(index) + ".toml")).string();
        ASSERT_EQ(run_paraload("rerun " + db + " --case " + std::to_string(index) + " -o " + rerun),
                  0);
        const std::string text = read_text(rerun);
        const bool skip = k.inputs[0] == 1, peak = k.inputs[1] == 1;
        EXPECT_NE(text.find("drawn for case " + std::to_string(index) + ": " +
                            (skip ? "true (1)" : "false (0)") + " from bernoulli(probability 0.3)"),
                  std::string::npos)
            << text;
        EXPECT_NE(
            text.find(std::string("fill_constant_to = ") + (peak ? "\"peak\"" : "\"steady\"")),
            std::string::npos)
            << text;
        const CaseRun back = parse_case_toml(text, rerun).runs.at(0);
        EXPECT_EQ(back.input.decelerator.opening->stages.at(1).skipped, skip);
        EXPECT_EQ(back.input.decelerator.opening->stages.at(0).fill_to_peak, peak);
        const study::CaseOutcome out = study::StudyCaseRunner(back, {})(std::vector<double>{});
        ASSERT_EQ(out.status, study::CaseStatus::ok) << out.message;
        ASSERT_EQ(out.outputs.size(), k.outputs.size());
        for (std::size_t j = 0; j < out.outputs.size(); ++j)
            EXPECT_TRUE(same_bits(out.outputs[j], k.outputs[j]))
                << study::case_output_names().at(j);
    }
    fs::remove_all(dir);
}

}  // namespace
}  // namespace paraload
