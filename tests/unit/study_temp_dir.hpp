// A fresh temporary folder per test, removed when the test ends: where the
// study tests put their databases and reports.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace paraload::study {

class StudyTempDir {
  public:
    // `prefix` names the test file's folders (paraload_study_..., ...).
    explicit StudyTempDir(const std::string& prefix) {
        const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
        path_ = std::filesystem::temp_directory_path() /
                (prefix + "_" + std::to_string(getpid()) + "_" + test->name());
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~StudyTempDir() { std::filesystem::remove_all(path_); }
    StudyTempDir(const StudyTempDir&) = delete;
    StudyTempDir& operator=(const StudyTempDir&) = delete;

    const std::filesystem::path& path() const { return path_; }
    std::string file(const std::string& name) const { return (path_ / name).string(); }

  private:
    std::filesystem::path path_;
};

}  // namespace paraload::study
