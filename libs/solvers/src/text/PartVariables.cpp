#include "PartVariables.hpp"

#include <algorithm>
#include <cctype>

namespace knowteam::solvers::text {

std::vector<engine::SolverVariable*> variablesNamed(const engine::ConstraintPart& part,
                                                    std::string_view name) {
  std::vector<engine::SolverVariable*> out;
  for (const auto& quantified : part.quantified) {
    if (quantified.quantifier == nullptr) {
      continue;
    }
    const auto& sorts = quantified.quantifier->sorts;
    const auto sort = std::find(sorts.begin(), sorts.end(), name);
    if (sort == sorts.end()) {
      continue;
    }
    const auto s = static_cast<std::size_t>(sort - sorts.begin());
    for (const auto& agent : quantified.agents) {
      if (s < agent.sorts.size() && agent.sorts[s] != nullptr) {
        out.push_back(agent.sorts[s]);
      }
    }
  }
  if (!out.empty()) {
    return out;
  }
  if (const auto it = part.names.find(name); it != part.names.end() && it->second != nullptr) {
    out.push_back(it->second);
  }
  return out;
}

bool hasPlugin(const engine::ConstraintPart& part, std::string_view plugin) {
  if (part.condition == nullptr) {
    return false;
  }
  const std::string& name = part.condition->pluginName;
  return std::equal(name.begin(), name.end(), plugin.begin(), plugin.end(), [](char a, char b) {
    return std::tolower(static_cast<unsigned char>(a)) ==
           std::tolower(static_cast<unsigned char>(b));
  });
}

std::string_view constraintText(const engine::ConstraintPart& part) {
  return part.condition == nullptr ? std::string_view{}
                                   : std::string_view(part.condition->conditionString);
}

}  // namespace knowteam::solvers::text
