#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "knowteam/engine/io/Diagnostic.hpp"
#include "knowteam/engine/model/ElementId.hpp"

namespace knowteam::studio {

// One place that uses an element: the file, the JSON pointer of the referring field and the
// element that holds it (a state, an entry point, a role ...).
struct ElementUse {
  std::string file;
  std::string pointer;
  engine::model::ElementId holder = 0;
  std::string holderName;
  std::string field;
};

struct SaveOutcome {
  std::string file;
  bool canonical = false;  // written in the canonical element shape (the whole folder loaded)
  std::vector<engine::io::Diagnostic> diagnostics;
};

// The plan folder the Studio edits: designer files (.pml, .beh, .pty, .tsk, .rst, .cnd, .plh,
// .cfg) and their layouts (.pmlex, which the loader ignores). Every path is relative to the root
// and may not leave it. Validation is the engine's PlanLoader, as `knowteam plan check` runs it.
class PlanFolder {
 public:
  explicit PlanFolder(std::filesystem::path root);

  const std::filesystem::path& root() const { return root_; }

  // {files: [{path, kind, id, name, elements: [{id, name, kind}]}]}, sorted by path.
  nlohmann::json tree() const;
  // The file's text. InputError for a path outside the folder or a file that is not there.
  std::string read(const std::string& relative) const;
  // The layout of a plan file (its .pmlex), or null.
  nlohmann::json layout(const std::string& relative) const;

  // Diagnostics of the folder as it is on disk, or with `draft` in place of the file `relative`.
  std::vector<engine::io::Diagnostic> validate(
      const std::optional<std::pair<std::string, std::string>>& draft = std::nullopt) const;

  // Writes `document` as the file `relative` (new or existing) and its layout. When the folder
  // then loads, the element is written in the canonical shape of io::CanonicalWriter; with
  // errors it is written as given, so that work in progress is never lost. Returns the findings.
  SaveOutcome save(const std::string& relative, const nlohmann::json& document,
                   const nlohmann::json& layout) const;

  // Every reference to `id` from other elements (tasks in entry points and role priorities,
  // behaviours, plans and plantypes in states and plantypes, conditions in transitions ...).
  std::vector<ElementUse> whereUsed(engine::model::ElementId id) const;
  // Uses of any element defined in the file `relative` from other files.
  std::vector<ElementUse> usesOfFile(const std::string& relative) const;
  // Deletes the file (and its layout) unless one of its elements is still used elsewhere: then
  // nothing changes and the places are returned.
  std::vector<ElementUse> remove(const std::string& relative) const;

  static nlohmann::json toJson(const engine::io::Diagnostic& d);
  static nlohmann::json toJson(const ElementUse& use);

 private:
  std::filesystem::path resolve(const std::string& relative, bool mustExist) const;
  std::vector<std::pair<std::string, nlohmann::json>> parsedFiles() const;

  std::filesystem::path root_;
};

}  // namespace knowteam::studio
