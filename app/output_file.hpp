// An output file written under a temporary name and put in place only when
// every run succeeded, so a failed run never leaves a file that looks
// complete: it becomes FILE.partial, and a FILE from an earlier run is
// removed.
#pragma once

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace paraload::app {

class OutputFile {
  public:
    explicit OutputFile(std::string path) : path_(std::move(path)), temp_(path_ + ".tmp") {
        // A device or pipe (/dev/null, /dev/stdout) is written directly.
        std::error_code ec;
        const auto st = std::filesystem::status(path_, ec);
        direct_ = !ec && std::filesystem::exists(st) && !std::filesystem::is_regular_file(st);
        out_.open(direct_ ? path_ : temp_, std::ios::binary | std::ios::trunc);
        if (!out_) throw std::runtime_error("cannot write " + path_);
    }
    std::ostream& stream() { return out_; }
    const std::string& path() const { return path_; }
    // Returns the name the file ended up with.
    std::string finish(bool complete) {
        out_.close();
        if (direct_) return path_;
        std::error_code ec;
        if (complete) {
            std::filesystem::rename(temp_, path_, ec);
            return path_;
        }
        std::filesystem::remove(path_, ec);
        std::filesystem::rename(temp_, path_ + ".partial", ec);
        return path_ + ".partial";
    }

  private:
    std::string path_, temp_;
    bool direct_ = false;
    std::ofstream out_;
};

}  // namespace paraload::app
