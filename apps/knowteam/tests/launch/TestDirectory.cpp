#include "TestDirectory.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <unistd.h>

namespace knowteam::launch::test {

namespace {

std::string testName() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name =
      info == nullptr ? "launch" : std::string(info->test_suite_name()) + "." + info->name();
  for (char& c : name) {
    if (c == '/') {
      c = '_';
    }
  }
  return name;
}

}  // namespace

TestDirectory::TestDirectory()
    : path_(std::filesystem::temp_directory_path() /
            ("knowteam-launch-" + testName() + "-" + std::to_string(::getpid()))) {
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

TestDirectory::~TestDirectory() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::filesystem::path TestDirectory::write(const std::string& name, const std::string& text) const {
  const auto file = path_ / name;
  std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
  return file;
}

}  // namespace knowteam::launch::test
