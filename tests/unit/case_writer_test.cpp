// write_case_toml(): one run written as a case file reads back to the same
// inputs (every schema path, bit for bit), equation set, switches and
// [integration] table; what the run does not set stays unset.
#include <gtest/gtest.h>

#include <string>

#include "paraload/input/access.hpp"
#include "paraload/input/schema.hpp"
#include "paraload/io/case/case_file.hpp"
#include "paraload/io/case/case_writer.hpp"

namespace paraload {
namespace {

const std::string kExamples = std::string(PARALOAD_TEST_DATA) + "/../examples";

CaseRun read_back(const CaseRun& run) {
    const CaseFile f =
        parse_case_toml(write_case_toml(run, case_toml_header("a test")), "written.toml");
    EXPECT_EQ(f.runs.size(), 1u);
    return f.runs.at(0);
}

// Every input, every entry of the opening's tables the cases have.
void expect_same_inputs(const Case& a, const Case& b) {
    for (const InputRow& row : input_schema()) {
        const std::size_t n = row.table ? row.table->count(a) : 1;
        EXPECT_EQ(row.table ? row.table->count(b) : 1, n) << row.path;
        for (std::size_t i = 0; i < n; ++i)
            EXPECT_EQ(get_input(a, entry_path(row, i)), get_input(b, entry_path(row, i)))
                << entry_path(row, i);
    }
}

TEST(WriteCaseToml, ManualRunWithSwitchesAndIntegrationReadsBack) {
    CaseRun run = read_case_file(kExamples + "/sample_manual.toml").runs.at(0);
    ASSERT_EQ(run.options.equations, EquationSet::manual);
    set_input(run.input, "decelerator.mass", "2500 kg");
    set_input(run.input, "initial.pitch", "-61.5 deg");
    ASSERT_FALSE(set_switch(run.options, "elastic-suspension", true));
    run.switches = {{"elastic-suspension", true}};
    run.integration.method = IntegrationMethod::dopri5;
    run.integration.rtol = 1e-7;
    run.integration.atol = 3e-9;
    run.integration.max_step = 0.05;
    run.integration.rk4_stability = IntegratorSettings::Rk4Stability::warn;
    run.integration.max_evaluations = 123456;

    const CaseRun back = read_back(run);
    expect_same_inputs(run.input, back.input);
    EXPECT_EQ(back.options.equations, EquationSet::manual);
    for (const SwitchInfo& sw : model_switches())
        EXPECT_EQ(back.options.*(sw.member), run.options.*(sw.member)) << sw.name;
    EXPECT_EQ(back.switches, run.switches);
    EXPECT_EQ(back.integration.method, IntegrationMethod::dopri5);
    EXPECT_EQ(back.integration.rtol, 1e-7);
    EXPECT_EQ(back.integration.atol, 3e-9);
    EXPECT_EQ(back.integration.max_step, 0.05);
    EXPECT_EQ(back.integration.rk4_stability, IntegratorSettings::Rk4Stability::warn);
    EXPECT_EQ(back.integration.max_evaluations, 123456);
}

TEST(WriteCaseToml, RunThatSetsNothingWritesNoIntegrationAndNoSwitch) {
    const CaseRun run = read_case_file(kExamples + "/sample.toml").runs.at(0);
    ASSERT_EQ(run.options.equations, EquationSet::listing_1973);
    const std::string text = write_case_toml(run, case_toml_header("sample.toml"));
    EXPECT_EQ(text.find("[integration]"), std::string::npos);
    EXPECT_NE(text.find("equations = \"1973\""), std::string::npos);
    const CaseRun back = read_back(run);
    expect_same_inputs(run.input, back.input);
    EXPECT_EQ(back.options.equations, EquationSet::listing_1973);
    EXPECT_TRUE(back.switches.empty());
    EXPECT_FALSE(back.integration.method || back.integration.rtol || back.integration.max_step);
}

}  // namespace
}  // namespace paraload
