// TOML case files (src/paraload/io/case/case_file.hpp): the examples, the
// defaults, units, several runs, outputs, and the refusals: every file of
// tests/bad_cases/ is a copy of examples/sample_manual.toml with one fault,
// refused with exactly the message listed here.
#include "paraload/io/case/case_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "paraload/input/units.hpp"
#include "paraload/input/validation.hpp"
#include "paraload/io/case/case_keys.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "text_file.hpp"

namespace paraload {
namespace {

using paraload::test::read_text;

constexpr double kRad = std::numbers::pi / 180.0;
const std::string kData = PARALOAD_TEST_DATA;
const std::string kExamples = kData + "/../examples";
const std::string kBadCases = kData + "/bad_cases";

// The message of a refused text, or "(accepted)".
std::string refusal(const std::string& text, const std::string& name = "t.toml") {
    try {
        parse_case_toml(text, name);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(accepted)";
}

CaseFile parse(const std::string& text, const std::string& name = "t.toml") {
    try {
        return parse_case_toml(text, name);
    } catch (const InputError& e) {
        ADD_FAILURE() << e.what();
        return {};
    }
}

// Only the required keys (the bridle, lines and tables of the sample).
const std::string kMinimal = R"(
[forebody]
mass = 90482.2
pitch_inertia = 24404760
reference_area = 12.3561
reference_length = 3.9624
aero = { mach = [0], alpha_unit = "rad", alpha = [0, 3.14159], axial = [[1, 1]], normal = [[0, 1]], moment = [[0, 0]], damping_moment = [[0, 0]] }

[decelerator]
mass = 2262.055
reference_length = 46.025
inflation = { time = [0, 2], area = [2.7871, 371.612], added_mass = [146, 876], pitch_inertia = [566732.76, 566732.76] }
aero = { mach = [0], alpha_unit = "rad", alpha = [0, 3.14159], axial = [[0.5, 0]], normal = [[0, 0]], moment = [[0, 0]], damping_moment = [[0, 0]] }

[riser]
length = 15.24
spring_constant = { tension = [0], stiffness = [437817.1] }

[bridle]
leg1_length = 36.576
leg2_length = 6.096
attach1 = { axial = -12.192, lateral = 1.98118 }
attach2 = { axial = 24.384, lateral = 1.98118 }
leg1_stiffness = 1459390
leg2_stiffness = 5837561

[suspension_lines]
line1_length = 69.7992
line2_length = 69.7992
skirt_span = 30.48

[initial]
altitude = 6096
pitch = "1.5707963267948966 rad"
speed = 187.452
flight_path = "-1.3264502315156903 rad"
decelerator = { pitch = "-1.3264502315156903 rad", flight_path = "-1.3264502315156903 rad", speed = 187.452 }

[run]
step = 0.025
end_time = 14
)";

// --- The examples --------------------------------------------------------

void expect_near(const std::string& name, double a, double b, double rel = 1e-3) {
    EXPECT_LE(std::abs(a - b), rel * std::max(std::abs(a), std::abs(b)) + 1e-12)
        << name << ": " << a << " vs " << b;
}
void expect_near(const std::string& name, const std::vector<double>& a,
                 const std::vector<double>& b) {
    ASSERT_EQ(a.size(), b.size()) << name;
    for (std::size_t i = 0; i < a.size(); ++i)
        expect_near(name + "[" + std::to_string(i) + "]", a[i], b[i]);
}

#define NEAR(field) expect_near(#field, a.field, b.field)

// The hand-written sample in English units is the deck's case to 1e-3 (its
// round numbers of feet, slugs and pounds); what the deck reads but does not
// use (deck_only) is left out.
TEST(TomlCase, SampleManualIsTheSampleDeckInEnglishUnits) {
    const CaseFile f = read_case_file(kExamples + "/sample_manual.toml");
    ASSERT_EQ(f.runs.size(), 1u);
    const Case& a = f.runs[0].input;
    const Deck deck = read_deck_file(kData + "/validation/data/sample.deck");
    const Case& b = deck.runs.at(0);
    EXPECT_EQ(f.runs[0].options.equations, EquationSet::manual);
    EXPECT_EQ(a.titles.condition, b.titles.condition);
    NEAR(forebody.mass);
    NEAR(forebody.pitch_inertia);
    NEAR(forebody.reference_area);
    NEAR(forebody.reference_length);
    NEAR(forebody.cg_axial);
    NEAR(forebody.cg_lateral);
    for (const auto& [fa, fb] : {std::pair{&a.forebody.aero, &b.forebody.aero},
                                 {&a.decelerator.aero, &b.decelerator.aero}}) {
        expect_near("mach", fa->axial.mach, fb->axial.mach);
        expect_near("alpha", fa->axial.alpha, fb->axial.alpha);
        expect_near("axial", fa->axial.values, fb->axial.values);
        expect_near("normal", fa->normal.values, fb->normal.values);
        expect_near("moment", fa->moment.values, fb->moment.values);
        expect_near("damping_moment", fa->damping_moment.values, fb->damping_moment.values);
    }
    NEAR(decelerator.mass);
    NEAR(decelerator.reference_length);
    NEAR(decelerator.inflation.time);
    NEAR(decelerator.inflation.area);
    NEAR(decelerator.inflation.added_mass);
    NEAR(decelerator.inflation.pitch_inertia);
    NEAR(bridle.leg1_length);
    NEAR(bridle.leg2_length);
    NEAR(bridle.attach1_axial);
    NEAR(bridle.attach2_axial);
    NEAR(bridle.attach1_lateral);
    NEAR(bridle.attach2_lateral);
    NEAR(bridle.leg1_stiffness);
    NEAR(bridle.leg2_stiffness);
    NEAR(suspension.line1_length);
    NEAR(suspension.line2_length);
    NEAR(suspension.skirt_span);
    NEAR(riser.length);
    NEAR(riser.damping);
    NEAR(riser.spring_constant.x);
    NEAR(riser.spring_constant.y);
    NEAR(reaction_control.max_torque);
    NEAR(reaction_control.rate_on);
    NEAR(reaction_control.rate_off);
    NEAR(reaction_control.valve_close_time);
    NEAR(initial.range);
    NEAR(initial.altitude);
    NEAR(initial.pitch);
    NEAR(initial.pitch_rate);
    NEAR(initial.speed);
    NEAR(initial.flight_path);
    NEAR(initial.decel_pitch);
    NEAR(initial.decel_flight_path);
    NEAR(initial.decel_speed);
    NEAR(initial.decel_pitch_rate);
    NEAR(run.start_time);
    NEAR(run.step1);
    NEAR(run.step2);
    NEAR(run.step_switch_time);
    NEAR(run.end_time);
    NEAR(run.end_altitude);
    EXPECT_EQ(a.run.print_every1, b.run.print_every1);
    EXPECT_EQ(a.run.print_every2, b.run.print_every2);
    // The sample's gust table is zero; the hand-written file has none.
    EXPECT_EQ(a.gust.x, (std::vector<double>{0}));
    EXPECT_EQ(a.gust.y, (std::vector<double>{0}));
}

TEST(TomlCase, SampleTomlRunsTheDeckWithThe1973Equations) {
    const CaseFile f = read_case_file(kExamples + "/sample.toml");
    ASSERT_EQ(f.runs.size(), 1u);
    EXPECT_EQ(f.runs[0].options.equations, EquationSet::listing_1973);
    EXPECT_FALSE(f.runs[0].options.reaction_control);
    EXPECT_TRUE(f.runs[0].options.legacy_constants);
    EXPECT_TRUE(f.outputs.csv.empty());
}

TEST(TomlCase, GustyReefedExercisesGustRcsElasticLinesAndPitchRate) {
    const CaseFile f = read_case_file(kExamples + "/gusty_reefed.toml");
    ASSERT_EQ(f.runs.size(), 1u);
    const CaseRun& r = f.runs[0];
    EXPECT_EQ(r.options.equations, EquationSet::manual);
    EXPECT_TRUE(r.options.elastic_suspension_lines);
    EXPECT_TRUE(r.options.lagged_bridle_iteration);
    EXPECT_TRUE(r.options.reaction_control);
    EXPECT_EQ(r.switches, (std::vector<std::pair<std::string, bool>>{
                              {"lagged-bridle", true}, {"elastic-suspension", true}}));
    EXPECT_EQ(r.input.gust.x, (std::vector<double>{0, 1, 1.5, 1000}));
    EXPECT_EQ(r.input.gust.y, (std::vector<double>{0, 0, 15, 15}));
    EXPECT_EQ(r.input.reaction_control.max_torque, 2e6);
    EXPECT_EQ(r.input.reaction_control.rate_on, 5 * kRad);
    EXPECT_EQ(r.input.initial.pitch_rate, 40 * kRad);
}

// --- Defaults, units, switches ---------------------------------------------

TEST(TomlCase, MinimalCaseTakesTheDocumentedDefaults) {
    const CaseFile f = parse(kMinimal);
    ASSERT_EQ(f.runs.size(), 1u);
    const Case& c = f.runs[0].input;
    const ModelOptions manual = ModelOptions::manual();
    EXPECT_EQ(f.runs[0].options.equations, EquationSet::manual);
    for (const auto& s : model_switches())
        EXPECT_EQ(f.runs[0].options.*(s.member), manual.*(s.member)) << s.name;
    EXPECT_TRUE(f.runs[0].switches.empty());
    EXPECT_EQ(c.titles.atmosphere, "");
    EXPECT_EQ(c.forebody.cg_axial, 0);
    EXPECT_EQ(c.forebody.cg_lateral, 0);
    EXPECT_EQ(c.decelerator.pitch_inertia_input, 0);
    EXPECT_EQ(c.decelerator.confluence_offset_input, 0);
    EXPECT_EQ(c.riser.damping, 0);
    EXPECT_EQ(c.gust.x, (std::vector<double>{0}));
    EXPECT_EQ(c.gust.y, (std::vector<double>{0}));
    EXPECT_EQ(c.reaction_control.max_torque, 0);
    EXPECT_EQ(c.reaction_control.rate_on, 0);
    EXPECT_EQ(c.initial.range, 0);
    EXPECT_EQ(c.initial.pitch_rate, 0);
    EXPECT_EQ(c.initial.decel_pitch_rate, 0);
    EXPECT_EQ(c.run.start_time, 0);
    EXPECT_EQ(c.run.step2, 0.025);  // = step
    EXPECT_EQ(c.run.print_every1, 1);
    EXPECT_EQ(c.run.print_every2, 1);       // = print_every
    EXPECT_EQ(c.run.step_switch_time, 14);  // = end_time
    EXPECT_EQ(c.run.end_altitude, 0);
    EXPECT_EQ(c.origin.file, "t.toml");
    EXPECT_EQ(c.origin.run_number, 1);
    // The tables as given, one Mach row.
    EXPECT_EQ(c.forebody.aero.normal.values, (std::vector<double>{0, 1}));
    EXPECT_EQ(c.forebody.aero.moment.alpha, (std::vector<double>{0, 3.14159}));
}

TEST(TomlCase, IntegrationKeysChooseTheIntegrator) {
    const CaseIntegration none = parse(kMinimal).runs.at(0).integration;
    EXPECT_FALSE(none.method || none.rtol || none.atol || none.max_step || none.rk4_stability);
    const CaseFile f = parse(kMinimal +
                             "[integration]\nmethod = \"rk4\"\nrtol = 1e-8\natol = 1e-7\n"
                             "max_step = \"0.5 s\"\nrk4_stability = \"warn\"\n");
    const CaseIntegration& in = f.runs.at(0).integration;
    EXPECT_EQ(in.method, IntegrationMethod::rk4);
    EXPECT_EQ(in.rtol, 1e-8);
    EXPECT_EQ(in.atol, 1e-7);
    EXPECT_EQ(in.max_step, 0.5);
    EXPECT_EQ(in.rk4_stability, IntegratorSettings::Rk4Stability::warn);
    EXPECT_EQ(parse(kMinimal + "[integration]\nmax_step = 2\n").runs.at(0).integration.max_step,
              2.0);
}

TEST(TomlErrors, IntegrationKeysAreChecked) {
    const auto refused = [](const std::string& table) { return refusal(kMinimal + table); };
    EXPECT_NE(refused("[integration]\nmethod = \"euler\"\n")
                  .find("integration.method: expected \"rk4\" (fixed step DT1, DT2), "
                        "\"dopri5\" (adaptive, located events) or \"ros34pw2\" (adaptive, "
                        "linearly implicit, located events), found the string \"euler\""),
              std::string::npos)
        << refused("[integration]\nmethod = \"euler\"\n");
    EXPECT_NE(refused("[integration]\nrtol = -1e-6\n")
                  .find("integration.rtol: expected a relative tolerance (a number > 0"),
              std::string::npos);
    EXPECT_NE(refused("[integration]\natol = 0\n").find("integration.atol: expected"),
              std::string::npos);
    EXPECT_NE(refused("[integration]\nmax_step = \"5 ft\"\n").find("integration.max_step: "),
              std::string::npos);
    EXPECT_NE(refused("[integration]\nrk4_stability = true\n")
                  .find("integration.rk4_stability: expected \"stop\", \"warn\" or \"off\""),
              std::string::npos);
    EXPECT_NE(refused("[integration]\nmetod = \"rk4\"\n").find("integration.metod"),
              std::string::npos);
    // dopri5 cannot run the 1973 call sequence; the message says why, at the key's line.
    const std::string text =
        kMinimal + "[model]\nequations = \"1973\"\n[integration]\nmethod = \"dopri5\"\n";
    const std::string message = refusal(text);
    EXPECT_NE(message.find("integration.method: expected \"rk4\" under the 1973 call sequence"),
              std::string::npos)
        << message;
    const auto lines = std::count(text.begin(), text.end(), '\n');
    EXPECT_NE(message.find("t.toml:line " + std::to_string(lines) + ":"), std::string::npos)
        << message;
}

TEST(TomlCase, DefaultsFollowTheKeysTheyDefaultTo) {
    const CaseFile f = parse(kMinimal + "print_every = 4\n");
    EXPECT_EQ(f.runs.at(0).input.run.print_every2, 4);
    const CaseFile g = parse(kMinimal + "step_after_switch = 0.05\nstep_switch_time = 3\n");
    EXPECT_EQ(g.runs.at(0).input.run.step1, 0.025);
    EXPECT_EQ(g.runs.at(0).input.run.step2, 0.05);
    EXPECT_EQ(g.runs.at(0).input.run.step_switch_time, 3);
}

TEST(TomlCase, UnitsOnValuesAndOnArrays) {
    std::string text = kMinimal;
    text.replace(text.find("length = 15.24"), 14, "length = \"50 ft\"");
    text.replace(text.find("area = [2.7871, 371.612]"), 24,
                 "area_unit = \"ft^2\", area = [30, 4000]");
    text.replace(text.find("added_mass = [146, 876]"), 23,
                 "added_mass = [\"10 slug\", \"876 kg\"]");
    const std::string radians = "alpha_unit = \"rad\", alpha = [0, 3.14159]";
    text.replace(text.find(radians + ", axial = [[1, 1]]"), radians.size(),
                 "alpha_unit = \"deg\", alpha = [0, 180]");
    text += "step_switch_time = \"1 s\"\n";
    const Case c = parse(text).runs.at(0).input;
    EXPECT_EQ(c.riser.length, 50 * 0.3048);
    EXPECT_EQ(c.decelerator.inflation.area,
              (std::vector<double>{30 * (0.3048 * 0.3048), 4000 * (0.3048 * 0.3048)}));
    EXPECT_EQ(c.decelerator.inflation.added_mass,
              (std::vector<double>{10 * (4.4482216152605 / 0.3048), 876}));
    EXPECT_EQ(c.forebody.aero.axial.alpha, (std::vector<double>{0, 180 * kRad}));
    EXPECT_EQ(c.forebody.aero.damping_moment.alpha, (std::vector<double>{0, 180 * kRad}));
    EXPECT_EQ(c.decelerator.aero.axial.alpha, (std::vector<double>{0, 3.14159}));
    EXPECT_EQ(c.run.step_switch_time, 1);
}

TEST(TomlCase, EverySwitchIsSetByItsName) {
    for (const auto& s : model_switches()) {
        for (const char* set : {"1973", "manual"}) {
            const ModelOptions defaults = ModelOptions::for_set(
                std::string(set) == "1973" ? EquationSet::listing_1973 : EquationSet::manual);
            const bool flipped = !(defaults.*(s.member));
            std::string key(s.name);
            std::replace(key.begin(), key.end(), '-', '_');
            const std::string text = "[model]\nequations = \"" + std::string(set) + "\"\n" + key +
                                     " = " + (flipped ? "true" : "false") + "\n" + kMinimal;
            const CaseFile f = parse(text);
            ASSERT_EQ(f.runs.size(), 1u) << key;
            const ModelOptions& o = f.runs[0].options;
            EXPECT_EQ(o.*(s.member), flipped) << key << " under " << set;
            for (const auto& other : model_switches()) {
                if (other.member != s.member) {
                    EXPECT_EQ(o.*(other.member), defaults.*(other.member)) << other.name;
                }
            }
            EXPECT_EQ(f.runs[0].switches,
                      (std::vector<std::pair<std::string, bool>>{{std::string(s.name), flipped}}));
        }
    }
}

// --- Several runs, outputs -----------------------------------------------

TEST(TomlCase, RunsOverrideTheTopLevel) {
    const std::string text = kMinimal + R"(
[[runs]]

[[runs]]
initial.altitude = "10000 ft"
titles.condition = "LOWER"
model.elastic_suspension = true
forebody.aero.alpha = ["0 rad", "1 rad"]
decelerator.inflation = { time = [0, 1, 3], area = [1, 2, 3], added_mass = [0, 0, 0], pitch_inertia = [5, 5, 5] }
)";
    const CaseFile f = parse(text);
    ASSERT_EQ(f.runs.size(), 2u);
    const Case& a = f.runs[0].input;
    const Case& b = f.runs[1].input;
    EXPECT_EQ(a.initial.altitude, 6096);
    EXPECT_EQ(b.initial.altitude, 10000 * 0.3048);
    EXPECT_EQ(a.titles.condition, "");
    EXPECT_EQ(b.titles.condition, "LOWER");
    EXPECT_FALSE(f.runs[0].options.elastic_suspension_lines);
    EXPECT_TRUE(f.runs[1].options.elastic_suspension_lines);
    EXPECT_EQ(b.forebody.aero.axial.alpha, (std::vector<double>{0, 1}));
    EXPECT_EQ(b.decelerator.inflation.time, (std::vector<double>{0, 1, 3}));
    EXPECT_EQ(b.decelerator.inflation.pitch_inertia, (std::vector<double>{5, 5, 5}));
    EXPECT_EQ(a.decelerator.inflation.time, (std::vector<double>{0, 2}));
    // What run 2 does not override is the top level's.
    EXPECT_EQ(b.bridle.leg2_stiffness, 5837561);
    EXPECT_EQ(b.run.end_time, 14);
    EXPECT_EQ(a.origin.run_number, 1);
    EXPECT_EQ(b.origin.run_number, 2);
    EXPECT_GT(b.origin.first_card, a.origin.first_card);
}

// A unit key counts only in the table of its array: an array a run gives
// without one is in SI even where the top level's has a unit.
TEST(TomlCase, AnArraysUnitIsTheOneBesideIt) {
    std::string text = kMinimal;
    const std::string radians = "alpha_unit = \"rad\", alpha = [0, 3.14159]";
    text.replace(text.find(radians + ", axial = [[1, 1]]"), radians.size(),
                 "alpha_unit = \"deg\", alpha = [0, 180]");
    text += "\n[[runs]]\n\n[[runs]]\nforebody.aero.alpha = [\"0 rad\", \"1 rad\"]\n";
    const CaseFile f = parse(text);
    ASSERT_EQ(f.runs.size(), 2u);
    EXPECT_EQ(f.runs[0].input.forebody.aero.axial.alpha, (std::vector<double>{0, 180 * kRad}));
    EXPECT_EQ(f.runs[1].input.forebody.aero.axial.alpha, (std::vector<double>{0, 1}));
}

TEST(TomlCase, OutputsAreRelativeToTheCaseFile) {
    const std::string text =
        kMinimal + "\n[outputs]\ncsv = \"out/a.csv\"\nlisting = \"../b.lst\"\nplots = \"/abs/p\"\n";
    const CaseFile f = parse(text, "cases/sub/c.toml");
    EXPECT_EQ(f.outputs.csv, "cases/sub/out/a.csv");
    EXPECT_EQ(f.outputs.listing, "cases/b.lst");
    EXPECT_EQ(f.outputs.summary, "");
    EXPECT_EQ(f.outputs.plots, "/abs/p");
    EXPECT_EQ(parse(text, "c.toml").outputs.csv, "out/a.csv");
}

// --- Refusals --------------------------------------------------------------

TEST(TomlErrors, AllProblemsOfAFileTogetherInLineOrder) {
    std::string text = kMinimal;
    text.replace(text.find("skirt_span = 30.48"), 18, "skirt_span = \"30.48 s\"");
    text.replace(text.find("mass = 90482.2"), 14, "mass = -1");
    text += "ned_time = 3\n";
    try {
        parse_case_toml(text, "bad.toml");
        FAIL() << "accepted";
    } catch (const InputError& e) {
        const auto& p = e.problems();
        ASSERT_EQ(p.size(), 3u) << e.what();
        EXPECT_EQ(p[0].field, "forebody.mass");
        EXPECT_EQ(p[1].field, "suspension_lines.skirt_span");
        EXPECT_EQ(p[2].field, "run.ned_time");
        EXPECT_EQ(p[0].file, "bad.toml");
        EXPECT_EQ(p[0].location, "line 3");
        EXPECT_EQ(p[0].message, "expected a number > 0, found -1");
        std::string joined;
        for (const auto& q : p) joined += (joined.empty() ? "" : "\n") + format_case_problem(q);
        EXPECT_EQ(std::string(e.what()), joined);
        EXPECT_EQ(format_case_problem(p[0]),
                  "bad.toml:line 3: forebody.mass: expected a number > "
                  "0, found -1");
    }
}

TEST(TomlErrors, ARequiredKeyMisspeltIsBothUnknownAndMissing) {
    std::string text = kMinimal;
    text.replace(text.find("leg1_stiffness"), 14, "leg1_stifness");
    EXPECT_EQ(refusal(text),
              "t.toml:line 19: bridle.leg1_stiffness: expected a stiffness in N/m, lbf/ft or "
              "lbf/in (such as \"100000 lbf/ft\"), found no value (the key is required)\n"
              "t.toml:line 24: bridle.leg1_stifness: expected a key of bridle (leg1_length, "
              "leg2_length, attach1, attach2, leg1_stiffness, leg2_stiffness), found the unknown "
              "key \"leg1_stifness\" (did you mean \"leg1_stiffness\"?)");
}

TEST(TomlErrors, AUnitKeyWithoutItsArray) {
    EXPECT_EQ(refusal(kMinimal + "\n[gust]\ntime_unit = \"s\"\n"),
              "t.toml:line 44: gust.time_unit: expected the array time beside its unit key, found "
              "no time in this table");
}

// toml++ 3.3 reaches __builtin_unreachable() on some non-ASCII text: refused
// before it parses; non-ASCII text in strings and comments is read.
TEST(TomlErrors, NonAsciiTextTheLibraryCannotReadIsRefusedFirst) {
    EXPECT_EQ(refusal("a = 1\nb = 12.36\xC2\xB2\n"),
              "t.toml:line 2: expected valid TOML, found the character U+00B2 outside quotes at "
              "column 10 (a value with a unit is a string: \"12.36 m²\")");
    EXPECT_EQ(refusal("[titles]\nheader = \"\"\"\\\n\xC2\xA7 X\"\"\"\n"),
              "t.toml:line 2: expected valid TOML that the TOML library can read, found a "
              "line-ending backslash at column 13 followed by the character U+00A7 (toml++ 3.3 "
              "cannot read it: remove the backslash or start the next line with an ASCII "
              "character)");
    const std::string titles =
        "[titles]  # kg·m² in a comment\n"
        "atmosphere = 'N·s/m \\ ²'\n"
        "time_title = \"\"\"first ² line\n§ \\\"\\\\\"\"\"\n"
        "area_title = \'\'\'a ''²'\'\'\'\n"
        "header = \"\"\"\\\n  ok \\\n\n  too\"\"\"\n";
    const CaseFile f = parse(titles + kMinimal);
    ASSERT_EQ(f.runs.size(), 1u);
    EXPECT_EQ(f.runs[0].input.titles.atmosphere, "N·s/m \\ ²");
    EXPECT_EQ(f.runs[0].input.titles.time_title, "first ² line\n§ \"\\");
    EXPECT_EQ(f.runs[0].input.titles.area_title, "a ''²'");
    EXPECT_EQ(f.runs[0].input.titles.header, "ok too");
}

TEST(TomlErrors, UnreadableFile) {
    try {
        read_case_file(kData + "/no_such_case.toml");
        FAIL() << "accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), kData +
                                             "/no_such_case.toml: expected a readable case file, "
                                             "found that it cannot be opened (No such file or "
                                             "directory)");
    }
}

