#include "knowteam/agent/PluginLibrary.hpp"

#include <cstdlib>
#include <cxxabi.h>
#include <dlfcn.h>
#include <memory>

#include "knowteam/core/Error.hpp"

namespace knowteam::agent {

namespace {

// "_Z..." as C++, or empty.
std::string demangle(const std::string& symbol) {
  int status = 0;
  std::unique_ptr<char, decltype(&std::free)> text(
      abi::__cxa_demangle(symbol.c_str(), nullptr, nullptr, &status), &std::free);
  return status == 0 && text ? std::string(text.get()) : std::string();
}

}  // namespace

std::string describeDlError(const std::string& text, const std::filesystem::path& file) {
  std::string out = text;
  const std::string prefix = file.string() + ": ";
  if (out.compare(0, prefix.size(), prefix) == 0) {
    out.erase(0, prefix.size());
  }
  const std::string undefined = "undefined symbol: ";
  if (const auto at = out.find(undefined); at != std::string::npos) {
    const auto start = at + undefined.size();
    const auto end = out.find_first_of(" \t,(", start);
    const std::string symbol = out.substr(start, end - start);
    if (const std::string name = demangle(symbol); !name.empty()) {
      out.replace(start, symbol.size(), name + " (" + symbol + ")");
    }
  }
  return out;
}

PluginLibrary PluginLibrary::open(const std::filesystem::path& file) {
  dlerror();  // clears an earlier error
  void* handle = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* error = dlerror();
    throw InputError(describeDlError(error == nullptr ? "dlopen failed" : error, file),
                     Location(file.string()));
  }
  return PluginLibrary(file, handle);
}

PluginLibrary::PluginLibrary(PluginLibrary&& other) noexcept
    : file_(std::move(other.file_)), handle_(other.handle_) {
  other.handle_ = nullptr;
}

PluginLibrary& PluginLibrary::operator=(PluginLibrary&& other) noexcept {
  if (this != &other) {
    close();
    file_ = std::move(other.file_);
    handle_ = other.handle_;
    other.handle_ = nullptr;
  }
  return *this;
}

PluginLibrary::~PluginLibrary() {
  close();
}

void PluginLibrary::close() noexcept {
  if (handle_ != nullptr) {
    ::dlclose(handle_);
    handle_ = nullptr;
  }
}

void* PluginLibrary::symbol(const char* name) const {
  return handle_ == nullptr ? nullptr : ::dlsym(handle_, name);
}

}  // namespace knowteam::agent
