#pragma once

#include <string>
#include <vector>

#include "knowteam/engine/model/Blackboard.hpp"
#include "knowteam/engine/model/Variable.hpp"

namespace knowteam::engine::model {

enum class ConditionRole { Pre, Runtime, Post, Transition, Repository };
const char* toString(ConditionRole role);

// A condition as the designer describes it: a black box with a name, an optional formula for a
// plugin, the variables its constraints may use and quantifiers over agents. Its implementation
// (C++, or a query in another formalism) is bound at engine start through the registry.
struct Condition : Element {
  ConditionRole role = ConditionRole::Pre;
  std::string conditionString;
  std::string pluginName;
  std::string libraryName;
  bool enabled = true;
  std::vector<const Variable*> variables;
  std::vector<Quantifier> quantifiers;
  std::vector<BlackboardEntry> blackboard;
};

// A .cnd file (2023 format): transition conditions shared by all plans.
struct ConditionRepository : Element {
  std::vector<Condition> conditions;
};

}  // namespace knowteam::engine::model
