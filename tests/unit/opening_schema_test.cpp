// The opening's inputs as rows of the input schema (input/schema.hpp): each
// key of [decelerator.opening] and of its stages is a row, found by its entry
// path (`decelerator.opening.stages[2].fill_constant`, stages from 1), read
// and set by name with units, written back by the case writer (the written
// file runs bit for bit as the example) and dispersed in a study.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <variant>

#include <unistd.h>

#include "paraload/dynamics/model.hpp"
#include "paraload/input/access.hpp"
#include "paraload/input/schema.hpp"
#include "paraload/input/validation.hpp"
#include "paraload/io/case/case_file.hpp"
#include "paraload/io/case/case_writer.hpp"
#include "paraload/run/run_control.hpp"
#include "paraload/run/run_summary.hpp"
#include "paraload/study/case_runner.hpp"
#include "paraload/study/schema_inputs.hpp"
#include "paraload/study/study_store.hpp"
#include "text_file.hpp"

namespace paraload {
namespace {

using paraload::test::read_text;

const std::string kExamples = std::string(PARALOAD_TEST_DATA) + "/../examples";

std::string example() {
    return read_text(kExamples + "/reefed_main.toml");
}

CaseRun example_run() {
    return parse_case_toml(example(), "reefed_main.toml").runs.at(0);
}

double real(const Case& c, const std::string& path) {
    return std::get<double>(get_input(c, path));
}

std::string refusal(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "(accepted)";
}

TEST(OpeningSchema, EveryKeyOfTheOpeningIsARowFoundByItsEntry) {
    for (const char* key :
         {"nominal_diameter", "initial_drag_area", "pitch_inertia", "projected_diameter_ratio",
          "depth_ratio", "apparent_mass_coefficient", "include_enclosed_air"}) {
        const InputRow* r = find_input(std::string("decelerator.opening.") + key);
        ASSERT_NE(r, nullptr) << key;
        EXPECT_EQ(r->table, &opening_table());
    }
    for (const char* key :
         {"drag_area", "fill_constant", "fill_constant_to", "velocity_exponent", "growth_exponent",
          "overinflation", "deflation_time", "skipped", "disreef"}) {
        const ResolvedInput r = resolve_input(std::string("decelerator.opening.stages[12].") + key);
        ASSERT_NE(r.row, nullptr) << key;
        EXPECT_TRUE(r.error.empty()) << r.error;
        EXPECT_EQ(r.row->table, &opening_stage_table());
        EXPECT_EQ(r.row->path, std::string("decelerator.opening.stages[k].") + key);
        EXPECT_EQ(r.index, 11u);
        EXPECT_EQ(entry_path(*r.row, r.index),
                  std::string("decelerator.opening.stages[12].") + key);
    }
    // The placeholder and a stage 0 name no entry; an unknown key no row.
    EXPECT_FALSE(resolve_input("decelerator.opening.stages[k].drag_area").error.empty());
    EXPECT_FALSE(resolve_input("decelerator.opening.stages[0].drag_area").error.empty());
    EXPECT_FALSE(resolve_input("decelerator.opening.stages[x].drag_area").error.empty());
    EXPECT_EQ(find_input("decelerator.opening.stages[1].drag_areas"), nullptr);
    EXPECT_EQ(find_input("decelerator.mass[1]"), nullptr);
    // Not in a deck: none of them has a card.
    for (const InputRow* r : deck_order()) EXPECT_EQ(r->table, nullptr) << r->path;
}

TEST(OpeningSchema, InputsAreReadAndSetByPathWithUnits) {
    Case c = example_run().input;
    EXPECT_EQ(real(c, "decelerator.opening.stages[2].fill_constant"), 22.49);
    EXPECT_EQ(real(c, "decelerator.opening.nominal_diameter"), 151 * 0.3048);
    EXPECT_EQ(std::get<std::string>(get_input(c, "decelerator.opening.stages[2].fill_constant_to")),
              "steady");
    EXPECT_EQ(std::get<std::string>(get_input(c, "decelerator.opening.include_enclosed_air")),
              "true");
    EXPECT_EQ(std::get<std::string>(get_input(c, "decelerator.opening.stages[1].disreef")),
              "{ time_from_line_stretch = 10 }");

    set_input(c, "decelerator.opening.stages[1].drag_area", "2100 ft^2");
    EXPECT_EQ(c.decelerator.opening->stages[0].drag_area, 2100 * 0.09290304);
    set_input(c, "decelerator.opening.stages[3].fill_constant", 13.0);
    EXPECT_EQ(c.decelerator.opening->stages[2].fill_constant, 13.0);
    scale_input(c, "decelerator.opening.stages[3].fill_constant", 0.5);
    EXPECT_EQ(c.decelerator.opening->stages[2].fill_constant, 6.5);
    set_input(c, "decelerator.opening.stages[2].fill_constant_to", "peak");
    EXPECT_TRUE(c.decelerator.opening->stages[1].fill_to_peak);
    set_input(c, "decelerator.opening.include_enclosed_air", "false");
    EXPECT_FALSE(c.decelerator.opening->include_enclosed_air);
    EXPECT_NO_THROW(build_model(c, ModelOptions::for_set(EquationSet::manual)));

    // Refusals name the entry and leave the case as it was.
    const Case before = c;
    std::string m =
        refusal([&] { set_input(c, "decelerator.opening.stages[1].overinflation", 0.5); });
    EXPECT_NE(m.find("decelerator.opening.stages[1].overinflation"), std::string::npos) << m;
    EXPECT_NE(m.find("[1, 5]"), std::string::npos) << m;
    EXPECT_EQ(c.decelerator.opening->stages[0].overinflation,
              before.decelerator.opening->stages[0].overinflation);
    m = refusal([&] { set_input(c, "decelerator.opening.stages[4].drag_area", 1.0); });
    EXPECT_NE(m.find("from 1 to 3"), std::string::npos) << m;
    m = refusal([&] { set_input(c, "decelerator.opening.stages[0].drag_area", 1.0); });
    EXPECT_NE(m.find("from 1"), std::string::npos) << m;
    m = refusal([&] { set_input(c, "decelerator.opening.stages[1].fill_constant_to", "top"); });
    EXPECT_NE(m.find("expected \"steady\" or \"peak\""), std::string::npos) << m;
    m = refusal([&] { set_input(c, "decelerator.opening.stages[1].disreef", "10 s"); });
    EXPECT_NE(m.find("decelerator.opening.stages[1].disreef"), std::string::npos) << m;
    m = refusal([&] { set_input(c, "decelerator.opening.nominal_diameter", "3 s"); });
    EXPECT_NE(m.find("expected a length"), std::string::npos) << m;

    // A case without the opening has none of its inputs.
    Case plain =
        parse_case_toml(read_text(kExamples + "/sample_manual.toml"), "s.toml").runs[0].input;
    m = refusal([&] { get_input(plain, "decelerator.opening.nominal_diameter"); });
    EXPECT_NE(m.find("expected a case with a [decelerator.opening] table"), std::string::npos) << m;
    m = refusal([&] { set_input(plain, "decelerator.opening.stages[1].drag_area", 1.0); });
    EXPECT_NE(m.find("expected a case with a [decelerator.opening] table"), std::string::npos) << m;
}

TEST(OpeningSchema, ValidationChecksTheRowsOfEveryStage) {
    Case c = example_run().input;
    EXPECT_TRUE(validate_case(c).empty());
    c.decelerator.opening->stages[1].growth_exponent = 25;
    const auto problems = validate_case(c);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].field, "decelerator.opening.stages[2].growth_exponent");
    EXPECT_NE(problems[0].message.find("at most 20"), std::string::npos) << problems[0].message;
}

