// The case file's [decelerator.opening] (io/case/case_file.cpp): what
// examples/reefed_main.toml gives reaches the Case, a case without it keeps
// the table, and each bad input is refused with its line, its key and what
// was expected.
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "paraload/dynamics/model.hpp"
#include "paraload/io/case/case_file.hpp"
#include "text_file.hpp"

namespace paraload {
namespace {

using paraload::test::replaced;

const std::string kExample = std::string(PARALOAD_TEST_DATA) + "/../examples/reefed_main.toml";

std::string example() {
    return paraload::test::read_text(kExample);
}

std::string refusal(const std::string& text) {
    try {
        const CaseFile f = parse_case_toml(text, "r.toml");
        build_model(f.runs.front().input, f.runs.front().options);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(accepted)";
}

TEST(OpeningCase, TheExampleReachesTheCase) {
    const CaseFile f = parse_case_toml(example(), "reefed_main.toml");
    const Decelerator& d = f.runs.front().input.decelerator;
    ASSERT_TRUE(d.opening.has_value());
    const OpeningModel& o = *d.opening;
    EXPECT_DOUBLE_EQ(o.nominal_diameter, 151 * 0.3048);
    EXPECT_DOUBLE_EQ(o.initial_drag_area, 15 * 0.09290304);
    ASSERT_EQ(o.stages.size(), 3u);
    EXPECT_DOUBLE_EQ(o.stages[1].drag_area, 6000 * 0.09290304);
    EXPECT_DOUBLE_EQ(o.stages[1].fill_constant, 22.49);
    EXPECT_EQ(o.stages[1].growth_exponent, 1.);
    EXPECT_EQ(o.stages[2].velocity_exponent, 1.);  // the default
    ASSERT_EQ(o.stages[1].disreef.size(), 1u);
    EXPECT_EQ(o.stages[1].disreef[0].quantity, DisreefTrigger::Quantity::time_from_line_stretch);
    EXPECT_EQ(o.stages[1].disreef[0].value, 30.);
    EXPECT_TRUE(o.stages[2].disreef.empty());
    // No table given: a one-point stand-in at the run's start.
    EXPECT_EQ(d.inflation.time.size(), 1u);
    const Model m = build_model(f.runs.front().input, f.runs.front().options);
    ASSERT_TRUE(m.opening.has_value());
    EXPECT_EQ(m.opening->canopy.stages.size(), 3u);
}

TEST(OpeningCase, TriggersOfEveryKind) {
    std::string text = replaced(example(), "disreef = { time_from_line_stretch = \"10 s\" }",
                                "disreef = [{ altitude_below = \"15000 ft\" }, { load_above = "
                                "\"450000 lbf\" }, { dynamic_pressure_below = \"100 lbf/ft^2\" }, "
                                "{ time = 12 }]");
    CaseFile f;
    try {
        f = parse_case_toml(text, "t.toml");
    } catch (const InputError& e) {
        FAIL() << e.what();
    }
    const auto& triggers = f.runs.front().input.decelerator.opening->stages[0].disreef;
    ASSERT_EQ(triggers.size(), 4u);
    using Q = DisreefTrigger::Quantity;
    EXPECT_EQ(triggers[0].quantity, Q::altitude);
    EXPECT_TRUE(triggers[0].falls_below);
    EXPECT_DOUBLE_EQ(triggers[0].value, 15000 * 0.3048);
    EXPECT_EQ(triggers[1].quantity, Q::load);
    EXPECT_FALSE(triggers[1].falls_below);
    EXPECT_NEAR(triggers[1].value, 450000 * 4.4482216152605, 1e-6);
    EXPECT_EQ(triggers[2].quantity, Q::dynamic_pressure);
    EXPECT_NEAR(triggers[2].value, 4788.025898, 1e-6);
    EXPECT_EQ(triggers[3].quantity, Q::time);
    EXPECT_EQ(triggers[3].value, 12.);
}

TEST(OpeningCase, WithoutItTheTableIsRequiredAsBefore) {
    const auto a = example().find("[decelerator.opening]");
    const auto b = example().find("[decelerator.aero]");
    std::string text = example();
    text.erase(a, b - a);
    EXPECT_NE(refusal(text).find("decelerator.inflation.time: expected an array"),
              std::string::npos)
        << refusal(text);
}

struct Bad {
    const char* from;
    const char* to;
    const char* message;
};

TEST(OpeningCase, BadInputsAreRefusedWithLineAndKey) {
    const Bad cases[] = {
        {"nominal_diameter = \"151 ft\"", "nominal_diameter = \"151 s\"",
         "r.toml:line 55: decelerator.opening.nominal_diameter: expected a length"},
        {"nominal_diameter = \"151 ft\"", "nominal_diameter = -3",
         "r.toml:line 55: decelerator.opening.nominal_diameter: expected a length in m, ft, in, "
         "km or mm (such as \"50 ft\") > 0, <= 1000 m, found -3 m"},
        {"drag_area = \"6000 ft^2\"", "drag_area = \"1000 ft^2\"",
         "r.toml:line 71: decelerator.opening.stages[2].drag_area: expected a steady drag area >= "
         "185.80608 m^2 (that of stages[1]: the stages open in order), found 92.90304 m^2"},
        {"disreef = { time_from_line_stretch = \"30 s\" }", "",
         "r.toml:line 71: decelerator.opening.stages[2].disreef: expected a disreef trigger for a "
         "reefed stage"},
        {"disreef = { time_from_line_stretch = \"30 s\" }", "disreef = { cutter = \"30 s\" }",
         "r.toml:line 76: decelerator.opening.stages[2].disreef.cutter: expected a trigger"},
        {"disreef = { time_from_line_stretch = \"30 s\" }",
         "disreef = { time_from_line_stretch = \"30 m\" }",
         "r.toml:line 76: decelerator.opening.stages[2].disreef.time_from_line_stretch: expected "
         "a time"},
        {"overinflation = 1\n\n[decelerator.aero]", "overinflation = 0.9\n\n[decelerator.aero]",
         "r.toml:line 82: decelerator.opening.stages[3].overinflation: expected a number in [1, "
         "5]"},
        {"fill_constant = 12.77", "fill_constant = 12.77\nfill_constant_to = \"top\"",
         "r.toml:line 81: decelerator.opening.stages[3].fill_constant_to: expected \"steady\""},
        {"fill_constant = 12.77", "fill_constant = 12.77\nskipped = true",
         "r.toml:line 78: decelerator.opening.stages[3].skipped: expected the last stage (full "
         "open) not skipped"},
        {"fill_constant = 12.77", "fil_constant = 12.77",
         "r.toml:line 80: decelerator.opening.stages[3].fil_constant: expected a key of "
         "decelerator.opening.stages[3]"},
        {"fill_constant = 12.77", "",
         "r.toml:line 78: decelerator.opening.stages[3].fill_constant: expected a number, found "
         "no value (the key is required)"},
        {"pitch_inertia = \"418000 slug*ft^2\"", "",
         "r.toml:line 54: decelerator.opening.pitch_inertia: expected a moment of inertia"},
        // The rows of the schema's opening tables give the keys and the flags' forms.
        {"include_enclosed_air = true", "include_enclosed_air = \"yes\"",
         "r.toml:line 62: decelerator.opening.include_enclosed_air: expected true or false, "
         "found the string \"yes\""},
        {"depth_ratio = 1", "depth_ratio = 1\nmass_ratio = 2",
         "r.toml:line 61: decelerator.opening.mass_ratio: expected a key of decelerator.opening "
         "(nominal_diameter, initial_drag_area, pitch_inertia, projected_diameter_ratio, "
         "depth_ratio, apparent_mass_coefficient, include_enclosed_air, skirt_offset, "
         "momentum_force, start, ejection_speed, initial_payout, brake_force, "
         "line_mass_per_length, pack_drag_area, pilot_drag_area, extraction_time, release, "
         "stages)"},
        {"fill_constant = 12.77", "fill_constant = 12.77\nskipped = 1",
         "r.toml:line 81: decelerator.opening.stages[3].skipped: expected true or false, found "
         "the integer 1"},
        {"growth_exponent = 1\noverinflation = 1\n\n[decelerator.aero]",
         "growth_exponent = 30\noverinflation = 1\n\n[decelerator.aero]",
         "r.toml:line 81: decelerator.opening.stages[3].growth_exponent: expected a number > 0, "
         "<= 20 , found 30"},
        {"disreef = { time_from_line_stretch = \"10 s\" }",
         "disreef = [{ time_from_line_stretch = \"10 s\" }, 3]",
         "r.toml:line 69: decelerator.opening.stages[1].disreef[2]: expected a trigger"},
        {"include_enclosed_air = true", "include_enclosed_air = true\nmomentum_force = \"on\"",
         "r.toml:line 63: decelerator.opening.momentum_force: expected true or false, found"},
        {"include_enclosed_air = true", "include_enclosed_air = true\nskirt_offset = \"2 s\"",
         "r.toml:line 63: decelerator.opening.skirt_offset: expected a length"},
        {"include_enclosed_air = true", "include_enclosed_air = true\nskirt_offset = \"2 km\"",
         "r.toml:line 63: decelerator.opening.skirt_offset: expected a length in m, ft, in, km or "
         "mm (such as \"50 ft\") in [-1000, 1000] m, found 2000 m"},
        // The deployment's keys: only from the pack's release.
        {"include_enclosed_air = true", "include_enclosed_air = true\nbrake_force = \"500 lbf\"",
         "r.toml:line 63: decelerator.opening.brake_force: expected a case whose opening starts at "
         "the pack's release (decelerator.opening.start = \"pack_release\"), found one that starts "
         "at line stretch"},
        {"include_enclosed_air = true", "include_enclosed_air = true\nstart = \"release\"",
         "r.toml:line 63: decelerator.opening.start: expected \"line_stretch\" (the riser just "
         "taut, the 1973 start) or \"pack_release\""},
        {"include_enclosed_air = true",
         "include_enclosed_air = true\nstart = \"pack_release\"\nline_mass_per_length = \"1 "
         "kg\"",
         "r.toml:line 64: decelerator.opening.line_mass_per_length: expected a mass per length in "
         "kg/m, lbm/ft or slug/ft"},
        {"include_enclosed_air = true",
         "include_enclosed_air = true\nstart = \"pack_release\"\ninitial_payout = 0",
         "r.toml:line 64: decelerator.opening.initial_payout: expected a length"},
    };
    for (const Bad& b : cases) {
        const std::string message = refusal(replaced(example(), b.from, b.to));
        EXPECT_NE(message.find(b.message), std::string::npos) << b.to << "\n  got: " << message;
    }
}

// The air's keys: the momentum force and the skirt offset reach the shape;
// with [decelerator.inflation] also given, its added mass stands for the
// shape's, and the force (which needs the shape's rate) is refused.
TEST(OpeningCase, AirKeysReachTheShape) {
    const std::string text = replaced(example(), "include_enclosed_air = true",
                                      "include_enclosed_air = true\nmomentum_force = true\n"
                                      "skirt_offset = \"10 ft\"");
    const CaseFile f = parse_case_toml(text, "air.toml");
    const OpeningModel& o = *f.runs.front().input.decelerator.opening;
    EXPECT_TRUE(o.momentum_force);
    EXPECT_DOUBLE_EQ(o.skirt_offset, 3.048);
    EXPECT_FALSE(o.air_mass_from_table);
    const Model m = build_model(f.runs.front().input, f.runs.front().options);
    EXPECT_TRUE(m.opening_shape.include_momentum_force);
    EXPECT_DOUBLE_EQ(m.opening_shape.skirt_offset, 3.048);
    // The example: off, at the skirt.
    const Model plain = [] {
        const CaseFile e = parse_case_toml(example(), "e.toml");
        return build_model(e.runs.front().input, e.runs.front().options);
    }();
    EXPECT_FALSE(plain.opening_shape.include_momentum_force);
    EXPECT_EQ(plain.opening_shape.skirt_offset, 0.);

    const std::string table =
        "[decelerator.inflation]\ntime = [0, 10]\narea = [1, 1]\nadded_mass = [10, 20]\n"
        "pitch_inertia = [5e5, 5e5]\n\n[decelerator.aero]";
    const std::string tabled = replaced(example(), "[decelerator.aero]", table);
    EXPECT_TRUE(parse_case_toml(tabled, "t.toml")
                    .runs.front()
                    .input.decelerator.opening->air_mass_from_table);
    const std::string message =
        refusal(replaced(tabled, "include_enclosed_air = true",
                         "include_enclosed_air = true\nmomentum_force = true"));
    EXPECT_NE(message.find("r.toml:line 63: decelerator.opening.momentum_force: expected false "
                           "when [decelerator.inflation] gives the added mass"),
              std::string::npos)
        << message;
}

}  // namespace
}  // namespace paraload
