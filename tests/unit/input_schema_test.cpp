// The input schema (src/paraload/input/): one row per input drives the
// readers, the writer, validation, access by name and the documentation.
#include "paraload/input/schema.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "paraload/dynamics/model.hpp"
#include "paraload/input/access.hpp"
#include "paraload/input/validation.hpp"
#include "paraload/io/case/case_file.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "text_file.hpp"

namespace paraload {
namespace {

using paraload::test::read_text;

constexpr double kRad = std::numbers::pi / 180.0;
const std::string kData = PARALOAD_TEST_DATA;

Case sample() {
    return read_deck_file(kData + "/../examples/sample.deck").runs.front();
}

// The messages of validate_case() for `c`, one a line.
std::string problems_of(const Case& c) {
    std::string s;
    for (const auto& p : validate_case(c)) s += p.field + ": " + p.message + "\n";
    return s;
}

std::string refusal(auto&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "(accepted)";
}

std::string first_line(const std::string& s) {
    return s.substr(0, s.find('\n'));
}

TEST(InputSchema, EveryRowIsWholeAndUnique) {
    std::set<std::string_view> paths, names;
    std::size_t table_rows = 0;
    for (const InputRow& r : input_schema()) {
        SCOPED_TRACE(std::string(r.path));
        EXPECT_TRUE(paths.insert(r.path).second);
        EXPECT_EQ(find_input(r.path), &r);
        EXPECT_FALSE(section_of(r).empty());
        EXPECT_FALSE(r.doc.empty());
        EXPECT_FALSE(r.comment.empty());
        const InputAccess& a = r.access;
        const int set = (a.real != nullptr) + (a.integer != nullptr) + (a.text != nullptr) +
                        (a.column != nullptr) + (a.grid != nullptr) + (a.real_in != nullptr) +
                        (a.flag_in != nullptr) + (a.triggers_in != nullptr);
        EXPECT_EQ(set, 1);
        if (r.table != nullptr) {
            // A row of the opening's tables: not in a deck, reached by entry.
            ++table_rows;
            EXPECT_TRUE(r.fortran.empty());
            EXPECT_EQ(find_input_by_fortran(r.fortran), nullptr);
            EXPECT_TRUE(r.path.starts_with(std::string(r.table->path) +
                                           (r.table->repeated ? "[k]." : ".")));
            EXPECT_EQ(r.kind == InputKind::real, a.real_in != nullptr);
            EXPECT_EQ(r.kind == InputKind::flag, a.flag_in != nullptr);
            EXPECT_EQ(r.kind == InputKind::triggers, a.triggers_in != nullptr);
            if (r.kind == InputKind::real) {
                EXPECT_LT(r.low, r.high);
                EXPECT_FALSE(r.range_reason.empty());
            }
            continue;
        }
        EXPECT_TRUE(names.insert(r.fortran).second);
        EXPECT_EQ(find_input_by_fortran(r.fortran), &r);
        switch (r.kind) {
            case InputKind::text:
                EXPECT_NE(a.text, nullptr);
                break;
            case InputKind::real:
                EXPECT_NE(a.real, nullptr);
                break;
            case InputKind::integer:
                EXPECT_NE(a.integer, nullptr);
                break;
            case InputKind::column:
                EXPECT_NE(a.column, nullptr);
                break;
            case InputKind::grid:
                EXPECT_NE(a.grid, nullptr);
                break;
            case InputKind::flag:
            case InputKind::triggers:
                ADD_FAILURE() << "a flag or triggers row outside the opening's tables";
                break;
        }
        if (r.kind != InputKind::text) {
            EXPECT_LT(r.low, r.high);
            EXPECT_FALSE(r.range_reason.empty());
        }
        if (!r.abscissa.empty()) {
            EXPECT_NE(find_input(r.abscissa), nullptr);
        }
        if (r.deck.run_card == 0)
            EXPECT_GT(r.deck.order, 0);
        else
            EXPECT_GT(r.deck.field, 0);
    }
    EXPECT_EQ(deck_order().size() + table_rows, input_schema().size());
    EXPECT_GT(table_rows, 10u);
    // Every Case member is reached by exactly one row: set each row on a
    // copy and check no other row's value moved.
    const Case base = sample();
    for (const InputRow& r : input_schema()) {
        if (r.kind != InputKind::real || r.table != nullptr) continue;
        Case c = base;
        r.access.real(c) += 1;
        for (const InputRow& o : input_schema())
            if (&o != &r && o.kind == InputKind::real && o.table == nullptr) {
                EXPECT_EQ(o.access.real(c), o.access.real(const_cast<Case&>(base)))
                    << r.path << " moved " << o.path;
            }
    }
}

// docs/case-format.md's key tables are schema_markdown() (`paraload schema
// --markdown` prints it): a row not documented, or a documented key not in
// the schema, fails here.
TEST(InputSchema, DocsKeyTablesAreTheSchema) {
    const std::string doc = read_text(kData + "/../docs/case-format.md");
    const std::string begin = "<!-- schema:begin (paraload schema --markdown) -->\n";
    const std::string end = "<!-- schema:end -->";
    const auto b = doc.find(begin);
    const auto e = doc.find(end);
    ASSERT_NE(b, std::string::npos);
    ASSERT_NE(e, std::string::npos);
    EXPECT_EQ(doc.substr(b + begin.size(), e - b - begin.size()), "\n" + schema_markdown())
        << "regenerate with: paraload schema --markdown";
}

TEST(InputSchema, TheSampleIsValidAndInsideEveryRange) {
    EXPECT_EQ(problems_of(sample()), "");
}

// --- Access by name ----------------------------------------------------------

TEST(InputAccessByName, GetSetWithUnits) {
    Case c = sample();
    set_input(c, "decelerator.mass", "2500 kg");
    EXPECT_EQ(c.decelerator.mass, 2500);
    EXPECT_EQ(std::get<double>(get_input(c, "decelerator.mass")), 2500);
    set_input(c, "initial.pitch", "-60 deg");
    EXPECT_EQ(c.initial.pitch, -60 * kRad);
    set_input(c, "initial.pitch", "-1.047 rad");
    EXPECT_EQ(c.initial.pitch, -1.047);
    set_input(c, "initial.altitude", 5000.0);
    EXPECT_EQ(c.initial.altitude, 5000);
    set_input(c, "initial.altitude", "2 km");
    EXPECT_EQ(c.initial.altitude, 2000);
    set_input(c, "run.print_every", "3");
    EXPECT_EQ(c.run.print_every1, 3);
    set_input(c, "titles.header", "A RUN");
    EXPECT_EQ(c.titles.header, "A RUN");
    EXPECT_EQ(std::get<std::string>(get_input(c, "titles.header")), "A RUN");
    set_input(c, "decelerator.inflation.area", std::vector<double>(7, 100.0));
    EXPECT_EQ(c.decelerator.inflation.area, std::vector<double>(7, 100.0));
    // A grid axis reaches the body's four tables.
    const std::vector<double> mach{0, 5};
    set_input(c, "forebody.aero.mach", mach);
    EXPECT_EQ(c.forebody.aero.damping_moment.mach, mach);
    const auto rows = std::get<InputGrid>(get_input(c, "forebody.aero.axial"));
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[0].size(), c.forebody.aero.axial.alpha.size());
    EXPECT_EQ(problems_of(c), "");
}

TEST(InputAccessByName, ScaleWholeTables) {
    Case c = sample();
    const Case base = c;
    scale_input(c, "forebody.aero.axial", 1.5);
    for (std::size_t i = 0; i < c.forebody.aero.axial.values.size(); ++i)
        EXPECT_EQ(c.forebody.aero.axial.values[i], 1.5 * base.forebody.aero.axial.values[i]);
    scale_input(c, "decelerator.inflation.time", 0.5);
    EXPECT_EQ(c.decelerator.inflation.time[1], 0.5 * base.decelerator.inflation.time[1]);
    scale_input(c, "decelerator.inflation.area", 2);
    EXPECT_EQ(c.decelerator.inflation.area[3], 2 * base.decelerator.inflation.area[3]);
    scale_input(c, "riser.spring_constant.stiffness", 0.5);
    EXPECT_EQ(c.riser.spring_constant.y[0], 0.5 * base.riser.spring_constant.y[0]);
    EXPECT_EQ(problems_of(c), "");
    EXPECT_NO_THROW(build_model(c, ModelOptions::manual()));
}

TEST(InputAccessByName, RefusalsAreTheReadersMessagesAndLeaveTheCase) {
    Case c = sample();
    const Case base = c;
    EXPECT_EQ(refusal([&] { set_input(c, "decelerator.mass", "-3 kg"); }),
              ":field decelerator.mass: expected a number > 0, found -3");
    EXPECT_EQ(refusal([&] { set_input(c, "decelerator.mass", "3 m"); }),
              ":field decelerator.mass: expected a mass in kg, lbm or slug (such as \"6200 "
              "slug\"), found \"3 m\", which is a length");
    EXPECT_EQ(refusal([&] { set_input(c, "initial.altitude", 1e12); }),
              ":field initial.altitude: expected a number in [-5000, 700000] m (the 1962 U.S. "
              "Standard Atmosphere, from 5 km below sea level to 700 km), found 1e+12");
    EXPECT_EQ(first_line(refusal([&] { scale_input(c, "decelerator.inflation.time", -1); })),
              ":field decelerator.inflation.time[2]: expected abscissae in increasing order, "
              "found -2 after decelerator.inflation.time[1] = -0");
    EXPECT_EQ(refusal([&] { set_input(c, "decelerator.mas", 1.0); }),
              ":field decelerator.mas: expected the path of an input (`paraload schema` lists "
              "them), found \"decelerator.mas\"");
    EXPECT_EQ(refusal([&] {
                  set_input(c, "forebody.aero.axial", InputGrid{{1, 2}});
              }),
              ":field forebody.aero.axial: expected 2 rows (one per Mach number), found 1");
    EXPECT_EQ(refusal([&] { scale_input(c, "titles.header", 2); }),
              ":field titles.header: expected an input of numbers to scale (a real, a column or "
              "a table), found a text input");
    EXPECT_EQ(problems_of(c), "");
    EXPECT_EQ(c.decelerator.mass, base.decelerator.mass);
    EXPECT_EQ(c.decelerator.inflation.time, base.decelerator.inflation.time);
}

// --- Validation in the core ----------------------------------------------------

TEST(BuildModel, RefusesACaseThatWouldNotValidate) {
    Case c = sample();
    c.riser.spring_constant = {};  // build_model read .front() of it
    c.origin.file = "x.deck";
    try {
        build_model(c, ModelOptions::manual());
        FAIL() << "built";
    } catch (const InputError& e) {
        ASSERT_FALSE(e.problems().empty());
        EXPECT_EQ(e.problems().front().field, "TTENS");
        EXPECT_EQ(e.problems().front().file, "x.deck");
        EXPECT_EQ(e.problems().front().message, "expected at least one point, found none");
    }
    EXPECT_NO_THROW(build_model(sample(), ModelOptions::manual()));
}

// --- Ranges (issue 12: absurd inputs accepted) ---------------------------------

struct Absurd {
    const char* what;
    void (*set)(Case&);
    const char* field;
    const char* message;
};

TEST(InputRanges, AbsurdInputsAreRefusedWithTheLimitNamed) {
    const Absurd cases[] = {
        {"altitude 1e12 m", [](Case& c) { c.initial.altitude = 1e12; }, "Z",
         "expected a number in [-5000, 700000] m (the 1962 U.S. Standard Atmosphere, from 5 km "
         "below sea level to 700 km), found 1e+12"},
        {"gust 1e6 m/s",
         [](Case& c) {
             c.gust.y = {0, 1e6};
         },
         "VVG(2)",
         "expected a number in [-200, 200] m/s (within 200 m/s: above any wind measured (113 "
         "m/s)), found 1000000"},
        {"speed 1e5 m/s", [](Case& c) { c.initial.speed = 1e5; }, "V",
         "expected a number in [0, 12000] m/s (at most 12 km/s, above the Earth's escape speed), "
         "found 100000"},
        {"a 1e-6 kg canopy", [](Case& c) { c.decelerator.mass = 1e-6; }, "MP",
         "expected a number in [0.001, 1e7] kg (from a gram to 10 000 t (a Saturn V is 2900 "
         "t)), found 1e-06"},
        {"K = 1e13 N/m", [](Case& c) { c.bridle.leg1_stiffness = 1e13; }, "KH1",
         "expected a number > 0, ≤ 1e12 N/m (at most 1e12 N/m (a steel bar 1 m² in section and "
         "20 cm long)), found 1e+13"},
        {"pitch 1e10 deg", [](Case& c) { c.initial.pitch = 1e10 * kRad; }, "THE",
         "expected a number in [-360, 360] deg (one turn either way), found 10000000000"},
        {"pitch rate 1e5 deg/s", [](Case& c) { c.initial.decel_pitch_rate = 1e5 * kRad; }, "THEPD",
         "expected a number in [-3600, 3600] deg/s (ten turns a second either way), found "
         "100000"},
        {"inflation after the start", [](Case& c) { c.decelerator.inflation.time[0] = 0.5; },
         "TTI(1)",
         "expected TTI(1) ≤ T = 0 s (the inflation schedule must cover the start of the run), "
         "found 0.5"},
        {"negative TDTC", [](Case& c) { c.run.step_switch_time = -1; }, "TDTC",
         "expected a number ≥ 0, found -1"},
        {"end altitude above the start", [](Case& c) { c.run.end_altitude = 7000; }, "HHH",
         "expected HHH < Z = 6096 m (the end altitude below the start: the run would end at "
         "once), found 7000"},
        {"step longer than the run", [](Case& c) { c.run.step1 = 100; }, "DT1",
         "expected DT1 ≤ TTT - T = 14 s (the integration step under rk4, the print spacing "
         "under dopri5 and ros34pw2: no longer than the run), found 100"},
        {"riser mode too fast",
         [](Case& c) {
             c.riser.spring_constant.y = {1e12, 1e12};
             c.decelerator.mass = 0.01;
             c.decelerator.inflation.added_mass.assign(c.decelerator.inflation.time.size(), 0.0);
         },
         "KKS,MP",
         "expected a riser spring-mass period 2 pi/omega ≥ 1e-06 s, with omega = sqrt(K (1/M + "
         "1/(MP + min MMA))) for the stiffest spring KKS = 1e+12 N/m and the lightest "
         "decelerator 0.01 kg, found 6.28318495997e-07 s (no integrator can step through that "
         "mode: a softer riser or heavier bodies)"},
    };
    for (const Absurd& a : cases) {
        SCOPED_TRACE(a.what);
        Case c = sample();
        a.set(c);
        EXPECT_EQ(problems_of(c), std::string(a.field) + ": " + a.message + "\n");
        EXPECT_THROW(build_model(c, ModelOptions::manual()), InputError);
    }
}

// Every row's range is checked, by both names: a value past either limit of
// any input is refused naming the input and the limit.
TEST(InputRanges, EveryRowsLimitsAreChecked) {
    const Case base = sample();
    int checked = 0;
    for (const InputRow& r : input_schema()) {
        if (r.kind == InputKind::text || r.kind == InputKind::integer) continue;
        if (r.path.ends_with(".aero.alpha")) continue;  // its own message, tested elsewhere
        if (r.table != nullptr) continue;               // the opening's: opening_schema_test.cpp
        const double max = std::numeric_limits<double>::max();
        for (const double bad : {r.high == max ? 0.0 : r.high * 2 + 1,
                                 r.low == -max || r.low <= 0 ? 0.0 : r.low / 2}) {
            if (bad == 0.0) continue;
            SCOPED_TRACE(std::string(r.path) + " = " + std::to_string(bad));
            Case c = base;
            std::string field(r.fortran);
            switch (r.kind) {
                case InputKind::real:
                    r.access.real(c) = bad;
                    break;
                case InputKind::column: {
                    auto& v = r.access.column(c);
                    // The last point: an abscissa stays increasing.
                    v.back() = bad > 0 ? bad : -bad;
                    if (r.access.after_set) r.access.after_set(c);
                    field += "(" + std::to_string(v.size()) + ")";
                    break;
                }
                case InputKind::grid:
                    r.access.grid(c).values[0] = bad;
                    field += "(1,1)";
                    break;
                default:
                    break;
            }
            const auto problems = validate_case(c);
            const bool named = std::any_of(problems.begin(), problems.end(), [&](const auto& p) {
                return p.field == field && p.message.find(range_text(r)) != std::string::npos;
            });
            EXPECT_TRUE(named) << problems_of(c);
            const std::string by_path = refusal([&] {
                if (auto e = check_input(c, r); !e.empty()) throw InputError(e);
            });
            EXPECT_NE(by_path.find(std::string(r.path)), std::string::npos) << by_path;
            ++checked;
        }
    }
    EXPECT_GT(checked, 60);
}

// --- Messages (issue 12: message floods) ---------------------------------------

TEST(InputMessages, AtMostFiftyThenHowManyMore) {
    std::vector<InputProblem> many(120, InputProblem{"f", "card 1", "X", "bad"});
    const InputError e(many);
    ASSERT_EQ(e.problems().size(), kMaxReportedProblems + 1);
    EXPECT_EQ(e.problems().back().message, "and 70 more problems");
}

TEST(InputMessages, HugeTextIsClipped) {
    EXPECT_EQ(clip("short"), "short");
    const std::string huge(1000, 'x');
    EXPECT_EQ(clip(huge), std::string(40, 'x') + "…");
    // Never a byte of a UTF-8 character.
    std::string degrees;
    for (int i = 0; i < 50; ++i) degrees += "°";
    std::string forty;
    for (int i = 0; i < 40; ++i) forty += "°";
    EXPECT_EQ(clip(degrees), forty + "…");
}

TEST(InputMessages, BothReadersCapTheirMessages) {
    // A deck whose every coefficient card is bad: 136 problems.
    std::string deck = read_text(kData + "/validation/data/sample.deck");
    std::vector<std::string> cards;
    for (std::size_t start = 0; start < deck.size();) {
        const auto end = deck.find('\n', start);
        cards.push_back(deck.substr(start, end - start));
        start = end == std::string::npos ? deck.size() : end + 1;
    }
    for (std::size_t i = 13; i < 149; ++i) cards[i].replace(0, 10, "       bad");
    std::string flood;
    for (const auto& c : cards) flood += c + "\n";
    try {
        parse_deck(flood, "flood.deck");
        FAIL() << "accepted";
    } catch (const InputError& e) {
        ASSERT_EQ(e.problems().size(), kMaxReportedProblems + 1);
        EXPECT_EQ(e.problems().back().to_string(), "flood.deck: and 86 more problems");
    }
    // A case file of 200 unknown keys.
    std::string toml;
    for (int i = 0; i < 200; ++i) toml += "junk" + std::to_string(i) + " = 1\n";
    toml += read_text(kData + "/../examples/sample_manual.toml");
    try {
        parse_case_toml(toml, "flood.toml");
        FAIL() << "accepted";
    } catch (const InputError& e) {
        ASSERT_EQ(e.problems().size(), kMaxReportedProblems + 1);
        EXPECT_EQ(e.problems().back().message, "and 150 more problems");
    }
}

TEST(InputMessages, AHugeKeyOrValueIsNotEchoedWhole) {
    const std::string manual = read_text(kData + "/../examples/sample_manual.toml");
    const std::string key(5000, 'k');
    const std::string got = refusal([&] { parse_case_toml(key + " = 1\n" + manual, "k.toml"); });
    EXPECT_LT(got.size(), 600u) << got;
    EXPECT_NE(got.find(std::string(40, 'k') + "…"), std::string::npos) << got;
    std::string text = manual;
    const std::string value = "\"" + std::string(5000, '9') + " m\"";
    text.replace(text.find("\"13 ft\""), 7, value);
    const std::string got2 = refusal([&] { parse_case_toml(text, "v.toml"); });
    EXPECT_LT(got2.size(), 400u) << got2;
}

// --- Angles without units (issue 12) --------------------------------------------

TEST(CaseFileAngles, ABareNumberIsRefusedWithBothSpellings) {
    const std::string manual = read_text(kData + "/../examples/sample_manual.toml");
    std::string text = manual;
    text.replace(text.find("pitch = \"90 deg\""), 16, "pitch = -60");
    EXPECT_EQ(refusal([&] { parse_case_toml(text, "a.toml"); }),
              "a.toml:line 104: initial.pitch: expected an angle with its unit (such as \"-60 "
              "deg\" or \"-1.047 rad\"), found the bare number -60");
    text = manual;
    text.replace(text.find("rate_on = \"9 deg/s\""), 19, "rate_on = 9");
    EXPECT_EQ(first_line(refusal([&] { parse_case_toml(text, "a.toml"); })),
              "a.toml:line 96: reaction_control.rate_on: expected an angular rate with its unit "
              "(such as \"9 deg/s\" or \"0.1571 rad/s\"), found the bare number 9");
    text = manual;
    text.replace(text.find("alpha_unit = \"deg\"\n"), 19, "");
    EXPECT_EQ(refusal([&] { parse_case_toml(text, "a.toml"); }),
              "a.toml:line 33: forebody.aero.alpha[1]: expected an angle with its unit (such as "
              "\"0 deg\" or \"0 rad\"), found the bare number 0 (or give the array's unit "
              "beside it: alpha_unit = \"deg\")");
    // With units, every spelling reads.
    text = manual;
    text.replace(text.find("pitch = \"90 deg\""), 16, "pitch = \"90°\"");
    text.replace(text.find("altitude = \"20000 ft\""), 21, "altitude = \"6.096 km\"");
    const CaseFile f = parse_case_toml(text, "a.toml");
    EXPECT_EQ(f.runs.at(0).input.initial.pitch, 90 * kRad);
    EXPECT_EQ(f.runs.at(0).input.initial.altitude, 6.096 * 1000);
}

}  // namespace
}  // namespace paraload
