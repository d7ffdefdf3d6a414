#pragma once

// Paths of the real ConceptNet data in ../shared/conceptnet and scratch files for tests.
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace knowteam::commonsense::test {

inline std::filesystem::path sharedData(const std::string& relative) {
  return std::filesystem::path(KNOWTEAM_SHARED_DIR) / "conceptnet" / relative;
}

inline std::filesystem::path cn100k(const std::string& file) {
  return sharedData("raw/BinWang28__InductivE/dataset_only/CN-100K/" + file);
}

// A fresh directory per test, removed at the end.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              ("knowteam-cn-" + name + "-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

inline void writeFile(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
}

}  // namespace knowteam::commonsense::test
