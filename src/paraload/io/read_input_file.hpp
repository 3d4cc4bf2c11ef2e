// Reads an input file (deck or case file) whole, for the readers.
#pragma once

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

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

}  // namespace paraload
