// Reads an input file (deck or case file) whole, for the readers, and tells
// a case file from a deck by its content.
#pragma once

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

namespace paraload {

// The file's text, or nothing with `why` set to what a message should say
// was found instead ("a directory", "that it cannot be opened (...)").
inline std::optional<std::string> read_input_file(const std::string& path, std::string& why) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        why = "a directory";
        return std::nullopt;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        why = std::string("that it cannot be opened (") + std::strerror(errno) + ")";
        return std::nullopt;
    }
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) {
        why = "that it cannot be read";
        return std::nullopt;
    }
    return text.str();
}

// Whether `text` reads as a TOML case file rather than a 1973 card deck: its
// first line that is not blank is a comment (`#`), a table (`[forebody]`,
// `[[runs]]`) or a `key = ` / `dotted.key = ` assignment. A deck's first
// card is its free-text title, which such a line could only be if it were
// written so (`ALT=6096`): name such a deck `.deck`.
inline bool looks_like_toml(std::string_view text) {
    std::size_t at = 0;
    if (text.substr(0, 3) == "\xEF\xBB\xBF") at = 3;  // a UTF-8 byte-order mark
    while (at < text.size()) {
        const std::size_t end = std::min(text.find('\n', at), text.size());
        std::string_view line = text.substr(at, end - at);
        at = end + 1;
        const std::size_t first = line.find_first_not_of(" \t\r");
        if (first == std::string_view::npos) continue;
        line.remove_prefix(first);
        if (line.front() == '#' || line.front() == '[') return true;
        // key(.key)* =, each key bare (A-Za-z0-9_-) or quoted.
        std::size_t i = 0;
        bool any = false;
        while (i < line.size()) {
            if (line[i] == '"' || line[i] == '\'') {
                const std::size_t close = line.find(line[i], i + 1);
                if (close == std::string_view::npos) return false;
                i = close + 1;
            } else {
                const std::size_t start = i;
                while (i < line.size() && (std::isalnum(static_cast<unsigned char>(line[i])) ||
                                           line[i] == '_' || line[i] == '-'))
                    ++i;
                if (i == start) return false;
            }
            any = true;
            while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
            if (i < line.size() && line[i] == '.') {
                ++i;
                while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
                continue;
            }
            return any && i < line.size() && line[i] == '=';
        }
        return false;
    }
    return false;
}

}  // namespace paraload