// Every input of the schema that the two cases have, equal.
void expect_same_inputs(const Case& a, const Case& b) {
    for (const InputRow& r : input_schema()) {
        const std::size_t n = r.table ? r.table->count(a) : 1;
        ASSERT_EQ(r.table ? r.table->count(b) : 1, n) << r.path;
        for (std::size_t i = 0; i < n; ++i) {
            const std::string path = entry_path(r, i);
            // An input the case does not have (a deployment's at line stretch).
            EXPECT_EQ(input_absent(a, r, i), input_absent(b, r, i)) << path;
            if (!input_absent(a, r, i).empty()) continue;
            EXPECT_TRUE(get_input(a, path) == get_input(b, path)) << path;
        }
    }
}

TEST(OpeningSchema, TheWriterRoundTripsTheExampleAndItsRunBitForBit) {
    const CaseRun run = example_run();
    const std::string text = write_case_toml(run);
    EXPECT_NE(text.find("\n[decelerator.opening]\n"), std::string::npos);
    std::size_t stages = 0;
    for (auto at = text.find("[[decelerator.opening.stages]]"); at != std::string::npos;
         at = text.find("[[decelerator.opening.stages]]", at + 1))
        ++stages;
    EXPECT_EQ(stages, 3u);
    // The reader's stand-in table is not written: none was given.
    EXPECT_EQ(text.find("[decelerator.inflation]"), std::string::npos) << text;

    CaseFile again;
    ASSERT_NO_THROW(again = parse_case_toml(text, "written.toml")) << text;
    const CaseRun& back = again.runs.at(0);
    expect_same_inputs(run.input, back.input);
    EXPECT_EQ(back.input.decelerator.inflation.time, run.input.decelerator.inflation.time);
    EXPECT_EQ(back.input.decelerator.inflation.pitch_inertia,
              run.input.decelerator.inflation.pitch_inertia);
    EXPECT_EQ(write_case_toml(back), text);

    // Both runs' summaries, bit for bit.
    const study::CaseOutcome a = study::StudyCaseRunner(run, {})(std::vector<double>{});
    const study::CaseOutcome b = study::StudyCaseRunner(back, {})(std::vector<double>{});
    ASSERT_EQ(a.status, study::CaseStatus::ok) << a.message;
    ASSERT_EQ(b.status, study::CaseStatus::ok) << b.message;
    ASSERT_EQ(a.outputs.size(), b.outputs.size());
    ASSERT_FALSE(a.outputs.empty());
    EXPECT_EQ(std::memcmp(a.outputs.data(), b.outputs.data(), a.outputs.size() * sizeof(double)),
              0);
}