// validate_case() names inputs by their FORTRAN names; each must have a key.
TEST(TomlErrors, EveryNameValidateCaseUsesHasAKey) {
    Case c;  // all zeros: almost every check fails
    c.forebody.aero.axial = {{0, 1}, {0, -1}, {1}};
    c.decelerator.inflation.time = {0, 0};
    std::set<std::string> names;
    for (const InputProblem& p : validate_case(c)) {
        std::string field = p.field;
        std::string name;
        int depth = 0;
        for (std::size_t i = 0; i <= field.size(); ++i) {
            if (i < field.size() && field[i] == '(') ++depth;
            if (i < field.size() && field[i] == ')') --depth;
            if (i == field.size() || (field[i] == ',' && depth == 0)) {
                names.insert(name.substr(0, name.find('(')));
                name.clear();
            } else {
                name += field[i];
            }
        }
    }
    EXPECT_GT(names.size(), 30u);
    for (const auto& n : names) EXPECT_NE(case_key_of(n), nullptr) << n;
    // And every key has a FORTRAN name of its own.
    std::set<std::string> fortran;
    for (const CaseKey& k : case_keys()) EXPECT_TRUE(fortran.insert(std::string(k.fortran)).second);
}

// File -> its message after "PATH:".
const std::map<std::string, std::string>& expected_messages() {
    static const std::map<std::string, std::string> m = {
        {"abscissae_order.toml",
         "line 45: decelerator.inflation.time[4]: expected abscissae in increasing order, found 10 "
         "after TTI(3) = 10"},
        {"alpha_over_180.toml",
         "line 29: forebody.aero.alpha[7]: expected an angle of attack in [0, 180] degrees, found "
         "190"},
        {"altitude_out_of_range.toml",
         "line 101: initial.altitude: expected a number in [-5000, 700000] m (the 1962 U.S. "
         "Standard Atmosphere, from 5 km below sea level to 700 km), found 4000000 (in m; the file "
         "gives \"4000 km\")"},
        {"angle_without_unit.toml",
         "line 104: initial.pitch: expected an angle with its unit (such as \"90 deg\" or \"1.571 "
         "rad\"), found the bare number 90"},
        {"inflation_after_start.toml",
         "line 50: decelerator.inflation.time[1]: expected TTI(1) ≤ T = 0 s (the inflation "
         "schedule must cover the start of the run), found 0.5"},
        {"initial_angle_huge.toml",
         "line 104: initial.pitch: expected a number in [-360, 360] deg (one turn either way), "
         "found 10000000000"},
        {"step_longer_than_run.toml",
         "line 108: run.step: expected DT1 ≤ TTT - T = 14 s (the integration step under rk4, the "
         "print spacing under dopri5 and ros34pw2: no longer than the run), found 100"},
        {"array_length.toml",
         "line 47: decelerator.inflation.area: expected 7 values (one per point of "
         "decelerator.inflation.time), found 6"},
        {"bridle_no_triangle.toml",
         "line 75: bridle.leg1_length, bridle.leg2_length: expected LH1 + LH2 > DL and |LH1 - LH2| "
         "< DL, with DL = 36.576 the distance between the attach points, found LH1 = 3.048, LH2 = "
         "6.096 (bridle legs cannot form a triangle with the attach points)"},
        {"empty_runs.toml",
         "line 9: runs: expected an array of tables ([[runs]] entries, one per run), found an "
         "empty array"},
        {"equations_value.toml",
         "line 10: model.equations: expected \"1973\" (the program as listed) or \"manual\" (the "
         "manual's equations), found the string \"1974\""},
        {"grid_row_length.toml",
         "line 35: forebody.aero.moment[1]: expected 7 values (one per angle of attack of "
         "forebody.aero.alpha), found 6"},
        {"grid_rows.toml",
         "line 33: forebody.aero.normal: expected 2 rows (one per Mach number of "
         "forebody.aero.mach), found 3"},
        {"missing_key.toml",
         "line 19: forebody.reference_area: expected an area in m² or ft² (such as \"133 ft²\"), "
         "found no value (the key is required)"},
        {"negative_stiffness.toml",
         "line 80: bridle.leg2_stiffness: expected a number > 0, found -5837561.17488 (in N/m; the "
         "file gives \"-400000 lbf/ft\")"},
        {"no_unit.toml",
         "line 67: riser.length: expected a length in m, ft, in, km or mm (such as \"50 ft\"), "
         "found "
         "\"50\" without a unit (write a bare number, without quotes, for m)"},
        {"not_a_number.toml",
         "line 85: suspension_lines.skirt_span: expected a length in m, ft, in, km or mm (such as "
         "\"50 "
         "ft\"), found \"one hundred ft\", which does not start with a number"},
        {"not_a_table.toml",
         "line 9: suspension_lines: expected a table of keys (a [suspension_lines] section or { "
         "... }), found the string \"229 ft\""},
        {"outputs_not_a_string.toml",
         "line 112: outputs.csv: expected a file name (a path relative to the case file's "
         "directory), found the integer 5"},
        {"print_every_fraction.toml",
         "line 104: run.print_every: expected a whole number of steps (an integer such as 2), "
         "found the number 2.5"},
        {"rate_on_below_rate_off.toml",
         "line 91: reaction_control.rate_on: expected THEDU ≥ THEDL = 8 deg/s, found 7 deg/s (the "
         "thruster would turn off above the rate that turns it on)"},
        {"run_end_before_start.toml",
         "line 105: run.end_time: expected TTT > T = 20, found 14 (end time TTT before the start "
         "T) (in run 2)"},
        {"run_outputs.toml",
         "line 112: runs[1].outputs: expected a key that a run may override, found \"outputs\" "
         "(outputs are shared by every run: give it at the top level)"},
        {"run_unknown_key.toml",
         "line 114: runs[2].initial.altitud: expected a key of initial (range, altitude, pitch, "
         "pitch_rate, speed, flight_path, decelerator), found the unknown key \"altitud\" (did you "
         "mean \"altitude\"?)"},
        {"switch_not_boolean.toml",
         "line 11: model.elastic_suspension: expected true or false, found the string \"yes\""},
        {"syntax_error.toml",
         "line 20: expected valid TOML, found a syntax error at column 8: Error while parsing "
         "value: could not determine value type"},
        {"unit_key_and_strings.toml",
         "line 47: decelerator.inflation.area[1]: expected a number in ft² (the unit given by "
         "decelerator.inflation.area_unit), found the string \"30 ft^2\""},
        {"unit_key_dimension.toml",
         "line 46: decelerator.inflation.area_unit: expected the unit of an area (m² or ft²), "
         "found the string \"ft\", which is a length"},
        {"unit_outside_quotes.toml",
         "line 22: expected valid TOML, found the character U+00B2 outside quotes at column 24 (a "
         "value with a unit is a string: \"12.36 m²\")"},
        {"unknown_key.toml",
         "line 24: forebody.cg_ofset: expected a key of forebody (mass, pitch_inertia, "
         "reference_area, reference_length, cg_offset, aero), found the unknown key \"cg_ofset\" "
         "(did you mean \"cg_offset\"?)"},
        {"unknown_unit.toml",
         "line 23: forebody.reference_length: expected a length in m, ft, in, km or mm (such as "
         "\"50 "
         "ft\"), found \"13 feet\", whose unit \"feet\" is unknown"},
        {"wrong_dimension.toml",
         "line 75: bridle.leg1_length: expected a length in m, ft, in, km or mm (such as \"50 "
         "ft\"), found "
         "\"120 lbf\", which is a force"},
        {"wrong_type.toml",
         "line 20: forebody.mass: expected a mass in kg, lbm or slug (such as \"6200 slug\"), "
         "found the boolean true"},
    };
    return m;
}

