#pragma once

#include <string>
#include <vector>

#include "knowteam/engine/model/ElementId.hpp"

namespace knowteam::engine::model {

struct AbstractPlan;

// A variable of a plan, plantype or behaviour (General ALICA, thesis §3.2.2). Values come from
// solvers; the model only keeps the declaration.
struct Variable : Element {
  std::string type;  // free text in the designer ("double", "FOL", ...)
};

// "For all agents in <scope>": the scope is a plan, an entry point or a state (thesis §3.2.2).
struct Quantifier : Element {
  std::string quantifierType;  // "all"
  ElementId scopeId = 0;
  ElementKind scopeKind = ElementKind::Plan;  // resolved kind of scopeId
  std::vector<std::string> sorts;
};

// Binds a variable of the enclosing plan (or plantype) to a variable of a sub-plan, plantype or
// behaviour inside a state (thesis §3.2.3).
struct VariableBinding : Element {
  const Variable* variable = nullptr;
  const AbstractPlan* subPlan = nullptr;
  const Variable* subVariable = nullptr;
};

}  // namespace knowteam::engine::model
