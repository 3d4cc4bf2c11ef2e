// convert_deck_to_toml(): a converted deck reads back to the deck's Cases bit
// for bit (every input field; Case::origin is not an input), with the 1973
// equations; numbers are the shortest text that round-trips.
#include "paraload/io/case/case_writer.hpp"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "paraload/io/case/toml_library.hpp"

#include "paraload/io/case/case_file.hpp"
#include "paraload/io/case/case_keys.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "text_file.hpp"

namespace paraload {
namespace {

using paraload::test::read_text;

const std::string kDeckPath = std::string(PARALOAD_TEST_DATA) + "/validation/data/sample.deck";
const std::string kExamples = std::string(PARALOAD_TEST_DATA) + "/../examples";

std::uint64_t bits(double v) {
    return std::bit_cast<std::uint64_t>(v);
}

// --- Field-by-field equality, bit for bit --------------------------------

void same(const std::string& name, double a, double b) {
    EXPECT_EQ(bits(a), bits(b)) << name << ": " << a << " vs " << b;
}
void same(const std::string& name, int a, int b) {
    EXPECT_EQ(a, b) << name;
}
void same(const std::string& name, const std::string& a, const std::string& b) {
    EXPECT_EQ(a, b) << name;
}
void same(const std::string& name, const std::vector<double>& a, const std::vector<double>& b) {
    ASSERT_EQ(a.size(), b.size()) << name;
    for (std::size_t i = 0; i < a.size(); ++i)
        same(name + "[" + std::to_string(i) + "]", a[i], b[i]);
}
void same(const std::string& name, const Table2D& a, const Table2D& b) {
    same(name + ".mach", a.mach, b.mach);
    same(name + ".alpha", a.alpha, b.alpha);
    same(name + ".values", a.values, b.values);
}
void same(const std::string& name, const AeroTables& a, const AeroTables& b) {
    same(name + ".axial", a.axial, b.axial);
    same(name + ".normal", a.normal, b.normal);
    same(name + ".moment", a.moment, b.moment);
    same(name + ".damping_moment", a.damping_moment, b.damping_moment);
}

#define SAME(field) same(#field, a.field, b.field)

// Every input field of two Cases (Case::origin, where the case came from, is
// not compared).
void expect_same_case(const Case& a, const Case& b) {
    SAME(titles.atmosphere);
    SAME(titles.time_title);
    SAME(titles.area_title);
    SAME(titles.header);
    SAME(titles.condition);
    SAME(forebody.mass);
    SAME(forebody.pitch_inertia);
    SAME(forebody.reference_area);
    SAME(forebody.reference_length);
    SAME(forebody.cg_axial);
    SAME(forebody.cg_lateral);
    SAME(forebody.aero);
    SAME(decelerator.mass);
    SAME(decelerator.reference_length);
    SAME(decelerator.pitch_inertia_input);
    SAME(decelerator.confluence_offset_input);
    SAME(decelerator.inflation_duration);
    SAME(decelerator.inflation_start);
    SAME(decelerator.inflation.time);
    SAME(decelerator.inflation.area);
    SAME(decelerator.inflation.added_mass);
    SAME(decelerator.inflation.pitch_inertia);
    SAME(decelerator.aero);
    SAME(bridle.leg1_length);
    SAME(bridle.leg2_length);
    SAME(bridle.attach1_axial);
    SAME(bridle.attach2_axial);
    SAME(bridle.attach1_lateral);
    SAME(bridle.attach2_lateral);
    SAME(bridle.leg1_stiffness);
    SAME(bridle.leg2_stiffness);
    SAME(suspension.line1_length);
    SAME(suspension.line2_length);
    SAME(suspension.skirt_span);
    SAME(riser.length);
    SAME(riser.damping);
    SAME(riser.spring_constant.x);
    SAME(riser.spring_constant.y);
    SAME(gust.x);
    SAME(gust.y);
    SAME(reaction_control.max_torque);
    SAME(reaction_control.rate_on);
    SAME(reaction_control.rate_off);
    SAME(reaction_control.valve_close_time);
    SAME(initial.range);
    SAME(initial.altitude);
    SAME(initial.pitch);
    SAME(initial.pitch_rate);
    SAME(initial.speed);
    SAME(initial.flight_path);
    SAME(initial.decel_pitch);
    SAME(initial.decel_flight_path);
    SAME(initial.decel_speed);
    SAME(initial.decel_pitch_rate);
    SAME(run.start_time);
    SAME(run.step1);
    SAME(run.step2);
    SAME(run.print_every1);
    SAME(run.print_every2);
    SAME(run.step_switch_time);
    SAME(run.end_time);
    SAME(run.end_altitude);
}

void expect_same_options(const ModelOptions& a, const ModelOptions& b) {
    EXPECT_EQ(a.equations, b.equations);
    for (const auto& s : model_switches()) EXPECT_EQ(a.*(s.member), b.*(s.member)) << s.name;
    EXPECT_EQ(a.rigid_bridle_legs, b.rigid_bridle_legs);
    EXPECT_EQ(a.uniform_gravity, b.uniform_gravity);
}

Deck sample_deck() {
    return parse_deck(read_text(kDeckPath), "examples/sample.deck");
}

// The sample with its case part repeated: run 2 at Z = 3000 m, THE = 85 deg,
// DT1 = 0.01 s, with another CONT card.
Deck two_run_deck() {
    std::vector<std::string> cards;
    std::istringstream in(read_text(kDeckPath));
    for (std::string line; std::getline(in, line);) cards.push_back(line);
    std::vector<std::string> second(cards.begin() + 149, cards.begin() + 160);
    second[0].replace(10, 10, "     3000.");
    second[0].replace(20, 10, "       85.");
    second[6].replace(10, 10, "      0.01");
    second[10] = "SECOND RUN, 3000 M";
    cards.pop_back();
    cards.insert(cards.end(), second.begin(), second.end());
    cards.push_back("1.");
    std::string text;
    for (const auto& c : cards) text += c + "\n";
    return parse_deck(text, "two.deck");
}

void expect_round_trip(const Deck& deck) {
    const std::string toml = convert_deck_to_toml(deck);
    CaseFile f;
    try {
        f = parse_case_toml(toml, "converted.toml");
    } catch (const InputError& e) {
        FAIL() << e.what() << "\n" << toml;
    }
    ASSERT_EQ(f.runs.size(), deck.runs.size());
    for (std::size_t r = 0; r < deck.runs.size(); ++r) {
        SCOPED_TRACE("run " + std::to_string(r + 1));
        expect_same_case(f.runs[r].input, deck.runs[r]);
        expect_same_options(f.runs[r].options, ModelOptions::listing_1973());
        EXPECT_TRUE(f.runs[r].switches.empty());
    }
}

TEST(Convert, EqualityHelperSeesOneUlpAndTheSignOfZero) {
    const Case a = sample_deck().runs[0];
    Case b = a;
    b.forebody.mass = std::nextafter(b.forebody.mass, 0.0);
    EXPECT_NONFATAL_FAILURE(expect_same_case(a, b), "forebody.mass");
    b = a;
    b.initial.range = -0.0;
    EXPECT_NONFATAL_FAILURE(expect_same_case(a, b), "initial.range");
    b = a;
    b.decelerator.aero.damping_moment.values[13] += 1e-9;
    EXPECT_NONFATAL_FAILURE(expect_same_case(a, b), "decelerator.aero.damping_moment.values[13]");
    b = a;
    b.titles.condition += " ";
    EXPECT_NONFATAL_FAILURE(expect_same_case(a, b), "titles.condition");
}

TEST(Convert, SampleDeckRoundTripsBitForBit) {
    const Deck deck = sample_deck();
    const std::string toml = convert_deck_to_toml(deck);
    EXPECT_NE(toml.find("equations = \"1973\""), std::string::npos);
    EXPECT_EQ(toml.find("[[runs]]"), std::string::npos) << "one run: no [[runs]]";
    expect_round_trip(deck);
}

TEST(Convert, TwoRunDeckRoundTripsBitForBit) {
    const Deck deck = two_run_deck();
    ASSERT_EQ(deck.runs.size(), 2u);
    const std::string toml = convert_deck_to_toml(deck);
    // Run 2 gives only what differs from run 1.
    const auto second = toml.find("[[runs]]", toml.find("[[runs]]") + 1);
    ASSERT_NE(second, std::string::npos) << toml;
    const std::string run2 = toml.substr(second);
    EXPECT_NE(run2.find("initial.altitude = 3000 "), std::string::npos) << run2;
    EXPECT_NE(run2.find("initial.pitch = \"85 deg\""), std::string::npos) << run2;
    EXPECT_NE(run2.find("run.step = 0.01 "), std::string::npos) << run2;
    EXPECT_NE(run2.find("titles.condition = \"SECOND RUN, 3000 M\""), std::string::npos) << run2;
    EXPECT_EQ(run2.find("\nforebody."), std::string::npos) << run2;
    EXPECT_EQ(run2.find("run.step_after_switch"), std::string::npos) << run2;
    expect_round_trip(deck);
}

// Every double of two runs perturbed to arbitrary mantissas (the tables too,
// differently in each run), angles included: degrees when they give the
// radians back, radians otherwise; the case stays physically valid.
TEST(Convert, PerturbedDecksRoundTripBitForBit) {
    std::mt19937_64 rng(20260101);
    std::uniform_real_distribution<double> u(-1e-6, 0.0);
    const auto jiggle = [&](double& v) { v *= 1 + u(rng); };
    const auto jiggle_all = [&](std::vector<double>& v) {
        for (double& x : v) jiggle(x);
    };
    for (int trial = 0; trial < 20; ++trial) {
        Deck deck = sample_deck();
        deck.runs.push_back(deck.runs[0]);
        for (Case& c : deck.runs) {
            for (double* p : {&c.forebody.mass,
                              &c.forebody.pitch_inertia,
                              &c.forebody.reference_area,
                              &c.forebody.reference_length,
                              &c.decelerator.mass,
                              &c.decelerator.reference_length,
                              &c.decelerator.confluence_offset_input,
                              &c.bridle.leg1_length,
                              &c.bridle.leg2_length,
                              &c.bridle.attach1_axial,
                              &c.bridle.attach2_axial,
                              &c.bridle.attach1_lateral,
                              &c.bridle.leg1_stiffness,
                              &c.suspension.line1_length,
                              &c.riser.length,
                              &c.riser.damping,
                              &c.reaction_control.rate_on,
                              &c.reaction_control.rate_off,
                              &c.reaction_control.valve_close_time,
                              &c.initial.altitude,
                              &c.initial.pitch,
                              &c.initial.speed,
                              &c.initial.flight_path,
                              &c.initial.decel_pitch,
                              &c.initial.decel_flight_path,
                              &c.run.step1,
                              &c.run.end_time})
                jiggle(*p);
            jiggle_all(c.decelerator.inflation.area);
            jiggle_all(c.decelerator.inflation.pitch_inertia);
            for (AeroTables* a : {&c.forebody.aero, &c.decelerator.aero}) {
                std::vector<double> alpha = a->axial.alpha;
                jiggle_all(alpha);
                for (Table2D* t : {&a->axial, &a->normal, &a->moment, &a->damping_moment}) {
                    t->alpha = alpha;
                    jiggle_all(t->values);
                }
            }
            jiggle_all(c.riser.spring_constant.y);
        }
        SCOPED_TRACE("trial " + std::to_string(trial));
        expect_round_trip(deck);
    }
}

TEST(Convert, ExamplesSampleTomlIsTheConvertedSampleDeck) {
    EXPECT_EQ(read_text(kExamples + "/sample.toml"), convert_deck_to_toml(sample_deck()))
        << "regenerate examples/sample.toml from examples/sample.deck";
}

TEST(Convert, EveryKeyCarriesItsFortranName) {
    const std::string toml = convert_deck_to_toml(sample_deck());
    for (const CaseKey& k : case_keys()) {
        const std::string comment = "# " + std::string(k.fortran) + " ";
        EXPECT_NE(toml.find(comment), std::string::npos) << k.path << ": no comment " << comment;
    }
    EXPECT_NE(toml.find("mass = 90482.2                              # M [kg] mass\n"),
              std::string::npos);
    EXPECT_NE(toml.find("pitch = \"90 deg\"                            # THE [deg]"),
              std::string::npos);
}

double read_back(const std::string& text) {
    const toml::table t = toml::parse("x = " + text);
    const toml::node* n = t.get("x");
    if (const auto* f = n->as_floating_point()) return f->get();
    if (const auto* i = n->as_integer()) return static_cast<double>(i->get());
    ADD_FAILURE() << text << " is not a TOML number";
    return 0;
}

TEST(TomlNumber, ShortestTextRoundTrips) {
    EXPECT_EQ(toml_number(0.1), "0.1");
    EXPECT_EQ(toml_number(5837561), "5837561");
    EXPECT_EQ(toml_number(-0.0), "-0.0");
    EXPECT_EQ(toml_number(0.0), "0");
    EXPECT_EQ(toml_number(1e20), "1e+20");
    EXPECT_EQ(toml_number(1e15), "1e+15");
    EXPECT_EQ(toml_number(123456789012345680000.0), "1.2345678901234568e+20");
    EXPECT_EQ(toml_number(std::numeric_limits<double>::infinity()), "inf");
    std::vector<double> values = {0.1,
                                  1.0 / 3,
                                  5e-324,
                                  2.2250738585072014e-308,
                                  std::numeric_limits<double>::max(),
                                  -std::numeric_limits<double>::max(),
                                  9007199254740993.0,
                                  123456789012345680000.0,
                                  999999999999999.9,
                                  -0.0,
                                  4.4482216152605};
    std::mt19937_64 rng(7);
    while (values.size() < 20000) {
        const double v = std::bit_cast<double>(rng());
        if (std::isfinite(v)) values.push_back(v);
    }
    for (const double v : values) {
        const std::string t = toml_number(v);
        ASSERT_EQ(bits(read_back(t)), bits(v)) << t;
        ASSERT_LE(t.size(), 24u) << t;
    }
}

TEST(TomlString, EscapesReadBack) {
    const std::string s = "A \"quoted\" \\ back\tslash\x01";
    const toml::table t = toml::parse("x = " + toml_string(s));
    EXPECT_EQ(t.get("x")->as_string()->get(), s);
    EXPECT_EQ(toml_string("SSPI(16)"), "\"SSPI(16)\"");
}

// write_case_toml(): a case file's run, written and read back, is the same
// run bit for bit: every input, the equations, the switches the file sets
// and its [integration] table.
void expect_run_round_trip(const CaseRun& run) {
    CaseTomlNotes notes;
    notes.header = {"a header line", ""};
    notes.inputs["decelerator.mass"] = {"a note on the mass"};
    notes.inputs["decelerator.inflation.area"] = {"a note on a table"};
    const std::string toml = write_case_toml(run, notes);
    CaseFile f;
    try {
        f = parse_case_toml(toml, "written.toml");
    } catch (const InputError& e) {
        FAIL() << e.what() << "\n" << toml;
    }
    ASSERT_EQ(f.runs.size(), 1u);
    const CaseRun& back = f.runs[0];
    expect_same_case(back.input, run.input);
    expect_same_options(back.options, run.options);
    EXPECT_EQ(back.switches, run.switches);
    const CaseIntegration &a = back.integration, &b = run.integration;
    EXPECT_EQ(a.method, b.method);
    EXPECT_EQ(a.rtol, b.rtol);
    EXPECT_EQ(a.atol, b.atol);
    EXPECT_EQ(a.max_step, b.max_step);
    EXPECT_EQ(a.rk4_stability, b.rk4_stability);
    EXPECT_EQ(a.max_evaluations, b.max_evaluations);
    EXPECT_EQ(toml.rfind("# a header line\n#\n", 0), 0u) << toml;
    EXPECT_NE(toml.find("# a note on the mass\nmass = "), std::string::npos) << toml;
    EXPECT_NE(toml.find("# a note on a table\n"), std::string::npos) << toml;
}

TEST(WriteCaseToml, TheExamplesRunsRoundTripBitForBit) {
    for (const char* name :
         {"sample_manual.toml", "gusty_reefed.toml", "sample_dispersion.toml", "sample.toml"}) {
        SCOPED_TRACE(name);
        const CaseFile f = read_case_file(kExamples + "/" + name);
        ASSERT_EQ(f.runs.size(), 1u);
        expect_run_round_trip(f.runs[0]);
    }
    // The gusty example sets switches; the dispersion example an [integration] table.
    EXPECT_FALSE(read_case_file(kExamples + "/gusty_reefed.toml").runs[0].switches.empty());
}

TEST(WriteCaseToml, EveryIntegrationKeyAndSwitchRoundTrips) {
    CaseRun run = read_case_file(kExamples + "/sample_manual.toml").runs[0];
    run.integration.method = IntegrationMethod::ros34pw2;
    run.integration.rtol = 1.0 / 3e4;
    run.integration.atol = 2.5e-5;
    run.integration.max_step = 0.1;
    run.integration.rk4_stability = IntegratorSettings::Rk4Stability::warn;
    run.integration.max_evaluations = 123456789;
    run.switches = {{"rcs", false}, {"legacy-constants", true}};  // in model_switches() order
    for (const auto& [name, value] : run.switches)
        ASSERT_FALSE(set_switch(run.options, name, value));
    expect_run_round_trip(run);
    run.options = ModelOptions::listing_1973();
    run.switches.clear();
    run.integration = {};
    expect_run_round_trip(run);
}

}  // namespace
}  // namespace paraload
