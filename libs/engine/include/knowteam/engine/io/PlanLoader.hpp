#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "knowteam/engine/io/Diagnostic.hpp"
#include "knowteam/engine/model/Model.hpp"

namespace knowteam::engine::io {

struct LoadResult {
  std::unique_ptr<model::Model> model;  // null when any error was found
  std::vector<Diagnostic> diagnostics;  // every error and warning, in file order
  std::size_t files = 0;

  bool ok() const { return model != nullptr; }
  std::size_t errors() const { return errorCount(diagnostics); }
  // The model; InputError "<what> do not load:" with every error a line when there is none.
  std::unique_ptr<model::Model> takeModel(const std::string& what);
};

// An in-memory plan file, for tests and the fuzzer: `name` decides the kind by its extension.
struct PlanText {
  std::string name;
  std::string text;
};

// Loads ALICA programs: the plan designer's JSON files of both generations (.pml, .beh, .pty,
// .tsk, .rst, .cnd, .plh, and 2020 .cfg configurations) and KnowTeam's canonical *.plans.json
// (docs/formats/plans.md). Every file is parsed, every reference resolved and the whole model
// validated; all problems are collected, none stops the others from being found. The model is
// returned only when there is no error.
class PlanLoader {
 public:
  // Plan files under each path: directories are searched recursively (as ALICA's configuration
  // folders are), files are taken as given. Sorted, so loading is deterministic.
  static std::vector<std::filesystem::path> findFiles(
      const std::vector<std::filesystem::path>& roots);
  static bool isPlanFile(const std::filesystem::path& file);

  LoadResult load(const std::vector<std::filesystem::path>& roots) const;
  LoadResult loadTexts(const std::vector<PlanText>& texts) const;
};

}  // namespace knowteam::engine::io
