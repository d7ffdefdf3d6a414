#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>

#include "knowteam/engine/model/Model.hpp"

namespace knowteam::engine::io {

// Writes a model as one canonical document (docs/formats/plans.md): every element of both
// designer generations in one file, references as plain ids, sorted by id so that the output is
// stable. PlanLoader reads it back into an equal model.
class CanonicalWriter {
 public:
  static constexpr const char* kFormat = "knowteam-plans";
  static constexpr int kVersion = 1;

  nlohmann::json toJson(const model::Model& model) const;
  // Throws SystemError when the file cannot be written.
  void write(const model::Model& model, const std::filesystem::path& file) const;
};

}  // namespace knowteam::engine::io