TEST(TomlBadCases, EachFileIsRefusedWithItsMessage) {
    std::size_t files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(kBadCases)) {
        const std::string name = entry.path().filename().string();
        if (entry.path().extension() != ".toml") continue;
        ++files;
        const auto it = expected_messages().find(name);
        ASSERT_NE(it, expected_messages().end()) << "no expected message for " << name;
        const std::string path = kBadCases + "/" + name;
        std::string got = "(accepted)";
        try {
            read_case_file(path);
        } catch (const InputError& e) {
            got = e.what();
        }
        EXPECT_EQ(got, path + ":" + it->second) << name;
    }
    EXPECT_EQ(files, expected_messages().size());
}

// FILE:line N: key.path: expected ..., found ...
TEST(TomlBadCases, EveryMessageNamesFileLineKeyExpectedAndFound) {
    const std::regex form(R"(line [0-9]+: [a-z_0-9.\[\], ]+: expected .+, found .+)");
    for (const auto& [name, message] : expected_messages()) {
        // No key: the TOML does not parse.
        if (name == "syntax_error.toml" || name == "unit_outside_quotes.toml") continue;
        EXPECT_TRUE(std::regex_match(message, form)) << name << ": " << message;
    }
    EXPECT_TRUE(std::regex_match(expected_messages().at("syntax_error.toml"),
                                 std::regex(R"(line [0-9]+: expected valid TOML, found .+)")));
}

// --- The documentation -----------------------------------------------------

TEST(TomlDocs, EveryKeyAndSwitchIsDocumented) {
    const std::string doc = read_text(kData + "/../docs/case-format.md");
    for (const CaseKey& k : case_keys()) {
        EXPECT_NE(doc.find("`" + std::string(k.path) + "`"), std::string::npos) << k.path;
        EXPECT_NE(doc.find(std::string(k.fortran)), std::string::npos) << k.fortran;
    }
    for (const auto& s : model_switches()) {
        std::string key(s.name);
        std::replace(key.begin(), key.end(), '-', '_');
        EXPECT_NE(doc.find("`model." + key + "`"), std::string::npos) << key;
    }
    for (const Unit& u : units())
        EXPECT_NE(doc.find(std::string(u.name)), std::string::npos) << u.name;
    for (const char* key : {"integration.method", "integration.rtol", "integration.atol",
                            "integration.max_step", "integration.rk4_stability"})
        EXPECT_NE(doc.find("`" + std::string(key) + "`"), std::string::npos) << key;
}

}  // namespace
}  // namespace paraload
