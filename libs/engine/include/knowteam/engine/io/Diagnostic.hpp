#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "knowteam/engine/model/ElementId.hpp"

namespace knowteam::engine::io {

// One finding of the loader or validator: what is wrong, in which file, at which element.
struct Diagnostic {
  enum class Severity { Error, Warning };

  Severity severity = Severity::Error;
  std::string file;
  std::optional<model::ElementId> element;
  std::string path;  // JSON pointer inside the file, e.g. /states/2/outTransitions/0
  std::string reason;
  std::size_t line = 0;  // JSON syntax errors only
  std::size_t column = 0;

  bool isError() const { return severity == Severity::Error; }
  // "file:line:column: error: [element 123] /path: reason", leaving out what is unknown.
  std::string toString() const;
};

std::size_t errorCount(const std::vector<Diagnostic>& diagnostics);

}  // namespace knowteam::engine::io
