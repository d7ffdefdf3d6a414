#include "knowteam/engine/model/Model.hpp"

#include <algorithm>

namespace knowteam::engine::model {

const char* toString(ElementKind kind) {
  switch (kind) {
    case ElementKind::Plan:
      return "plan";
    case ElementKind::EntryPoint:
      return "entry point";
    case ElementKind::State:
      return "state";
    case ElementKind::Transition:
      return "transition";
    case ElementKind::Synchronisation:
      return "synchronisation";
    case ElementKind::Behaviour:
      return "behaviour";
    case ElementKind::PlanType:
      return "plantype";
    case ElementKind::AnnotatedPlan:
      return "annotated plan";
    case ElementKind::Placeholder:
      return "placeholder";
    case ElementKind::Task:
      return "task";
    case ElementKind::TaskRepository:
      return "task repository";
    case ElementKind::Role:
      return "role";
    case ElementKind::RoleSet:
      return "role set";
    case ElementKind::Condition:
      return "condition";
    case ElementKind::ConditionRepository:
      return "condition repository";
    case ElementKind::Variable:
      return "variable";
    case ElementKind::VariableBinding:
      return "variable binding";
    case ElementKind::Quantifier:
      return "quantifier";
    case ElementKind::AbstractPlanUse:
      return "abstract plan use";
    case ElementKind::BlackboardEntry:
      return "blackboard entry";
    case ElementKind::Configuration:
      return "configuration";
  }
  return "element";
}

const char* toString(ConditionRole role) {
  switch (role) {
    case ConditionRole::Pre:
      return "precondition";
    case ConditionRole::Runtime:
      return "runtime condition";
    case ConditionRole::Post:
      return "postcondition";
    case ConditionRole::Transition:
      return "transition condition";
    case ConditionRole::Repository:
      return "condition";
  }
  return "condition";
}

const char* toString(AbstractPlanKind kind) {
  switch (kind) {
    case AbstractPlanKind::Plan:
      return "plan";
    case AbstractPlanKind::Behaviour:
      return "behaviour";
    case AbstractPlanKind::PlanType:
      return "plantype";
    case AbstractPlanKind::Placeholder:
      return "placeholder";
  }
  return "abstract plan";
}

const char* toString(StateKind kind) {
  switch (kind) {
    case StateKind::Normal:
      return "state";
    case StateKind::Success:
      return "success state";
    case StateKind::Failure:
      return "failure state";
  }
  return "state";
}

double Role::priority(const Task* task) const {
  const auto it = taskPriorities.find(task);
  if (it != taskPriorities.end()) {
    return it->second;
  }
  return roleSet != nullptr ? roleSet->defaultPriority : 0.5;
}

const Variable* AbstractPlan::findVariable(ElementId variableId) const {
  for (const auto& v : variables) {
    if (v.id == variableId) {
      return &v;
    }
  }
  return nullptr;
}

const State* Plan::findState(ElementId stateId) const {
  for (const auto& s : states) {
    if (s.id == stateId) {
      return &s;
    }
  }
  return nullptr;
}

const EntryPoint* Plan::findEntryPoint(ElementId entryPointId) const {
  for (const auto& e : entryPoints) {
    if (e.id == entryPointId) {
      return &e;
    }
  }
  return nullptr;
}

const Element* Model::find(ElementId id) const {
  const auto it = index_.find(id);
  return it == index_.end() ? nullptr : it->second.element;
}

const Element* Model::find(ElementId id, ElementKind kind) const {
  const auto it = index_.find(id);
  return (it == index_.end() || it->second.kind != kind) ? nullptr : it->second.element;
}

std::optional<ElementKind> Model::kindOf(ElementId id) const {
  const auto it = index_.find(id);
  if (it == index_.end()) {
    return std::nullopt;
  }
  return it->second.kind;
}

const Plan* Model::plan(ElementId id) const {
  return static_cast<const Plan*>(find(id, ElementKind::Plan));
}

const Task* Model::task(ElementId id) const {
  return static_cast<const Task*>(find(id, ElementKind::Task));
}

const Plan* Model::planByName(std::string_view name) const {
  for (const auto& p : plans_) {
    if (p->name == name) {
      return p.get();
    }
  }
  return nullptr;
}

const Behaviour* Model::behaviourByName(std::string_view name) const {
  for (const auto& b : behaviours_) {
    if (b->name == name) {
      return b.get();
    }
  }
  return nullptr;
}

const AbstractPlan* Model::abstractPlanByName(std::string_view name) const {
  if (const auto* p = planByName(name)) {
    return p;
  }
  if (const auto* b = behaviourByName(name)) {
    return b;
  }
  for (const auto& t : planTypes_) {
    if (t->name == name) {
      return t.get();
    }
  }
  for (const auto& p : placeholders_) {
    if (p->name == name) {
      return p.get();
    }
  }
  return nullptr;
}

std::vector<const Plan*> Model::masterPlans() const {
  std::vector<const Plan*> out;
  for (const auto& p : plans_) {
    if (p->masterPlan) {
      out.push_back(p.get());
    }
  }
  return out;
}

const RoleSet* Model::defaultRoleSet() const {
  for (const auto& r : roleSets_) {
    if (r->defaultRoleSet) {
      return r.get();
    }
  }
  return roleSets_.empty() ? nullptr : roleSets_.front().get();
}

std::vector<const Condition*> Model::conditions() const {
  std::vector<const Condition*> out;
  for (const auto& c : inlineConditions_) {
    out.push_back(c.get());
  }
  for (const auto& r : conditionRepositories_) {
    for (const auto& c : r->conditions) {
      out.push_back(&c);
    }
  }
  return out;
}

}  // namespace knowteam::engine::model