TEST(OpeningSchema, EveryFormOfAStageRoundTrips) {
    // Triggers of each kind, a skipped stage, n to the peak, defaults changed.
    std::string text = example();
    const auto replace = [&](const std::string& from, const std::string& to) {
        const auto at = text.find(from);
        ASSERT_NE(at, std::string::npos) << from;
        text.replace(at, from.size(), to);
    };
    replace("disreef = { time_from_line_stretch = \"10 s\" }",
            "disreef = [{ altitude_below = \"15000 ft\" }, { load_above = \"450000 lbf\" }, "
            "{ dynamic_pressure_below = \"100 lbf/ft^2\" }, { time = 12 }]\n"
            "fill_constant_to = \"peak\"\nvelocity_exponent = 0.5\ndeflation_time = \"0.3 s\"");
    replace("overinflation = 1\n\n[decelerator.aero]", "overinflation = 1.4\n\n[decelerator.aero]");
    replace("include_enclosed_air = true", "include_enclosed_air = false");
    const CaseRun run = parse_case_toml(text, "forms.toml").runs.at(0);
    const std::string written = write_case_toml(run);
    const CaseRun back = parse_case_toml(written, "written.toml").runs.at(0);
    expect_same_inputs(run.input, back.input);
    const auto& a = run.input.decelerator.opening->stages[0].disreef;
    const auto& b = back.input.decelerator.opening->stages[0].disreef;
    ASSERT_EQ(a.size(), 4u);
    ASSERT_EQ(b.size(), 4u);
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].quantity, b[i].quantity);
        EXPECT_EQ(a[i].falls_below, b[i].falls_below);
        EXPECT_EQ(a[i].value, b[i].value);
    }
}

