// Text helpers the tests share: a file's whole text, and a text with one
// passage replaced (the way the tests make a bad input from a good one).
#pragma once

#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace paraload::test {

// The file's whole text ("" when it cannot be read).
inline std::string read_text(const std::string& path) {
    std::ifstream in(path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// `text` with `from` replaced by `to`; `from` must occur exactly once (a
// test failure otherwise, so that an edited example cannot make a test
// replace the wrong passage or none).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    EXPECT_EQ(text.find(from, at + 1), std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

}  // namespace paraload::test
