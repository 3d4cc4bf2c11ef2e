#include "paraload/io/deck/deck_reader.hpp"

#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace paraload {
namespace {

constexpr double kRad = std::numbers::pi / 180.0;
const std::string kSamplePath = std::string(PARALOAD_TEST_DATA) + "/validation/data/sample.deck";

std::string sample_text() {
    std::ifstream in(kSamplePath, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The sample deck as 161 cards (without line endings).
std::vector<std::string> sample_cards() {
    std::vector<std::string> cards;
    std::istringstream in(sample_text());
    for (std::string line; std::getline(in, line);) cards.push_back(line);
    return cards;
}

std::string join(const std::vector<std::string>& cards, const std::string& eol = "\n") {
    std::string s;
    for (const auto& c : cards) s += c + eol;
    return s;
}

// Replaces field `k` (1-based) of card `n` (1-based) with a 10-column text.
void set_field(std::vector<std::string>& cards, int n, int k, const std::string& text) {
    ASSERT_EQ(text.size(), 10u);
    std::string& card = cards.at(static_cast<std::size_t>(n) - 1);
    if (card.size() < 80) card.resize(80, ' ');
    card.replace(static_cast<std::size_t>(k - 1) * 10, 10, text);
}

// Sample deck with its case part repeated: run 2 has Z = 3000 m.
std::vector<std::string> two_run_cards() {
    auto cards = sample_cards();
    std::vector<std::string> second(cards.begin() + 149, cards.begin() + 160);
    cards.pop_back();  // the end card
    cards.insert(cards.end(), second.begin(), second.end());
    cards.push_back("1.");
    set_field(cards, 161, 2, "     3000.");
    return cards;
}

std::string message_of(const std::string& text, const std::string& name = "t.deck") {
    try {
        parse_deck(text, name);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(accepted)";
}

TEST(DeckReader, SampleDeckParsesToOneRun) {
    const Deck deck = parse_deck(sample_text(), "sample.deck");
    EXPECT_EQ(deck.file, "sample.deck");
    ASSERT_EQ(deck.runs.size(), 1u);
    const Case& c = deck.runs[0];

    EXPECT_EQ(c.titles.atmosphere, "STANDARD EARTH ATMOSPHERE");
    EXPECT_EQ(c.titles.time_title, "MAIN PARACHUTE INFLATION TIME, TTI(16)");
    EXPECT_EQ(c.titles.area_title, "MAIN PARACHUTE DRAG AREA, SSPI(16)");
    EXPECT_EQ(c.titles.header,
              "MAIN PAR. DEPLOY THRU 1ST STAGE OF REEFING, ALT=6096M, VEL=187.5M/S, GAM=-76 DEG");
    EXPECT_EQ(c.titles.condition,
              "SPACE SHUTTLE BOOSTER, MAIN PARACHUTE DEPLOYMENT THROUGH 1ST STAGE OF REEFING");

    // Common part: table lengths and values.
    const auto& inf = c.decelerator.inflation;
    EXPECT_EQ(inf.time, (std::vector<double>{0, 2, 10, 14, 30, 38, 1000}));
    EXPECT_EQ(inf.area.size(), 7u);
    EXPECT_EQ(inf.area[2], 371.612);
    EXPECT_EQ(inf.area[6], 3307.347);
    EXPECT_EQ(inf.added_mass[3], 2919);
    EXPECT_EQ(inf.pitch_inertia, std::vector<double>(7, 566732.76));
    EXPECT_EQ(c.gust.x, (std::vector<double>{0, 1000}));
    EXPECT_EQ(c.gust.y, (std::vector<double>{0, 0}));

    const auto& ca = c.forebody.aero.axial;
    EXPECT_EQ(ca.mach, (std::vector<double>{0, 10}));
    ASSERT_EQ(ca.alpha.size(), 7u);
    EXPECT_DOUBLE_EQ(ca.alpha[1], std::numbers::pi / 4);  // 45 deg
    EXPECT_DOUBLE_EQ(ca.alpha[2], 80 * kRad);
    EXPECT_DOUBLE_EQ(ca.alpha[6], std::numbers::pi);  // 180 deg
    ASSERT_EQ(ca.values.size(), 14u);
    EXPECT_EQ(ca.values[0 * 7 + 0], 4.85);                     // CCA(1,1)
    EXPECT_EQ(ca.values[1 * 7 + 6], -0.55);                    // CCA(2,7)
    EXPECT_EQ(c.forebody.aero.moment.values[1 * 7 + 5], 1.3);  // CCM(2,6)
    EXPECT_EQ(c.forebody.aero.damping_moment.values, std::vector<double>(14, 0.0));
    const auto& dec = c.decelerator.aero;
    EXPECT_EQ(dec.normal.mach, (std::vector<double>{0, 10}));
    EXPECT_DOUBLE_EQ(dec.normal.alpha[1], 10 * kRad);
    EXPECT_EQ(dec.normal.values[1], 0.069);     // CCNP(1,2)
    EXPECT_EQ(dec.moment.values[7 + 1], -0.1);  // CCMP(2,2)
    EXPECT_EQ(dec.damping_moment.values, std::vector<double>(14, -0.1));
    EXPECT_EQ(c.riser.spring_constant.x, (std::vector<double>{0, 44482216.2}));
    EXPECT_EQ(c.riser.spring_constant.y, (std::vector<double>{437817.1, 437817.1}));

    // Case part, with degrees converted.
    EXPECT_EQ(c.initial.range, 0);
    EXPECT_EQ(c.initial.altitude, 6096);
    EXPECT_DOUBLE_EQ(c.initial.pitch, std::numbers::pi / 2);
    EXPECT_EQ(c.initial.speed, 187.452);
    EXPECT_DOUBLE_EQ(c.initial.flight_path, -76 * kRad);
    EXPECT_DOUBLE_EQ(c.initial.decel_pitch, -76 * kRad);
    EXPECT_EQ(c.initial.decel_speed, 187.452);
    EXPECT_EQ(c.run.end_altitude, 0);
    EXPECT_DOUBLE_EQ(c.reaction_control.rate_on, 9 * kRad);
    EXPECT_DOUBLE_EQ(c.reaction_control.rate_off, 8 * kRad);
    EXPECT_EQ(c.reaction_control.valve_close_time, 0.01);
    EXPECT_EQ(c.decelerator.confluence_offset_input, 68.115);
    EXPECT_EQ(c.forebody.reference_area, 12.3561);
    EXPECT_EQ(c.forebody.reference_length, 3.9624);
    EXPECT_EQ(c.forebody.mass, 90482.2);
    EXPECT_EQ(c.forebody.pitch_inertia, 24404760);
    EXPECT_EQ(c.riser.length, 15.24);
    EXPECT_EQ(c.riser.damping, 875.63);
    EXPECT_EQ(c.decelerator.reference_length, 46.025);
    EXPECT_EQ(c.decelerator.mass, 2262.055);
    EXPECT_EQ(c.decelerator.inflation_duration, 2);
    EXPECT_EQ(c.run.step1, 0.025);
    EXPECT_EQ(c.run.print_every1, 2);
    EXPECT_EQ(c.run.print_every2, 2);
    EXPECT_EQ(c.run.step_switch_time, 14);
    EXPECT_EQ(c.run.end_time, 14);
    EXPECT_EQ(c.bridle.leg1_length, 36.576);
    EXPECT_EQ(c.bridle.attach1_axial, -12.192);
    EXPECT_EQ(c.bridle.attach2_lateral, 1.98118);
    EXPECT_EQ(c.suspension.line1_length, 69.7992);
    EXPECT_EQ(c.suspension.skirt_span, 30.48);
    EXPECT_EQ(c.bridle.leg1_stiffness, 1459390);
    EXPECT_EQ(c.bridle.leg2_stiffness, 5837561);

    EXPECT_EQ(c.origin.file, "sample.deck");
    EXPECT_EQ(c.origin.run_number, 1);
    EXPECT_EQ(c.origin.first_card, 150);
}

TEST(DeckReader, ReadsFileAndNamesItAsPassed) {
    const Deck deck = read_deck_file(kSamplePath);
    EXPECT_EQ(deck.file, kSamplePath);
    ASSERT_EQ(deck.runs.size(), 1u);
    EXPECT_EQ(deck.runs[0].origin.file, kSamplePath);
}

TEST(DeckReader, MissingFileIsInputError) {
    try {
        read_deck_file("/nonexistent/dir/x.deck");
        FAIL() << "accepted a missing file";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(),
                     "/nonexistent/dir/x.deck: expected a readable deck file, found that it "
                     "cannot be opened (No such file or directory)");
        ASSERT_EQ(e.problems().size(), 1u);
        EXPECT_EQ(e.problems()[0].file, "/nonexistent/dir/x.deck");
    }
}

TEST(DeckReader, TwoRunsGiveTwoCompleteCases) {
    const Deck deck = parse_deck(join(two_run_cards()), "two.deck");
    ASSERT_EQ(deck.runs.size(), 2u);
    const Case& a = deck.runs[0];
    const Case& b = deck.runs[1];
    EXPECT_EQ(a.origin.run_number, 1);
    EXPECT_EQ(a.origin.first_card, 150);
    EXPECT_EQ(b.origin.run_number, 2);
    EXPECT_EQ(b.origin.first_card, 161);
    EXPECT_EQ(b.origin.file, "two.deck");
    EXPECT_EQ(a.initial.altitude, 6096);
    EXPECT_EQ(b.initial.altitude, 3000);
    // The second run reuses the common part.
    EXPECT_EQ(b.decelerator.inflation.time.size(), 7u);
    EXPECT_EQ(b.forebody.aero.axial.values, a.forebody.aero.axial.values);
    EXPECT_EQ(b.decelerator.aero.damping_moment.values, a.decelerator.aero.damping_moment.values);
    EXPECT_EQ(b.riser.spring_constant.y, a.riser.spring_constant.y);
    EXPECT_EQ(b.titles.atmosphere, "STANDARD EARTH ATMOSPHERE");
    EXPECT_EQ(b.titles.header, a.titles.header);
    EXPECT_EQ(b.bridle.leg2_stiffness, 5837561);
}

TEST(DeckReader, CrlfLineEndings) {
    const Deck lf = parse_deck(sample_text(), "s.deck");
    const Deck crlf = parse_deck(join(sample_cards(), "\r\n"), "s.deck");
    ASSERT_EQ(crlf.runs.size(), 1u);
    const Case& c = crlf.runs[0];
    EXPECT_EQ(c.titles.header, lf.runs[0].titles.header);
    EXPECT_EQ(c.titles.condition.back(), 'G');
    EXPECT_EQ(c.bridle.leg2_stiffness, 5837561);  // last field of a card
    EXPECT_EQ(c.decelerator.inflation.time, lf.runs[0].decelerator.inflation.time);
}

TEST(DeckReader, ShortCardsArePaddedWithBlanks) {
    auto cards = sample_cards();
    cards[13] = "        0.       10.";  // AAM, 20 columns
    cards[160] = "1.";
    cards[152] = "    68.115";  // APBAR only: XBAR, ZBAR blank = 0
    cards[10] = "";             // IIYP(9)-IIYP(16): an empty card is all blanks
    std::string text = join(cards);
    text.pop_back();  // no newline after the end card
    const Deck deck = parse_deck(text, "short.deck");
    ASSERT_EQ(deck.runs.size(), 1u);
    const Case& c = deck.runs[0];
    EXPECT_EQ(c.forebody.aero.axial.mach, (std::vector<double>{0, 10}));
    EXPECT_EQ(c.decelerator.confluence_offset_input, 68.115);
    EXPECT_EQ(c.forebody.cg_axial, 0);
    EXPECT_EQ(c.forebody.cg_lateral, 0);
    EXPECT_EQ(c.decelerator.inflation.pitch_inertia.size(), 7u);
}

TEST(DeckReader, EndCardForms) {
    auto cards = sample_cards();
    cards[160] = "        1.";  // right-justified
    cards.push_back("");        // blank cards after the end card are ignored
    cards.push_back("   ");
    EXPECT_EQ(parse_deck(join(cards), "e.deck").runs.size(), 1u);
    cards[160] = "       1.0";
    EXPECT_EQ(parse_deck(join(cards), "e.deck").runs.size(), 1u);
}

TEST(DeckReader, SinglePointTablesAreConstants) {
    auto cards = sample_cards();
    set_field(cards, 12, 2, "        0.");   // TTG = 0 only
    set_field(cards, 148, 2, "        0.");  // TTENS = 0 only
    set_field(cards, 149, 2, "        0.");
    const Case c = parse_deck(join(cards), "p.deck").runs.at(0);
    EXPECT_EQ(c.gust.x, std::vector<double>{0});
    EXPECT_EQ(c.gust.y, std::vector<double>{0});
    EXPECT_EQ(c.riser.spring_constant.x, std::vector<double>{0});
    EXPECT_EQ(c.riser.spring_constant.y, std::vector<double>{437817.1});
}

TEST(DeckReader, FieldErrorsAreAllCollected) {
    auto cards = sample_cards();
    set_field(cards, 6, 2, "   371,612");
    set_field(cards, 156, 2, "     0.O25");
    try {
        parse_deck(join(cards), "f.deck");
        FAIL() << "accepted";
    } catch (const InputError& e) {
        ASSERT_EQ(e.problems().size(), 2u) << e.what();
        EXPECT_EQ(e.problems()[0].location, "card 6");
        EXPECT_EQ(e.problems()[0].field, "SSPI(2)");
        EXPECT_EQ(e.problems()[1].file, "f.deck");
        EXPECT_EQ(e.problems()[1].location, "card 156");
        EXPECT_EQ(e.problems()[1].field, "DT1");
        EXPECT_EQ(e.problems()[1].message,
                  "expected a number (F10.0, columns 11-20), found \"     0.O25\": the character "
                  "'O', which is not part of a number");
    }
}

TEST(DeckReader, FieldErrorThenMissingCard) {
    auto cards = sample_cards();
    set_field(cards, 150, 2, "     6O96.");
    cards.resize(152);
    EXPECT_EQ(message_of(join(cards)),
              "t.deck:card 150:field Z: expected a number (F10.0, columns 11-20), found "
              "\"     6O96.\": the character 'O', which is not part of a number\n"
              "t.deck:card 153: expected APBAR,XBAR,ZBAR, found end of file");
}

TEST(DeckReader, ValueErrorsOfEveryRunAreCollected) {
    auto cards = two_run_cards();
    set_field(cards, 156, 2, "        0.");  // run 1 DT1
    set_field(cards, 165, 3, "        0.");  // run 2 M
    EXPECT_EQ(message_of(join(cards)),
              "t.deck:card 156:field DT1: expected a number > 0, found 0\n"
              "t.deck:card 165:field M: expected a number > 0, found 0");
}

TEST(DeckReader, CommonPartProblemIsReportedOnce) {
    auto cards = two_run_cards();
    set_field(cards, 149, 1, " -437817.1");
    EXPECT_EQ(message_of(join(cards)),
              "t.deck:card 149:field KKS(1): expected a number > 0, found -437817.1");
}

TEST(DeckReader, SecondRunCardNumbersInMessages) {
    auto cards = two_run_cards();
    set_field(cards, 168, 1, "       10.");  // run 2 LH1: no triangle
    EXPECT_EQ(message_of(join(cards)),
              "t.deck:card 168:field LH1,LH2: expected LH1 + LH2 > DL and |LH1 - LH2| < DL, with "
              "DL = 36.576 the distance between the attach points, found LH1 = 10, LH2 = 6.096 "
              "(bridle legs cannot form a triangle with the attach points)");
}

TEST(DeckReader, SecondRunTruncated) {
    auto cards = two_run_cards();
    cards.resize(165);
    EXPECT_EQ(message_of(join(cards)),
              "t.deck:card 166: expected DP,MP,IYP,DTI,TI, found end of file");
}

}  // namespace
}  // namespace paraload