const char* const kStageDispersion = R"(
[dispersions."decelerator.opening.stages[1].fill_constant"]
distribution = "uniform"
lower = 20
upper = 28
)";

TEST(OpeningSchema, AStageInputIsDispersed) {
    const std::string text = example() + kStageDispersion;
    const CaseFile file = parse_case_toml(text, "case.toml");
    Case c = file.runs.at(0).input;
    study::SchemaInputs inputs(c);
    const study::Dispersions d = study::read_dispersions(text, "case.toml", inputs);
    ASSERT_EQ(d.inputs.size(), 1u);
    EXPECT_EQ(d.inputs[0].path, "decelerator.opening.stages[1].fill_constant");
    EXPECT_EQ(d.inputs[0].nominal, 24.39);
    const study::StudyCaseRunner runner(file.runs.at(0), d);
    EXPECT_EQ(runner.dispersed_case(std::vector<double>{21.0})
                  .decelerator.opening->stages[0]
                  .fill_constant,
              21.0);
    const study::CaseOutcome slow = runner(std::vector<double>{27.0});
    const study::CaseOutcome fast = runner(std::vector<double>{21.0});
    ASSERT_EQ(slow.status, study::CaseStatus::ok) << slow.message;
    ASSERT_EQ(fast.status, study::CaseStatus::ok) << fast.message;
    EXPECT_NE(slow.outputs, fast.outputs);
}

TEST(OpeningSchema, AnUnknownStageOrKeyIsRefusedWithItsLine) {
    const std::string text = example();
    const int line = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 2;
    Case c = parse_case_toml(text, "case.toml").runs.at(0).input;
    study::SchemaInputs inputs(c);
    const struct {
        const char* path;
        const char* message;
    } bad[] = {
        {"decelerator.opening.stages[4].fill_constant",
         "expected an entry of decelerator.opening.stages from 1 to 3"},
        {"decelerator.opening.stages[0].fill_constant", "(from 1)"},
        {"decelerator.opening.stages[1].disreef", "which is none"},
        {"decelerator.opening.stages[1].fill_constants", "which is none"},
    };
    for (const auto& b : bad) {
        const std::string with =
            text + "\n[dispersions.\"" + b.path + "\"]\ndistribution = \"normal\"\nsigma = 1\n";
        const std::string m = refusal([&] { study::read_dispersions(with, "case.toml", inputs); });
        EXPECT_NE(m.find("case.toml:line " + std::to_string(line)), std::string::npos) << m;
        EXPECT_NE(m.find(b.message), std::string::npos) << m;
    }
}

std::string case_output_names_at(std::size_t i) {
    return study::case_output_names().at(i);
}

