#include "knowteam/engine/model/ModelBuilder.hpp"

namespace knowteam::engine::model {

Plan& ModelBuilder::add(std::unique_ptr<Plan> p) {
  return *model_->plans_.emplace_back(std::move(p));
}
Behaviour& ModelBuilder::add(std::unique_ptr<Behaviour> b) {
  return *model_->behaviours_.emplace_back(std::move(b));
}
PlanType& ModelBuilder::add(std::unique_ptr<PlanType> t) {
  return *model_->planTypes_.emplace_back(std::move(t));
}
Placeholder& ModelBuilder::add(std::unique_ptr<Placeholder> p) {
  return *model_->placeholders_.emplace_back(std::move(p));
}
TaskRepository& ModelBuilder::add(std::unique_ptr<TaskRepository> r) {
  return *model_->taskRepositories_.emplace_back(std::move(r));
}
RoleSet& ModelBuilder::add(std::unique_ptr<RoleSet> r) {
  return *model_->roleSets_.emplace_back(std::move(r));
}
ConditionRepository& ModelBuilder::add(std::unique_ptr<ConditionRepository> r) {
  return *model_->conditionRepositories_.emplace_back(std::move(r));
}
Condition* ModelBuilder::addInlineCondition(std::unique_ptr<Condition> c) {
  return model_->inlineConditions_.emplace_back(std::move(c)).get();
}

const Element* ModelBuilder::index(const Element& element, ElementKind kind) {
  const auto [it, inserted] = model_->index_.emplace(element.id, Model::Entry{&element, kind});
  return inserted ? nullptr : it->second.element;
}

}  // namespace knowteam::engine::model
