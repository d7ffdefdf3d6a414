#pragma once

#include <filesystem>
#include <string>

namespace knowteam::launch::test {

// A fresh directory for one test (named after it and this process), removed at its end.
class TestDirectory {
 public:
  TestDirectory();
  ~TestDirectory();
  TestDirectory(const TestDirectory&) = delete;
  TestDirectory& operator=(const TestDirectory&) = delete;

  const std::filesystem::path& path() const { return path_; }
  // Writes `text` to the file `name` in it; returns the file's path.
  std::filesystem::path write(const std::string& name, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

}  // namespace knowteam::launch::test
