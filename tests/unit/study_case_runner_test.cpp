#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <variant>

#include "paraload/input/access.hpp"
#include "paraload/io/case/case_file.hpp"
#include "paraload/study/case_runner.hpp"
#include "paraload/study/schema_inputs.hpp"

using namespace paraload;
using namespace paraload::study;

namespace {

std::string sample_text() {
    std::ifstream in(std::string(PARALOAD_TEST_DATA) + "/../examples/sample_manual.toml");
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

const char* const dispersions = R"(
[dispersions."initial.speed"]
distribution = "normal"
sigma = "5 ft/s"

[dispersions."decelerator.mass"]
distribution = "uniform"
apply = "relative"
lower = "-3 %"
upper = "3 %"

[dispersions."decelerator.inflation.area"]
apply = "factor"
distribution = "uniform"
lower = 0.97
upper = 1.03
)";

double real(const Case& c, const char* path) {
    return std::get<double>(get_input(c, path));
}

}  // namespace

TEST(StudyCaseRunner, ADispersionsTableOverSchemaPathsAppliesToTheSampleCase) {
    const std::string text = sample_text() + dispersions;
    CaseFile file = parse_case_toml(text, "case.toml");  // the table is let through
    Case c = file.runs.at(0).input;
    SchemaInputs inputs(c);
    const Dispersions d = read_dispersions(text, "case.toml", inputs);
    ASSERT_EQ(d.inputs.size(), 3u);
    EXPECT_DOUBLE_EQ(d.inputs[0].nominal, real(c, "initial.speed"));
    const double mass = real(c, "decelerator.mass");
    const auto area = std::get<std::vector<double>>(get_input(c, "decelerator.inflation.area"));

    const std::vector<double> values = {190.0, mass * 1.02, 1.01};
    apply_values(d, values, inputs);
    EXPECT_EQ(real(c, "initial.speed"), 190.0);
    EXPECT_EQ(real(c, "decelerator.mass"), mass * 1.02);
    const auto scaled = std::get<std::vector<double>>(get_input(c, "decelerator.inflation.area"));
    ASSERT_EQ(scaled.size(), area.size());
    for (std::size_t k = 0; k < area.size(); ++k) EXPECT_DOUBLE_EQ(scaled[k], area[k] * 1.01);
}

TEST(StudyCaseRunner, AnUnknownPathIsRefusedWithItsLine) {
    const std::string text = sample_text();
    const int line = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 2;
    const std::string bad = text +
                            "\n[dispersions.\"decelerator.mas\"]\ndistribution = "
                            "\"normal\"\nsigma = \"1 kg\"\n";
    Case c = parse_case_toml(text, "case.toml").runs.at(0).input;
    SchemaInputs inputs(c);
    try {
        read_dispersions(bad, "case.toml", inputs);
        FAIL() << "an unknown path was accepted";
    } catch (const std::exception& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("line " + std::to_string(line)), std::string::npos) << what;
        EXPECT_NE(what.find("decelerator.mas"), std::string::npos) << what;
    }
}

TEST(StudyCaseRunner, ACaseRunsWithItsDrawsAndAnImplausibleDrawFails) {
    const std::string text = sample_text() + dispersions;
    CaseFile file = parse_case_toml(text, "case.toml");
    Case c = file.runs.at(0).input;
    SchemaInputs inputs(c);
    const Dispersions d = read_dispersions(text, "case.toml", inputs);
    const StudyCaseRunner runner(file.runs.at(0), d);
    const double mass = real(c, "decelerator.mass");

    const CaseOutcome nominal = runner(std::vector<double>{real(c, "initial.speed"), mass, 1.0});
    ASSERT_EQ(nominal.status, CaseStatus::ok) << nominal.message;
    ASSERT_EQ(nominal.outputs.size(), case_output_names().size());
    EXPECT_GT(nominal.outputs[0], 0);  // peak tension
    const CaseOutcome faster =
        runner(std::vector<double>{real(c, "initial.speed") * 1.05, mass, 1.0});
    ASSERT_EQ(faster.status, CaseStatus::ok) << faster.message;
    EXPECT_NE(faster.outputs[0], nominal.outputs[0]);

    const CaseOutcome negative = runner(std::vector<double>{real(c, "initial.speed"), -mass, 1.0});
    EXPECT_EQ(negative.status, CaseStatus::failed);
    EXPECT_NE(negative.message.find("decelerator.mass"), std::string::npos) << negative.message;
}
