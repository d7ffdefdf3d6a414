#pragma once

#include <cstdint>
#include <string>

namespace knowteam::engine::model {

// ALICA element ids are 64-bit integers, unique within one model (the designer draws them at
// random). Id 0 is a legal id (the 2023 condition repository uses it).
using ElementId = std::int64_t;

// The designer's kinds of element; used in diagnostics and for typed look-ups.
enum class ElementKind {
  Plan,
  EntryPoint,
  State,
  Transition,
  Synchronisation,
  Behaviour,
  PlanType,
  AnnotatedPlan,
  Placeholder,
  Task,
  TaskRepository,
  Role,
  RoleSet,
  Condition,
  ConditionRepository,
  Variable,
  VariableBinding,
  Quantifier,
  AbstractPlanUse,
  BlackboardEntry,
  Configuration,
};

const char* toString(ElementKind kind);

// Base of every named model element. `file` is the file it was loaded from, for messages.
struct Element {
  ElementId id = 0;
  std::string name;
  std::string comment;
  std::string file;
};

}  // namespace knowteam::engine::model
