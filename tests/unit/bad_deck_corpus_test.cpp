// Every file of tests/bad_decks/ is a copy of the sample deck with one fault;
// each must be refused with exactly the message listed here (the file name as
// passed, the card, the field, what was expected and what was found).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "paraload/io/deck/deck_reader.hpp"

namespace paraload {
namespace {

const std::string kDir = std::string(PARALOAD_TEST_DATA) + "/bad_decks";

// File -> message after "PATH:".
const std::map<std::string, std::string>& expected_messages() {
    static const std::map<std::string, std::string> m = {
        {"aalpe_over_180.deck",
         "card 16:field AALPE(7): expected an angle of attack in [0, 180] degrees, found 190"},
        {"ambiguous_integer.deck",
         "card 156:field DTP1: expected a number (F10.0, columns 31-40), found \"2         \": "
         "digits without a decimal point followed by blanks (FORTRAN IV read the trailing blanks "
         "as zeros: 2000000000): right-justify the number or write \"2.\""},
        {"bridle_no_triangle.deck",
         "card 157:field LH1,LH2: expected LH1 + LH2 > DL and |LH1 - LH2| < DL, with DL = 36.576 "
         "the distance between the attach points, found LH1 = 10, LH2 = 6.096 (bridle legs cannot "
         "form a triangle with the attach points)"},
        {"bridle_orientation.deck",
         "card 157:field A1BAR,A2BAR,B1BAR,B2BAR: expected the body-axes origin to the right of "
         "the line from attach point 1 (24.384, 1.98118) to attach point 2 (-12.192, 1.98118) "
         "(manual Figure 6), found it on the left; swap the attach points"},
        {"card_after_end.deck",
         "card 162: expected end of file after the end card (card 161), found a non-blank card "
         "(the 1973 program stops reading at the end card)"},
        {"card_longer_than_80.deck",
         "card 153: expected at most 80 columns, found 91 columns (the card is longer than 80 "
         "columns)"},
        {"cca_outside_block.deck",
         "card 24:field CCA(3,1): expected 0 outside the table's used block of 2 Mach numbers "
         "(AAM) x 7 angles of attack (AALPE), found 4.85"},
        {"dt1_longer_than_run.deck",
         "card 156:field DT1: expected DT1 ≤ TTT - T = 14 s (the integration step under rk4, the "
         "print spacing under dopri5 and ros34pw2: no longer than the run), found 100"},
        {"dt1_zero.deck", "card 156:field DT1: expected a number > 0, found 0"},
        {"hhh_above_z.deck",
         "card 150:field HHH: expected HHH < Z = 6096 m (the end altitude below the start: the run "
         "would end at once), found 7000"},
        {"tdtc_negative.deck", "card 156:field TDTC: expected a number ≥ 0, found -1"},
        {"the_1e10_deg.deck",
         "card 150:field THE: expected a number in [-360, 360] deg (one turn either way), found "
         "10000000000"},
        {"vvg_too_strong.deck",
         "card 13:field VVG(2): expected a number in [-200, 200] m/s (within 200 m/s: above any "
         "wind measured (113 m/s)), found 1000000"},
        {"z_above_atmosphere.deck",
         "card 150:field Z: expected a number in [-5000, 700000] m (the 1962 U.S. Standard "
         "Atmosphere, from 5 km below sea level to 700 km), found 1e+12"},
        {"dtp1_fraction.deck",
         "card 156:field DTP1: expected a whole number of steps ≥ 1, found 2.5"},
        {"embedded_blank.deck",
         "card 158:field KH1: expected a number (F10.0, columns 31-40), found \" 1459 390.\": a "
         "blank between non-blank characters (FORTRAN IV read blanks as zeros): remove the blank"},
        {"empty.deck",
         "card 1: expected ATMOS (text card: the atmosphere's name), found an empty file"},
        {"end_card_with_values.deck",
         "card 161:field X: expected the end card (1. in columns 1-2, the rest blank) or a run's X "
         "other than 1, found X = 1 with \"    6096.\" after it (the 1973 program ends the deck at "
         "any card whose X is 1)"},
        {"exponent_without_digits.deck",
         "card 155:field DP: expected a number (F10.0, columns 1-10), found \"  46.025E+\": an "
         "exponent without digits"},
        {"iy_cg_offset.deck",
         "card 154:field IY: expected IY > M*(XBAR^2 + ZBAR^2) = 36192880 (IY is about the "
         "body-axes origin, not the c.g.; otherwise the forebody's mass matrix is singular), found "
         "24404760"},
        {"letter_in_field.deck",
         "card 156:field DT1: expected a number (F10.0, columns 11-20), found \"     0.O25\": the "
         "character 'O', which is not part of a number"},
        {"mass_zero.deck", "card 154:field M: expected a number > 0, found 0"},
        {"negative_kh1.deck", "card 158:field KH1: expected a number > 0, found -1459390"},
        {"no_end_card.deck",
         "card 161: expected the next run's X,Z,THE,THED,V,GAM,HHH card or the end card (1. in "
         "columns 1-2), found end of file (the deck has no end card)"},
        {"no_runs.deck",
         "card 150: expected the first run's X,Z,THE,THED,V,GAM,HHH card, found the end card (the "
         "deck has no run)"},
        {"nonzero_padding.deck",
         "card 5:field TTI(11): expected zeros after the table's last point TTI(7) = 1000, found 5 "
         "(abscissae out of order)"},
        {"sspi_past_end.deck",
         "card 6:field SSPI(8): expected 0 beyond the table's last abscissa TTI(7) = 1000, found "
         "3307.347 (value beyond the table's last abscissa)"},
        {"suspension_no_triangle.deck",
         "card 158:field LS1,LS2: expected LS1 + LS2 > DLP and |LS1 - LS2| < DLP = 200, found LS1 "
         "= 69.7992, LS2 = 69.7992 (suspension lines cannot form a triangle with the skirt span)"},
        {"tab_in_card.deck",
         "card 152: expected blanks, found a tab in column 11 (cards have fixed columns: replace "
         "the tab with blanks)"},
        {"thedu_below_thedl.deck",
         "card 152:field THEDU: expected THEDU ≥ THEDL = 8 deg/s, found 7 deg/s (the thruster "
         "would turn off above the rate that turns it on)"},
        {"truncated_after_common.deck",
         "card 150: expected X,Z,THE,THED,V,GAM,HHH (the first run's initial conditions), found "
         "end of file"},
        {"truncated_before_cont.deck",
         "card 160: expected CONT (text card: condition title of the run), found end of file"},
        {"truncated_in_case.deck",
         "card 157: expected LH1,LH2,A1BAR,A2BAR,B1BAR,B2BAR, found end of file"},
        {"truncated_in_tables.deck", "card 31: expected CCA(6,9)-CCA(6,16), found end of file"},
        {"tti_out_of_order.deck",
         "card 4:field TTI(4): expected a value greater than TTI(3) = 10, or zeros after the "
         "table's last point, found 5 (abscissae out of order)"},
        {"ttt_before_t.deck",
         "card 156:field TTT: expected TTT > T = 20, found 14 (end time TTT before the start T)"},
        {"two_decimal_points.deck",
         "card 154:field S: expected a number (F10.0, columns 1-10), found \"  12.356.1\": a "
         "second decimal point"},
        {"unused_field_not_blank.deck",
         "card 153: expected blank columns 31-80 (the card holds only APBAR,XBAR,ZBAR), found \"   "
         "  1.981\""},
    };
    return m;
}

std::vector<std::string> corpus_files() {
    std::vector<std::string> files;
    for (const auto& entry : std::filesystem::directory_iterator(kDir)) {
        if (entry.path().extension() == ".deck") files.push_back(entry.path().filename().string());
    }
    std::sort(files.begin(), files.end());
    return files;
}

TEST(BadDeckCorpus, EveryFileHasAnExpectedMessageAndViceVersa) {
    const auto files = corpus_files();
    EXPECT_GE(files.size(), 20u);
    for (const auto& f : files) EXPECT_TRUE(expected_messages().count(f)) << f << " has no entry";
    for (const auto& [f, m] : expected_messages()) {
        EXPECT_TRUE(std::filesystem::exists(kDir + "/" + f)) << f << " is missing";
    }
}

TEST(BadDeckCorpus, EveryFileIsListedInTheReadme) {
    std::ifstream in(kDir + "/README.md");
    ASSERT_TRUE(in) << "tests/bad_decks/README.md is missing";
    std::stringstream readme;
    readme << in.rdbuf();
    for (const auto& f : corpus_files()) {
        EXPECT_NE(readme.str().find("`" + f + "`"), std::string::npos) << f;
    }
}

TEST(BadDeckCorpus, EveryFileIsRefusedWithItsExactMessage) {
    for (const auto& f : corpus_files()) {
        SCOPED_TRACE(f);
        const auto it = expected_messages().find(f);
        if (it == expected_messages().end()) continue;  // reported by the test above
        const std::string path = kDir + "/" + f;
        try {
            read_deck_file(path);
            ADD_FAILURE() << f << " was accepted";
        } catch (const InputError& e) {
            EXPECT_EQ(std::string(e.what()), path + ":" + it->second);
            ASSERT_EQ(e.problems().size(), 1u);
            EXPECT_EQ(e.problems()[0].file, path);
        }
    }
}

TEST(BadDeckCorpus, TheSampleItIsDerivedFromIsAccepted) {
    const Deck deck =
        read_deck_file(std::string(PARALOAD_TEST_DATA) + "/validation/data/sample.deck");
    EXPECT_EQ(deck.runs.size(), 1u);
}

}  // namespace
}  // namespace paraload