int run_paraload(const std::string& arguments) {
    const std::string command = std::string(PARALOAD_EXECUTABLE) + " " + arguments;
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A disreef trigger's value by path: the cutter time a study disperses.
TEST(OpeningSchema, ATriggersValueIsAnInputByPath) {
    Case c = example_run().input;
    const std::string cutter = "decelerator.opening.stages[1].disreef.time_from_line_stretch";
    EXPECT_EQ(real(c, cutter), 10.);
    set_input(c, cutter, "12 s");
    EXPECT_EQ(c.decelerator.opening->stages[0].disreef.at(0).value, 12.);
    scale_input(c, cutter, 0.5);
    EXPECT_EQ(real(c, cutter), 6.);
    EXPECT_EQ(std::get<std::string>(get_input(c, "decelerator.opening.stages[1].disreef")),
              "{ time_from_line_stretch = 6 }");
    const InputRow* row = find_input(cutter);
    ASSERT_NE(row, nullptr);
    EXPECT_EQ(row->dimension, Dimension::time);
    // Not a row of the case file's list: read and written as the stage's disreef.
    for (const InputRow& r : input_schema()) EXPECT_EQ(r.path.find("disreef."), std::string::npos);

    const Case before = c;
    std::string m = refusal([&] { set_input(c, cutter, "-1 s"); });
    EXPECT_NE(m.find(cutter), std::string::npos) << m;
    m = refusal(
        [&] { set_input(c, "decelerator.opening.stages[1].disreef.altitude_below", "1000 ft"); });
    EXPECT_NE(m.find("expected a stage with a disreef trigger altitude_below (stage 1's: { "
                     "time_from_line_stretch = 6 })"),
              std::string::npos)
        << m;
    m = refusal([&] { set_input(c, "decelerator.opening.stages[1].disreef.cutter", 1.0); });
    EXPECT_NE(m.find("expected the path of an input"), std::string::npos) << m;
    EXPECT_EQ(real(c, cutter), real(before, cutter));

    // The run follows: the first disreef moves with the cutter time.
    const auto first_disreef = [](const Case& k) {
        const Model model = build_model(k, ModelOptions::for_set(EquationSet::manual));
        SummaryRecorder summary(model);
        RunOutputs o;
        o.recorders = {&summary};
        o.keep_blocks = false;
        const RunResult r = run_case(model, 1, default_integrator(model.options), o);
        for (const Event& e : r.events)
            if (e.kind == EventKind::opening_stage && e.description.starts_with("disreef 1"))
                return e.time;
        return -1.;
    };
    const double t6 = first_disreef(c);
    set_input(c, cutter, "8 s");
    EXPECT_NEAR(first_disreef(c) - t6, 2., 1e-9);
}

TEST(OpeningSchema, AStudyOfAStageInputRunsAndStoresItsDrawnColumn) {
    namespace fs = std::filesystem;
    const fs::path dir =
        fs::temp_directory_path() / ("paraload_opening_study_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string file = (dir / "reefed.toml").string();
    std::ofstream(file) << example() << kStageDispersion;
    const std::string db = (dir / "s.db").string();
    ASSERT_EQ(run_paraload("disperse " + file + " -n 3 --threads 1 -q -o " + db), 0);
    const study::StudyInfo info = study::read_study_info(db);
    ASSERT_EQ(info.inputs.size(), 1u);
    EXPECT_EQ(info.inputs[0], "decelerator.opening.stages[1].fill_constant");
    const auto cases = study::read_cases(db);
    ASSERT_EQ(cases.size(), 3u);
    for (const auto& k : cases) {
        EXPECT_EQ(k.status, study::CaseStatus::ok) << k.message;
        ASSERT_EQ(k.inputs.size(), 1u);
        EXPECT_GE(k.inputs[0], 20.0);
        EXPECT_LE(k.inputs[0], 28.0);
    }
    // paraload rerun writes the case with its drawn stage input, which reads back.
    const std::string rerun = (dir / "case1.toml").string();
    ASSERT_EQ(run_paraload("rerun " + db + " --case 1 -o " + rerun), 0);
    const std::string text = read_text(rerun);
    EXPECT_NE(text.find("[[decelerator.opening.stages]]"), std::string::npos) << text;
    const CaseRun back = parse_case_toml(text, rerun).runs.at(0);
    EXPECT_EQ(back.input.decelerator.opening->stages.at(0).fill_constant, cases[1].inputs[0]);
    const study::CaseOutcome again = study::StudyCaseRunner(back, {})(std::vector<double>{});
    ASSERT_EQ(again.status, study::CaseStatus::ok) << again.message;
    ASSERT_EQ(again.outputs.size(), cases[1].outputs.size());
    for (std::size_t i = 0; i < again.outputs.size(); ++i)
        EXPECT_TRUE(std::memcmp(&again.outputs[i], &cases[1].outputs[i], sizeof(double)) == 0 ||
                    (std::isnan(again.outputs[i]) && std::isnan(cases[1].outputs[i])))
            << case_output_names_at(i);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace paraload
