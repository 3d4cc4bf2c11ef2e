// The inputs the fuzzers (fuzz/) found problems with, kept in
// tests/regressions/ (README.md there lists each with its finding):
//   deck/*.deck  the deck reader: refused with an InputError (the message
//                listed here), or parsed;
//   case/*.toml  the TOML case reader, the same;
//   run/*.deck   accepted decks whose run went wrong: the first run for a few
//                hundred steps under both equation sets must end by its
//                constraints or stop with one fatal diagnostic, never crash
//                or hang.
// Every file must have an entry here and every entry a file. The same files
// seed the fuzz targets in .ci/fuzz, which runs them under the sanitizers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "paraload/dynamics/model.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/io/input_error.hpp"
#include "paraload/run/run_control.hpp"

#if __has_include("paraload/io/case/case_file.hpp")
#include "paraload/io/case/case_file.hpp"
#define PARALOAD_HAVE_CASE_READER 1
#endif

namespace paraload {
namespace {

namespace fs = std::filesystem;
const fs::path kDir = fs::path(PARALOAD_TEST_DATA) / "regressions";

// What reading a file must give: refused (with every listed text in the
// message) or accepted.
struct Expected {
    bool refused;
    std::vector<std::string> message_contains;
};

// deck/ and case/ files, by path under tests/regressions/.
const std::map<std::string, Expected>& expected_reads() {
    static const std::map<std::string, Expected> m = {
        // T = 1e16 s, DT1 = DT2 = 0.025 s: below T's resolution (2 s), so the
        // 1973 sequence's T += DT/2 never moves (every block prints T = 1e16
        // while the state goes on; the run ends only by altitude) and the
        // manual sequence's T moves in 2 s jumps. Found designing fuzz_run's
        // stall check, not by the fuzzer: the reader should refuse it.
        {"deck/dt_below_time_resolution.deck", {true, {"card 156:field DT1"}}},
        // toml++ 3.3.0's internal assumptions broken (harmless in the packaged
        // library): refused by toml++ at the right line.
        {"case/toml_assume_array_value.toml",
         {true, {"toml_assume_array_value.toml:line 5", "expected valid TOML"}}},
        {"case/toml_assume_table_header.toml",
         {true, {"toml_assume_table_header.toml:line 4", "expected valid TOML"}}},
        // toml++ 3.3.0 reaches __builtin_unreachable() on these: they must be
        // refused by paraload's check of the text before toml++ reads them
        // (case_file.cpp, unsafe_text), whose messages name the character.
        {"case/toml_unreachable_after_number.toml",
         {true,
          {"toml_unreachable_after_number.toml:line 5",
           "found the character U+00B2 outside quotes"}}},
        {"case/toml_unreachable_escaped_blank.toml",
         {true, {"toml_unreachable_escaped_blank.toml:line 7", "the character U+00A7"}}},
        {"case/toml_unreachable_quote_after_number.toml",
         {true, {"toml_unreachable_quote_after_number.toml:line 7", "U+00B2"}}},
        {"case/toml_unreachable_escaped_character.toml",
         {true, {"toml_unreachable_escaped_character.toml:line 7", "U+00A7"}}},
        {"case/toml_unreachable_triple_quote_after_number.toml",
         {true, {"toml_unreachable_triple_quote_after_number.toml:line 7", "U+00B2"}}},
        {"case/toml_unreachable_quotes_after_glued_quote.toml",
         {true,
          {"toml_unreachable_quotes_after_glued_quote.toml:line 7", "U+00B2", "outside quotes"}}},
        {"case/toml_unreachable_line_continuation.toml",
         {true,
          {"toml_unreachable_line_continuation.toml:line 6", "found a line-ending backslash",
           "the character U+00A7"}}},
    };
    return m;
}

// run/ files: accepted decks to run.
const std::vector<std::string>& expected_runs() {
    static const std::vector<std::string> v = {};
    return v;
}

std::vector<std::string> files_in(const std::string& sub) {
    std::vector<std::string> out;
    if (!fs::is_directory(kDir / sub)) return out;
    for (const auto& e : fs::directory_iterator(kDir / sub))
        if (e.is_regular_file()) out.push_back(sub + "/" + e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
}

TEST(FuzzRegressions, EveryFileHasAnEntryAndEveryEntryAFile) {
    for (const char* sub : {"deck", "case"})
        for (const auto& f : files_in(sub)) EXPECT_TRUE(expected_reads().count(f)) << f;
    for (const auto& f : files_in("run"))
        EXPECT_NE(std::find(expected_runs().begin(), expected_runs().end(), f),
                  expected_runs().end())
            << f;
    for (const auto& [f, e] : expected_reads()) EXPECT_TRUE(fs::exists(kDir / f)) << f;
    for (const auto& f : expected_runs()) EXPECT_TRUE(fs::exists(kDir / f)) << f;
}

void check_read(const std::string& f, const std::function<void(const std::string&)>& read) {
    SCOPED_TRACE(f);
    const Expected& e = expected_reads().at(f);
    const std::string path = (kDir / f).string();
    try {
        read(path);
        EXPECT_FALSE(e.refused) << f << " was accepted";
    } catch (const InputError& err) {
        EXPECT_TRUE(e.refused) << f << " was refused: " << err.what();
        ASSERT_FALSE(err.problems().empty());
        for (const auto& p : err.problems()) EXPECT_EQ(p.file, path);
        for (const auto& text : e.message_contains)
            EXPECT_NE(std::string(err.what()).find(text), std::string::npos)
                << "\"" << text << "\" not in: " << err.what();
    }
}

// One test per file (ctest names the file that fails).
std::vector<std::string> read_files() {
    std::vector<std::string> v;
    for (const auto& [f, e] : expected_reads()) v.push_back(f);
    return v;
}

class FuzzRegressionRead : public ::testing::TestWithParam<std::string> {};

TEST_P(FuzzRegressionRead, IsReadAsExpected) {
    const std::string& f = GetParam();
    if (f.rfind("deck/", 0) == 0) {
        check_read(f, [](const std::string& path) { read_deck_file(path); });
    } else {
#ifdef PARALOAD_HAVE_CASE_READER
        check_read(f, [](const std::string& path) { read_case_file(path); });
#else
        GTEST_SKIP() << "no TOML case reader";
#endif
    }
}

INSTANTIATE_TEST_SUITE_P(Files, FuzzRegressionRead, ::testing::ValuesIn(read_files()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                             std::string name;
                             for (char c : info.param)
                                 name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                             return name;
                         });

// The first run for about 200 steps (TTT shortened), both equation sets: it
// ends by its constraints or stops with exactly one fatal diagnostic.
TEST(FuzzRegressions, AcceptedDecksRunOrStopCleanly) {
    for (const auto& f : expected_runs()) {
        SCOPED_TRACE(f);
        const Deck deck = read_deck_file((kDir / f).string());
        Case c = deck.runs.at(0);
        c.run.end_time = std::min(c.run.end_time, c.run.start_time + 200 * c.run.step1);
        for (auto set : {EquationSet::listing_1973, EquationSet::manual}) {
            const RunResult r = run_case(build_model(c, ModelOptions::for_set(set)), 1);
            long fatal = 0;
            for (const auto& d : r.diagnostics) fatal += d.severity == Diagnostic::Severity::fatal;
            ASSERT_FALSE(r.blocks.empty());
            if (r.end_reason == EndReason::numerical_failure) {
                EXPECT_EQ(fatal, 1);
                EXPECT_EQ(r.final_block, -1);
            } else {
                EXPECT_EQ(fatal, 0);
                EXPECT_EQ(r.final_block, static_cast<int>(r.blocks.size()) - 1);
            }
        }
    }
}

}  // namespace
}  // namespace paraload
