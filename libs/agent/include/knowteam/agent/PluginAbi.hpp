#pragma once

// What a plugin and the runtime agree on at the binary level (docs/formats/plugins.md): the
// descriptor the one exported symbol returns, and the stamp KNOWTEAM_PLUGIN writes into a section
// of its own, which the loader reads from the file before the plugin is opened.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "knowteam/agent/Version.hpp"

#define KNOWTEAM_PLUGIN_STRINGIFY_(x) #x
#define KNOWTEAM_PLUGIN_STRINGIFY(x) KNOWTEAM_PLUGIN_STRINGIFY_(x)

// The C++ library a plugin's std::string, std::function and exceptions come from: plugin and
// runtime must agree on it. <cstddef> defines the macros tested here.
#if defined(_LIBCPP_VERSION)
#define KNOWTEAM_PLUGIN_STDLIB "libc++"
#elif defined(__GLIBCXX__)
#define KNOWTEAM_PLUGIN_STDLIB \
  "libstdc++ (cxx11 ABI " KNOWTEAM_PLUGIN_STRINGIFY(_GLIBCXX_USE_CXX11_ABI) ")"
#else
#define KNOWTEAM_PLUGIN_STDLIB "unknown"
#endif

// The compiler, for messages (it is not compared: GCC and Clang share the Itanium C++ ABI).
#if defined(__clang__)
#define KNOWTEAM_PLUGIN_COMPILER "Clang " KNOWTEAM_PLUGIN_STRINGIFY(__clang_major__)
#elif defined(__GNUC__)
#define KNOWTEAM_PLUGIN_COMPILER "GCC " KNOWTEAM_PLUGIN_STRINGIFY(__GNUC__)
#else
#define KNOWTEAM_PLUGIN_COMPILER "unknown"
#endif

// knowteam_add_plugin() defines it as the CMake target's name.
#ifndef KNOWTEAM_PLUGIN_NAME
#define KNOWTEAM_PLUGIN_NAME ""
#endif

// One line of text, in the ELF section KNOWTEAM_PLUGIN_SECTION, fields separated by ';'.
#define KNOWTEAM_PLUGIN_SECTION ".knowteam_plugin"
#define KNOWTEAM_PLUGIN_STAMP                                                                      \
  "knowteam-plugin;abi=" KNOWTEAM_PLUGIN_STRINGIFY(                                                \
      KNOWTEAM_PLUGIN_ABI) ";version=" KNOWTEAM_PLUGIN_BUILT_AGAINST                               \
                           ";stdlib=" KNOWTEAM_PLUGIN_STDLIB ";compiler=" KNOWTEAM_PLUGIN_COMPILER \
                           ";name=" KNOWTEAM_PLUGIN_NAME

namespace knowteam::agent {

class PluginRegistrar;

// The name of the one symbol a plugin exports (extern "C"); the number is the descriptor's layout.
inline constexpr const char kPluginSymbol[] = "knowteam_plugin_v1";

extern "C" {
// What knowteam_plugin_v1() returns: plain data, constant-initialised in the plugin, so reading
// it runs none of the plugin's C++ code. `abi` comes first and stays first in every layout.
struct PluginDescriptor {
  std::uint32_t abi;
  std::uint32_t size;  // sizeof(PluginDescriptor) in the plugin
  const char* version;
  const char* stdlib;
  const char* compiler;
  const char* name;
  const char* stamp;  // the stamp text (also keeps its section in the file)
  void (*registerPlugin)(PluginRegistrar&);
};
}

// A plugin's stamp as the loader reads it from the file, or as the descriptor has it.
struct PluginStamp {
  unsigned abi = 0;
  std::string version, stdlib, compiler, name;

  // The fields of KNOWTEAM_PLUGIN_STAMP's text; nullopt when it is no stamp.
  static std::optional<PluginStamp> parse(const std::string& text);
  static PluginStamp of(const PluginDescriptor& descriptor);
  // This runtime's own.
  static PluginStamp runtime();
};

// Why a plugin stamped so cannot run in this runtime, one reason a line; empty: it can.
std::vector<std::string> incompatibilities(const PluginStamp& plugin);

// What the file says about itself, read as bytes (no code of it runs): InputError when it is no
// shared object for this machine; nullopt when it has no KnowTeam stamp.
std::optional<PluginStamp> readPluginStamp(const std::filesystem::path& file);

}  // namespace knowteam::agent
