// Checks of a command's outputs before anything runs: no output is an input
// and no two outputs are one file, compared by identity (device and inode,
// so `./case.toml`, a symbolic link and a hard link are all the same file),
// and the plots' folder can be made and written, with gnuplot there to draw.
#pragma once

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace paraload::app {

// An output that would overwrite an input or another output: refused
// before anything runs (exit status 2).
class OutputConflict : public std::invalid_argument {
  public:
    using std::invalid_argument::invalid_argument;
};

// A file named by the command (or by the case file): what names it in
// messages ("--csv", "outputs.csv", "the input") and its path.
struct NamedPath {
    std::string what;
    std::string path;
};

// A file's identity: an existing file's device and inode; for a name not
// yet there, its directory's device and inode and the name in it.
struct FileIdentity {
    dev_t device = 0;
    ino_t inode = 0;
    std::string name;  // empty for an existing file
    bool operator==(const FileIdentity&) const = default;
};

// The file a symbolic link (or a chain of them, dangling or not) names; a
// path that is no link, as it is.
inline std::string resolve_links(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::path target = path;
    for (int hop = 0; hop < 40 && fs::is_symlink(target, ec); ++hop) {
        const fs::path next = fs::read_symlink(target, ec);
        if (ec) break;
        target = next.is_absolute() ? next : target.parent_path() / next;
    }
    return target.string();
}

inline std::optional<FileIdentity> identity_of(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0) return FileIdentity{st.st_dev, st.st_ino, {}};
    namespace fs = std::filesystem;
    const fs::path p(resolve_links(path));
    const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
    if (::stat(dir.c_str(), &st) != 0) return std::nullopt;
    return FileIdentity{st.st_dev, st.st_ino, p.filename().string()};
}

// The standard input's identity when it is a file (`run - < case.toml`).
inline std::optional<FileIdentity> standard_input_identity() {
    struct stat st {};
    if (::fstat(STDIN_FILENO, &st) != 0 || !S_ISREG(st.st_mode)) return std::nullopt;
    return FileIdentity{st.st_dev, st.st_ino, {}};
}

// Throws OutputConflict when an output is an input or two outputs are one
// file. Devices (/dev/null, /dev/stdout) may be named more than once.
inline void check_distinct(
    const std::vector<std::pair<NamedPath, std::optional<FileIdentity>>>& inputs,
    const std::vector<NamedPath>& outputs) {
    std::vector<std::pair<const NamedPath*, FileIdentity>> seen;
    for (const NamedPath& out : outputs) {
        const auto id = identity_of(out.path);
        if (!id) continue;  // its folder is missing: opening it will say so
        struct stat st {};
        const bool device =
            ::stat(out.path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode);
        for (const auto& [in, in_id] : inputs)
            if (in_id && *in_id == *id)
                throw OutputConflict(out.what + " " + out.path + " is " + in.what + " " + in.path +
                                     ": refusing to overwrite it");
        if (device) continue;
        for (const auto& [other, other_id] : seen)
            if (other_id == *id)
                throw OutputConflict(out.what + " " + out.path + " and " + other->what + " " +
                                     other->path +
                                     " are the same file: one would overwrite the other");
        seen.emplace_back(&out, *id);
    }
}

// Why `program` cannot be found on PATH (as the shell would look for it),
// or nothing. A name with a '/' is checked as it is.
inline std::optional<std::string> program_missing(const std::string& program) {
    if (program.find('/') != std::string::npos)
        return ::access(program.c_str(), X_OK) == 0
                   ? std::nullopt
                   : std::optional<std::string>(program + ": " + std::strerror(errno));
    const char* path = std::getenv("PATH");
    std::string dirs = path ? path : "/usr/bin:/bin";
    std::size_t start = 0;
    while (start <= dirs.size()) {
        const std::size_t colon = std::min(dirs.find(':', start), dirs.size());
        std::string dir = dirs.substr(start, colon - start);
        if (dir.empty()) dir = ".";
        const std::string candidate = dir + "/" + program;
        struct stat st {};
        if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
            ::access(candidate.c_str(), X_OK) == 0)
            return std::nullopt;
        start = colon + 1;
    }
    return program + " is not on PATH";
}

// Why the plots' folder cannot be used (a file of that name, a folder that
// cannot be made or written: "it exists and is not a folder"), or nothing.
inline std::optional<std::string> plots_folder_problem(const std::string& dir) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::path p = dir.empty() ? fs::path(".") : fs::path(dir);
    const auto st = fs::status(p, ec);
    if (fs::exists(st)) {
        if (!fs::is_directory(st)) return "it exists and is not a folder";
        if (::access(p.c_str(), W_OK | X_OK) != 0) return std::strerror(errno);
        return std::nullopt;
    }
    // Made at the end: its nearest existing ancestor must be a writable folder.
    for (fs::path up = fs::absolute(p, ec).parent_path();; up = up.parent_path()) {
        const auto ust = fs::status(up, ec);
        if (fs::exists(ust)) {
            if (!fs::is_directory(ust))
                return "it cannot be made: " + up.string() + " is not a folder";
            if (::access(up.c_str(), W_OK | X_OK) != 0)
                return "it cannot be made in " + up.string() + ": " + std::strerror(errno);
            return std::nullopt;
        }
        if (up == up.parent_path()) return std::string("it cannot be made");
    }
}

// Makes the plots' folder and a file in it (removed at once), so that a
// folder that cannot be written, even by root (a read-only file system), is
// found before the run; the reason, or nothing.
inline std::optional<std::string> prepare_plots_folder(const std::string& dir) {
    if (auto problem = plots_folder_problem(dir)) return problem;
    std::error_code ec;
    const std::filesystem::path root(dir.empty() ? "." : dir);
    std::filesystem::create_directories(root, ec);
    if (ec) return "it cannot be made: " + ec.message();
    std::string probe = (root / ".paraload-probe.XXXXXX").string();
    const int fd = ::mkstemp(probe.data());
    if (fd < 0) return std::strerror(errno);
    ::close(fd);
    ::unlink(probe.c_str());
    return std::nullopt;
}

// The files write_plots() makes for run N (io/output/plots.hpp).
inline std::vector<std::string> plot_files(const std::string& dir, int run) {
    const std::string stem =
        (std::filesystem::path(dir.empty() ? "." : dir) / ("run" + std::to_string(run))).string();
    std::vector<std::string> files{stem + ".dat"};
    for (const char* figure : {"_figure10", "_figure10a", "_tension"})
        for (const char* ext : {".gp", ".svg", ".png"}) files.push_back(stem + figure + ext);
    return files;
}

}  // namespace paraload::app
