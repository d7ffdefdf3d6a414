#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "knowteam/engine/model/ElementId.hpp"

namespace knowteam::engine::model {

// One declared key of a plan's, behaviour's, condition's or placeholder's blackboard (2023 format).
struct BlackboardEntry {
  ElementId id = 0;
  std::string key;
  std::string type;    // "bool", "int64", "double", "std::string", "std::any", ...
  std::string access;  // "input", "output", "protected"
  std::string comment;
};

// How a child's blackboard is fed from its parent's and what flows back (2023 format). An input
// without parentKey carries a constant `value`: a per-occurrence parameter.
struct KeyMapping {
  struct Input {
    std::string childKey;
    std::optional<std::string> parentKey;
    nlohmann::json value;  // used when parentKey is empty
  };
  struct Output {
    std::string childKey;
    std::string parentKey;
  };
  std::vector<Input> inputs;
  std::vector<Output> outputs;

  bool empty() const { return inputs.empty() && outputs.empty(); }
};

}  // namespace knowteam::engine::model
