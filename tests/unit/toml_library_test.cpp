// toml++ as paraload compiles it (cmake/patched_toml.cmake): the headers
// with upstream's fix for marzer/tomlplusplus#295, so that toml++ itself,
// without paraload's check of the text in front of it, reads every input
// the fuzzers found without reaching __builtin_unreachable(). On the
// unpatched headers these are undefined behaviour, which the sanitizer
// build (.ci/sanitize, -fsanitize=undefined) reports as a failure.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "paraload/io/case/toml_library.hpp"

namespace {

namespace fs = std::filesystem;

// The non-ASCII characters toml++ counts as horizontal whitespace (Unicode's
// Zs category with U+180E, U+200B, U+2060 and U+FEFF): the set its generated
// table was meant to give.
bool expected_whitespace(char32_t c) {
    return c == U'\u00A0' || c == U'\u1680' || c == U'\u180E' ||
           (c >= U'\u2000' && c <= U'\u200B') || c == U'\u202F' || c == U'\u205F' ||
           c == U'\u2060' || c == U'\u3000' || c == U'\uFEFF';
}

TEST(TomlLibrary, NonAsciiWhitespaceIsDefinedForEveryCharacter) {
    for (char32_t c = 0x80; c <= 0x10FFFF; ++c) {
        if (c >= 0xD800 && c <= 0xDFFF) continue;  // surrogates are not characters
        ASSERT_EQ(toml::impl::is_non_ascii_horizontal_whitespace(c), expected_whitespace(c))
            << "U+" << std::hex << static_cast<unsigned>(c);
    }
}

TEST(TomlLibrary, ReadsTheFuzzFindingsWithoutParaloadsCheck) {
    int files = 0;
    for (const auto& e :
         fs::directory_iterator(fs::path(PARALOAD_TEST_DATA) / "regressions/case")) {
        if (e.path().filename().string().rfind("toml_unreachable_", 0) != 0) continue;
        std::ifstream in(e.path(), std::ios::binary);
        std::stringstream text;
        text << in.rdbuf();
        ++files;
        try {
            (void)toml::parse(text.str(), e.path().string());
        } catch (const toml::parse_error&) {
            // A parse error is the right answer for most of them.
        }
    }
    EXPECT_GE(files, 7);
}

}  // namespace
