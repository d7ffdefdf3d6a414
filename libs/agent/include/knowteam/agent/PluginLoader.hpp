#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "knowteam/agent/Plugin.hpp"
#include "knowteam/agent/PluginAbi.hpp"
#include "knowteam/agent/PluginError.hpp"
#include "knowteam/agent/PluginLibrary.hpp"
#include "knowteam/engine/model/Model.hpp"
#include "knowteam/engine/runtime/Engine.hpp"
#include "knowteam/engine/runtime/EngineOptions.hpp"
#include "knowteam/engine/runtime/ImplementationRegistry.hpp"

namespace knowteam::agent {

// A plugin that loaded, and what it registered.
struct LoadedPlugin {
  std::filesystem::path file;
  PluginStamp stamp;  // its name, the version it was built against, its toolchain
  std::vector<std::string> behaviours, conditions;  // registered or replaced, by name
  std::vector<std::string> nodes;                   // world-model node types it added
};

// Loads plugins (docs/formats/plugins.md) and keeps them loaded for as long as it lives: the
// agent keeps its loader longer than its registry, engine and world model, since their
// behaviours, conditions and nodes are code of the plugins. Behaviour and condition factories
// registered by a plugin also hold its library themselves, so copies of the registry (the
// engine keeps one) keep it loaded; for utilities, constraints, nodes and anything else made by
// a plugin, the loader's life is what counts.
//
// A set of plugins is taken all or nothing: each file is checked and opened, its registration
// runs into scratch copies of the registrar's implementation and node registries, and only when
// no file had a problem does the registrar take them over. Problems (one line each, starting with
// the file): missing file, not a shared object, another KnowTeam version, plugin interface or C++
// library (read from the file, before any of its code runs), an undefined symbol (dlerror's text),
// no registration symbol, a registration function that throws (its message), two plugins that
// register the same behaviour or condition (both files), a file listed twice.
class PluginLoader {
 public:
  PluginLoader() = default;
  PluginLoader(PluginLoader&&) noexcept = default;
  PluginLoader& operator=(PluginLoader&&) = delete;  // would unload what the old set made
  ~PluginLoader() = default;

  // Loads `files` in order into `registrar`; returns every problem (empty: all loaded and
  // registered). With any problem nothing is registered; the libraries refused before their
  // registration ran are closed, those whose registration ran stay loaded while the loader
  // lives (their code may be referred to from beyond the registry: nodes, the agent).
  std::vector<std::string> load(const std::vector<std::filesystem::path>& files,
                                PluginRegistrar& registrar);
  // The same, throwing one PluginError with every problem.
  void loadOrThrow(const std::vector<std::filesystem::path>& files, PluginRegistrar& registrar);

  const std::vector<LoadedPlugin>& plugins() const { return plugins_; }

 private:
  std::vector<LoadedPlugin> plugins_;
  std::vector<std::shared_ptr<const PluginLibrary>> libraries_;  // in load order
};

// Every element the engine would report as having no implementation (MissingImplementationError)
// for `model` with `registry` and `options` (master plan, placeholders, default behaviour and
// condition, utility functions), one line each: "nobody implements behaviour 'Dance' (5000,
// plans/Master.pml)". Empty: an engine can be built. Other errors (no such master plan or role)
// are thrown as the engine throws them. Builds and discards a trial engine, which makes every
// condition once.
// The engine's list as problem lines: "nobody implements behaviour 'Dance' (...)".
std::vector<std::string> missingLines(const engine::MissingImplementationError& e);

std::vector<std::string> missingImplementations(const engine::model::Model& model,
                                                const engine::ImplementationRegistry& registry,
                                                const engine::EngineOptions& options = {});

}  // namespace knowteam::agent
