#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "knowteam/engine/model/Model.hpp"

namespace knowteam::studio {

struct CodegenReport {
  std::vector<std::string> written;  // generated files (rewritten every run), relative to out
  std::vector<std::string> created;  // user files created because they were missing
  std::vector<std::string> renamed;  // "old -> new" user files that followed a rename
  std::vector<std::string> retired;  // user files of deleted elements, moved to user/retired/
  std::vector<std::string> removed;  // stale generated files deleted
  std::size_t behaviours = 0, conditions = 0, constraints = 0, utilities = 0;
};

// C++ for the behaviours, conditions, constraints and utility functions of a plan model,
// registered against engine::ImplementationRegistry. Constraints per formalism (a condition's
// pluginName): C++ (DefaultPlugin, over variables) as user code registered with addConstraint;
// ASP as AspConditions and the ASP solver, CSP text for the CSP solver (generated/Formalisms.*).
// Generated bases (out/generated/, rewritten every run) hold what the model says; user files
// (out/user/, created once, never overwritten) hold the hand-written code. A manifest
// (out/generated/manifest.json) maps element ids to names, so that renaming an element renames its
// user files and classes, and deleting one retires its user files. Elements the engine's standard
// library implements are left out unless `includeStandard`.
class CodeGenerator {
 public:
  struct Options {
    bool includeStandard = false;
    std::string nameSpace = "generated";
  };

  // A plugin project around the generated code (`knowteam codegen --plugin NAME`,
  // docs/formats/plugins.md).
  struct PluginProject {
    std::string name;  // CMake target and library (lib<name>.so): letters, digits, '_', '-'
    // The KnowTeam package folder (a build folder, or <prefix>/lib/cmake/KnowTeam) the project
    // finds by default; empty: none (KnowTeam_DIR or CMAKE_PREFIX_PATH must say).
    std::filesystem::path knowTeamDir;
    std::string knowTeamVersion;  // find_package(KnowTeam <version> EXACT); empty: any
  };

  CodeGenerator() = default;
  explicit CodeGenerator(Options options) : options_(std::move(options)) {}
  CodegenReport generate(const engine::model::Model& model, const std::filesystem::path& out) const;
  // generate(), then CMakeLists.txt (find_package(KnowTeam), knowteam_add_plugin) and Plugin.cpp
  // (KNOWTEAM_PLUGIN calling the generated registration), both created once like user files.
  // InputError for a name that is no CMake target name.
  CodegenReport generatePlugin(const engine::model::Model& model, const std::filesystem::path& out,
                               const PluginProject& project) const;

 private:
  // `forAgent`: the code runs in a KnowTeam agent, whose knowledge behaviours (AskKnowledge, Tell,
  // ...) are there already: no stubs for them.
  CodegenReport generateUnits(const engine::model::Model& model, const std::filesystem::path& out,
                              bool forAgent) const;

  Options options_;
};

}  // namespace knowteam::studio
