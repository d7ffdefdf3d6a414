#pragma once

#include <string>
#include <vector>

#include "knowteam/engine/model/Blackboard.hpp"
#include "knowteam/engine/model/Condition.hpp"
#include "knowteam/engine/model/Variable.hpp"

namespace knowteam::engine::model {

enum class AbstractPlanKind { Plan, Behaviour, PlanType, Placeholder };
const char* toString(AbstractPlanKind kind);

// What a state can contain: a plan, a behaviour, a plantype or a placeholder (bound to a plan or
// behaviour by the engine's configuration).
struct AbstractPlan : Element {
  explicit AbstractPlan(AbstractPlanKind k) : kind(k) {}
  AbstractPlanKind kind;
  std::vector<Variable> variables;
  std::vector<BlackboardEntry> blackboard;
  bool inheritBlackboard = false;
  std::string libraryName;
  std::string implementationName;  // 2023: the C++ class the designer generated; may be empty
  const Condition* preCondition = nullptr;
  const Condition* runtimeCondition = nullptr;

  const Variable* findVariable(ElementId variableId) const;
};

}  // namespace knowteam::engine::model
