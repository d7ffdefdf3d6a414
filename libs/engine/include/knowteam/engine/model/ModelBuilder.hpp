#pragma once

#include <memory>

#include "knowteam/engine/model/Model.hpp"

namespace knowteam::engine::model {

// The only way to fill a Model: io::PlanLoader parses files into it, then hands out the finished
// model as const. Not for use after loading.
class ModelBuilder {
 public:
  ModelBuilder() : model_(std::make_unique<Model>()) {}

  Plan& add(std::unique_ptr<Plan> p);
  Behaviour& add(std::unique_ptr<Behaviour> b);
  PlanType& add(std::unique_ptr<PlanType> t);
  Placeholder& add(std::unique_ptr<Placeholder> p);
  TaskRepository& add(std::unique_ptr<TaskRepository> r);
  RoleSet& add(std::unique_ptr<RoleSet> r);
  ConditionRepository& add(std::unique_ptr<ConditionRepository> r);
  Condition* addInlineCondition(std::unique_ptr<Condition> c);

  // Registers an element under its id. Returns the element already registered under that id (a
  // duplicate), or nullptr when the id was free.
  const Element* index(const Element& element, ElementKind kind);
  // Looks up what is indexed so far (used while resolving references).
  const Model& view() const { return *model_; }
  Model& mutableModel() { return *model_; }

  std::unique_ptr<Model> finish() { return std::move(model_); }

 private:
  std::unique_ptr<Model> model_;
};

}  // namespace knowteam::engine::model
