#pragma once

// Test support (knowteam::testing): a folder of its own for one test.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <unistd.h>

namespace knowteam::testing {

// <temp>/<prefix>-<pid>-<test name>, empty when made, removed with everything in it when
// destroyed: tests that run beside each other (ctest -j) never share one.
class ScratchFolder {
 public:
  explicit ScratchFolder(const std::string& prefix = "knowteam") {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = test != nullptr ? test->name() : "none";
    for (char& c : name) {
      c = c == '/' ? '_' : c;  // parameterised tests' names
    }
    path_ = std::filesystem::temp_directory_path() /
            (prefix + "-" + std::to_string(::getpid()) + "-" + name);
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace knowteam::testing
