// An output file written to a unique temporary beside it (mkstemp) and
// renamed into place only when complete, so the file at the name is always
// one run's whole output, even with two runs writing it at once. Every
// write and the close are checked: a failure throws OutputError naming the
// path and the OS's reason (`No space left on device`). A run that stops
// keeps what it wrote as FILE.partial; a file at the name from an earlier
// run is then removed, so it cannot pass for this run's.
//
// A name that is a device or a pipe (/dev/null, a FIFO) or lies in /dev or
// /proc (/dev/stdout) is written directly; a symbolic link is written through (its target is
// replaced, the link kept).
#pragma once

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <streambuf>
#include <string>
#include <vector>

#include "output_paths.hpp"

namespace paraload::app {

// "cannot write PATH: REASON".
class OutputError : public std::runtime_error {
  public:
    OutputError(const std::string& path, const std::string& reason)
        : std::runtime_error("cannot write " + path + ": " + reason) {}
};

inline std::string os_reason(int error) {
    return std::strerror(error);
}

// A stream buffer over a file descriptor that throws OutputError when a
// write fails (an std::ostream with exceptions(badbit) rethrows it).
class CheckedFileBuffer : public std::streambuf {
  public:
    CheckedFileBuffer(int fd, std::string path)
        : fd_(fd), path_(std::move(path)), buffer_(1 << 16) {
        setp(buffer_.data(), buffer_.data() + buffer_.size());
    }
    CheckedFileBuffer(const CheckedFileBuffer&) = delete;
    CheckedFileBuffer& operator=(const CheckedFileBuffer&) = delete;

    // Writes what is buffered; throws OutputError.
    void drain() {
        const char* p = pbase();
        std::size_t left = static_cast<std::size_t>(pptr() - pbase());
        while (left > 0) {
            const ssize_t n = ::write(fd_, p, left);
            if (n < 0) {
                if (errno == EINTR) continue;
                const int error = errno;
                setp(buffer_.data(), buffer_.data() + buffer_.size());
                throw OutputError(path_, os_reason(error));
            }
            p += n;
            left -= static_cast<std::size_t>(n);
        }
        setp(buffer_.data(), buffer_.data() + buffer_.size());
    }

  protected:
    int_type overflow(int_type c) override {
        drain();
        if (!traits_type::eq_int_type(c, traits_type::eof())) {
            *pptr() = traits_type::to_char_type(c);
            pbump(1);
        }
        return traits_type::not_eof(c);
    }
    int sync() override {
        drain();
        return 0;
    }

  private:
    int fd_;
    std::string path_;
    std::vector<char> buffer_;
};

class OutputFile {
  public:
    // Creates the temporary (or opens the device); throws OutputError, so a
    // missing or unwritable directory is found before anything runs.
    explicit OutputFile(std::string path) : path_(std::move(path)) {
        namespace fs = std::filesystem;
        std::error_code ec;
        final_ = path_;
        // /dev/stdout and the like are written as they are, whatever they
        // lead to (a pipe, a terminal, the file the shell redirected to).
        const bool device_name = path_.rfind("/dev/", 0) == 0 || path_.rfind("/proc/", 0) == 0;
        if (!device_name) final_ = resolve_links(path_);
        const auto st = fs::status(final_, ec);
        direct_ = device_name || (!ec && fs::exists(st) && !fs::is_regular_file(st));
        if (!direct_ && fs::is_directory(st)) throw OutputError(path_, "it is a directory");
        if (direct_) {
            fd_ = ::open(final_.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
        } else {
            std::string pattern = final_ + ".tmp.XXXXXX";
            fd_ = ::mkostemp(pattern.data(), O_CLOEXEC);
            temp_ = pattern;
            // mkstemp makes it 0600; an output is 0666 less the umask, as
            // a plain open would make it.
            if (fd_ >= 0) {
                const mode_t mask = ::umask(0);
                ::umask(mask);
                ::fchmod(fd_, 0666 & ~mask);
            }
        }
        if (fd_ < 0) throw OutputError(path_, os_reason(errno));
        buffer_ = std::make_unique<CheckedFileBuffer>(fd_, path_);
        stream_ = std::make_unique<std::ostream>(buffer_.get());
        stream_->exceptions(std::ios::badbit);
    }
    ~OutputFile() {
        if (fd_ >= 0) ::close(fd_);
        if (!temp_.empty()) ::unlink(temp_.c_str());
    }
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    std::ostream& stream() { return *stream_; }
    const std::string& path() const { return path_; }

    // Complete: written, closed and renamed to its name; throws OutputError
    // (then nothing is left at the name).
    void commit() {
        close_checked();
        if (direct_) return;
        if (::rename(temp_.c_str(), final_.c_str()) != 0) {
            const int error = errno;
            abandon();
            throw OutputError(path_, os_reason(error));
        }
        temp_.clear();
    }

    // Incomplete: kept as FILE.partial, any FILE of an earlier run removed.
    // Returns the name it has now.
    std::string keep_partial() {
        if (direct_) {
            close_quietly();
            return path_;
        }
        try {
            close_checked();
        } catch (const OutputError&) {
            abandon();
            throw;
        }
        ::unlink(final_.c_str());
        const std::string partial = path_ + ".partial";
        if (::rename(temp_.c_str(), partial.c_str()) != 0) {
            const int error = errno;
            abandon();
            throw OutputError(partial, os_reason(error));
        }
        temp_.clear();
        return partial;
    }

    // A write failed: nothing at the name (the temporary and any file of an
    // earlier run removed). Never throws.
    void abandon() noexcept {
        close_quietly();
        if (direct_) return;
        if (!temp_.empty()) ::unlink(temp_.c_str());
        temp_.clear();
        ::unlink(final_.c_str());
    }

  private:
    void close_checked() {
        if (fd_ < 0) return;
        try {
            stream_->flush();
            buffer_->drain();
        } catch (const OutputError&) {
            close_quietly();
            throw;
        }
        const int fd = fd_;
        fd_ = -1;
        if (::close(fd) != 0) throw OutputError(path_, os_reason(errno));
    }
    void close_quietly() noexcept {
        if (fd_ >= 0) ::close(fd_);
        fd_ = -1;
    }

    std::string path_;   // as given (for messages)
    std::string final_;  // where it goes (a symbolic link's target)
    std::string temp_;   // empty once renamed or removed
    bool direct_ = false;
    int fd_ = -1;
    std::unique_ptr<CheckedFileBuffer> buffer_;
    std::unique_ptr<std::ostream> stream_;
};

}  // namespace paraload::app
