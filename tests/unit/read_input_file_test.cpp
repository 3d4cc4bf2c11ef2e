// looks_like_toml(): a case file told from a 1973 card deck by its content
// (io/read_input_file.hpp), for inputs named neither .toml nor .deck.
#include "paraload/io/read_input_file.hpp"

#include <gtest/gtest.h>

#include <string>

namespace paraload {
namespace {

std::string file(const std::string& path) {
    std::string why;
    const auto text = read_input_file(path, why);
    EXPECT_TRUE(text) << path << ": " << why;
    return text.value_or("");
}

TEST(LooksLikeToml, TheExamplesAndTheDecks) {
    const std::string root = PARALOAD_TEST_DATA "/../examples/";
    for (const char* f : {"sample.toml", "sample_manual.toml", "gusty_reefed.toml"})
        EXPECT_TRUE(looks_like_toml(file(root + f))) << f;
    EXPECT_FALSE(looks_like_toml(file(root + "sample.deck")));
    EXPECT_FALSE(looks_like_toml(file(PARALOAD_TEST_DATA "/validation/data/sample_dt_0.5.deck")));
}

TEST(LooksLikeToml, FirstLineThatIsNotBlankDecides) {
    EXPECT_TRUE(looks_like_toml("# a comment\n"));
    EXPECT_TRUE(looks_like_toml("\n  \r\n[forebody]\nmass = 1\n"));
    EXPECT_TRUE(looks_like_toml("[[runs]]\n"));
    EXPECT_TRUE(looks_like_toml("header = \"x\"\n"));
    EXPECT_TRUE(looks_like_toml("forebody.mass=90482.2\n"));
    EXPECT_TRUE(looks_like_toml("forebody . \"odd key\" = 1\n"));
    EXPECT_TRUE(looks_like_toml("\xEF\xBB\xBF# after a byte-order mark\n"));
    // Deck title cards and numeric cards.
    EXPECT_FALSE(looks_like_toml(
        "MAIN PAR. DEPLOY THRU 1ST STAGE OF REEFING, ALT=6096M, VEL=187.5M/S, GAM=-76 DEG\n"));
    EXPECT_FALSE(looks_like_toml("        0.     6096.       90.        0.   187.452\n"));
    EXPECT_FALSE(looks_like_toml("SHUTTLE BOOSTER\n"));
    EXPECT_FALSE(looks_like_toml(""));
    EXPECT_FALSE(looks_like_toml("\n\n   \n"));
    EXPECT_FALSE(looks_like_toml("\"unclosed = 1\n"));
    EXPECT_FALSE(looks_like_toml("key.\n"));
}

}  // namespace
}  // namespace paraload
