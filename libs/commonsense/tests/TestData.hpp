#pragma once

// Paths of the real ConceptNet data in ../shared/conceptnet and scratch files for tests.
#include <chrono>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <sys/file.h>
#include <unistd.h>

namespace knowteam::commonsense::test {

inline std::filesystem::path sharedData(const std::string& relative) {
  return std::filesystem::path(KNOWTEAM_SHARED_DIR) / "conceptnet" / relative;
}

inline std::filesystem::path cn100k(const std::string& file) {
  return sharedData("raw/BinWang28__InductivE/dataset_only/CN-100K/" + file);
}

// Where the tests keep their stores: in the build tree (CMake defines the directory), so that a
// clean checkout never sees stores of another build and nothing is left in /tmp.
inline std::filesystem::path testStoreDir() {
  const std::filesystem::path dir(KNOWTEAM_TEST_STORE_DIR);
  std::filesystem::create_directories(dir);
  return dir;
}

// A fresh directory per test, removed at the end.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : path_(testStoreDir() / ("scratch-" + name + "-" + std::to_string(::getpid()))) {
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

// A store built once per test binary and shared by its test processes (ctest runs every test in
// a process of its own): built under an exclusive lock into a file named after the binary's
// build time, so a rebuilt binary never sees a store an older build made.
inline std::filesystem::path cachedStore(
    const std::string& name, const std::function<void(const std::filesystem::path&)>& build) {
  const auto built = std::filesystem::last_write_time("/proc/self/exe").time_since_epoch().count();
  const auto base = testStoreDir() / ("knowteam-cn-cache-" + name + "-" +
                                      std::to_string(::getuid()) + "-" + std::to_string(built));
  const auto file = std::filesystem::path(base.string() + ".db");
  const int lock = ::open((base.string() + ".lock").c_str(), O_CREAT | O_RDWR, 0600);
  ::flock(lock, LOCK_EX);
  if (!std::filesystem::exists(file)) {
    // Stores of earlier builds of this binary are a few hundred MiB each: remove them.
    const auto prefix = "knowteam-cn-cache-" + name + "-" + std::to_string(::getuid()) + "-";
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(base.parent_path(), ec)) {
      const auto entryName = entry.path().filename().string();
      const bool ours = entry.path() == std::filesystem::path(base.string() + ".lock");
      if (entryName.starts_with(prefix) && !ours &&
          (entryName.ends_with(".db") || entryName.ends_with(".lock"))) {
        std::filesystem::remove(entry.path(), ec);
      }
    }
    const auto partial = std::filesystem::path(base.string() + ".partial");
    std::filesystem::remove(partial);
    build(partial);
    std::filesystem::rename(partial, file);
  }
  ::flock(lock, LOCK_UN);
  ::close(lock);
  return file;
}

}  // namespace knowteam::commonsense::test
