#pragma once

#include <filesystem>
#include <string>

namespace knowteam::agent {

// One shared library opened with dlopen(RTLD_NOW | RTLD_LOCAL): every undefined symbol is
// resolved at once (against the executable's exported symbols and the libraries it links), and
// nothing the library defines is visible to the next one. Closed (dlclose) when destroyed, so it
// must outlive everything made by its code. Move-only.
class PluginLibrary {
 public:
  // InputError (with the file as its location) carrying dlerror()'s text when it cannot be opened.
  static PluginLibrary open(const std::filesystem::path& file);

  PluginLibrary(PluginLibrary&& other) noexcept;
  PluginLibrary& operator=(PluginLibrary&& other) noexcept;
  PluginLibrary(const PluginLibrary&) = delete;
  PluginLibrary& operator=(const PluginLibrary&) = delete;
  ~PluginLibrary();

  // The address of an exported symbol, nullptr when there is none.
  void* symbol(const char* name) const;
  const std::filesystem::path& file() const { return file_; }

 private:
  PluginLibrary(std::filesystem::path file, void* handle)
      : file_(std::move(file)), handle_(handle) {}
  void close() noexcept;

  std::filesystem::path file_;
  void* handle_ = nullptr;
};

// dlerror()'s text for `file`, without the file's name it repeats, and with C++ symbol names
// demangled: "undefined symbol: fixtureNobodyDefines() (_Z20fixtureNobodyDefinesv)".
std::string describeDlError(const std::string& text, const std::filesystem::path& file);

}  // namespace knowteam::agent
