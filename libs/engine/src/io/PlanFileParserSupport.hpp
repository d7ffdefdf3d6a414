#pragma once

// Small helpers shared by the files that implement PlanFileParser.
#include <string>
#include <string_view>
#include <vector>

#include "knowteam/engine/model/ModelBuilder.hpp"

namespace knowteam::engine::io::detail {

// The path of the i-th item of an array field, e.g. "states/2".
inline std::string item(const std::string& path, std::string_view key, std::size_t i) {
  return path + "/" + std::string(key) + "/" + std::to_string(i);
}

template <typename T>
const T* as(const model::Element* e) {
  return static_cast<const T*>(e);
}

inline const model::AbstractPlan* asAbstractPlan(const model::Element* e, model::ElementKind kind) {
  using model::ElementKind;
  switch (kind) {
    case ElementKind::Plan:
      return as<model::Plan>(e);
    case ElementKind::Behaviour:
      return as<model::Behaviour>(e);
    case ElementKind::PlanType:
      return as<model::PlanType>(e);
    case ElementKind::Placeholder:
      return as<model::Placeholder>(e);
    default:
      return nullptr;
  }
}

inline const std::vector<model::ElementKind>& abstractPlanKinds() {
  static const std::vector<model::ElementKind> kinds = {
      model::ElementKind::Plan, model::ElementKind::Behaviour, model::ElementKind::PlanType,
      model::ElementKind::Placeholder};
  return kinds;
}

}  // namespace knowteam::engine::io::detail
