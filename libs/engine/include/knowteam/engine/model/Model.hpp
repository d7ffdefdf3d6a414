#pragma once

#include <memory>
#include <optional>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "knowteam/engine/model/Behaviour.hpp"
#include "knowteam/engine/model/Condition.hpp"
#include "knowteam/engine/model/Plan.hpp"
#include "knowteam/engine/model/Role.hpp"
#include "knowteam/engine/model/Task.hpp"

namespace knowteam::engine::model {

// A loaded ALICA program: plans, behaviours, plantypes, placeholders, tasks, roles and condition
// repositories. Built once by io::PlanLoader (which validates it) and immutable afterwards: every
// accessor is const and elements point at each other with stable const pointers.
class Model {
 public:
  Model() = default;
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;
  Model(Model&&) = default;
  Model& operator=(Model&&) = default;

  const std::vector<std::unique_ptr<Plan>>& plans() const { return plans_; }
  const std::vector<std::unique_ptr<Behaviour>>& behaviours() const { return behaviours_; }
  const std::vector<std::unique_ptr<PlanType>>& planTypes() const { return planTypes_; }
  const std::vector<std::unique_ptr<Placeholder>>& placeholders() const { return placeholders_; }
  const std::vector<std::unique_ptr<TaskRepository>>& taskRepositories() const {
    return taskRepositories_;
  }
  const std::vector<std::unique_ptr<RoleSet>>& roleSets() const { return roleSets_; }
  const std::vector<std::unique_ptr<ConditionRepository>>& conditionRepositories() const {
    return conditionRepositories_;
  }

  // Any element by id, with its kind; nullptr when unknown.
  const Element* find(ElementId id) const;
  const Element* find(ElementId id, ElementKind kind) const;
  std::optional<ElementKind> kindOf(ElementId id) const;

  const Plan* plan(ElementId id) const;
  const Plan* planByName(std::string_view name) const;
  const Behaviour* behaviourByName(std::string_view name) const;
  const AbstractPlan* abstractPlanByName(std::string_view name) const;
  const Task* task(ElementId id) const;
  // The plans marked masterPlan.
  std::vector<const Plan*> masterPlans() const;
  // The role set marked default, else the first; nullptr without role sets.
  const RoleSet* defaultRoleSet() const;
  // Every condition of the model (inline ones and repository ones).
  std::vector<const Condition*> conditions() const;

  std::size_t elementCount() const { return index_.size(); }

 private:
  friend class ModelBuilder;

  struct Entry {
    const Element* element;
    ElementKind kind;
  };

  std::vector<std::unique_ptr<Plan>> plans_;
  std::vector<std::unique_ptr<Behaviour>> behaviours_;
  std::vector<std::unique_ptr<PlanType>> planTypes_;
  std::vector<std::unique_ptr<Placeholder>> placeholders_;
  std::vector<std::unique_ptr<TaskRepository>> taskRepositories_;
  std::vector<std::unique_ptr<RoleSet>> roleSets_;
  std::vector<std::unique_ptr<ConditionRepository>> conditionRepositories_;
  // Inline conditions (of plans, behaviours, states, transitions) are owned here.
  std::vector<std::unique_ptr<Condition>> inlineConditions_;
  std::unordered_map<ElementId, Entry> index_;
};

}  // namespace knowteam::engine::model
