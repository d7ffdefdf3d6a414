#include "knowteam/engine/runtime/ImplementationRegistry.hpp"

#include "knowteam/engine/runtime/StandardLibrary.hpp"

namespace knowteam::engine {

namespace {

template <typename Map>
const typename Map::mapped_type* findFirst(const Map& map, const std::vector<std::string>& keys) {
  for (const auto& k : keys) {
    const auto it = map.find(k);
    if (it != map.end()) {
      return &it->second;
    }
  }
  return nullptr;
}

template <typename Map>
std::vector<std::string> namesOf(const Map& map) {
  std::vector<std::string> out;
  for (const auto& [k, v] : map) {
    out.push_back(k);
  }
  return out;
}

}  // namespace

ImplementationRegistry ImplementationRegistry::withStandardLibrary() {
  ImplementationRegistry r;
  addStandardConditions(r);
  addGenericBehaviours(r);
  return r;
}

void ImplementationRegistry::addBehaviour(std::string key, BehaviourFactory factory) {
  behaviours_[std::move(key)] = std::move(factory);
}
void ImplementationRegistry::addCondition(std::string key, ConditionFactory factory) {
  conditions_[std::move(key)] = std::move(factory);
}
void ImplementationRegistry::addUtility(std::string key, UtilityFactory factory) {
  utilities_[std::move(key)] = std::move(factory);
}
void ImplementationRegistry::addConstraint(std::string key, ConstraintFactory factory) {
  constraints_[std::move(key)] = std::move(factory);
}

bool ImplementationRegistry::bind(const std::string& name, const std::string& generic) {
  if (const auto* behaviour = findBehaviour({generic})) {
    addBehaviour(name, *behaviour);
    return true;
  }
  if (const auto* condition = findCondition({generic})) {
    addCondition(name, *condition);
    return true;
  }
  return false;
}

const ImplementationRegistry::BehaviourFactory* ImplementationRegistry::findBehaviour(
    const std::vector<std::string>& keys) const {
  return findFirst(behaviours_, keys);
}
const ImplementationRegistry::ConditionFactory* ImplementationRegistry::findCondition(
    const std::vector<std::string>& keys) const {
  return findFirst(conditions_, keys);
}
const ImplementationRegistry::ConstraintFactory* ImplementationRegistry::findConstraint(
    const std::vector<std::string>& keys) const {
  return findFirst(constraints_, keys);
}
const ImplementationRegistry::UtilityFactory* ImplementationRegistry::findUtility(
    const std::vector<std::string>& keys) const {
  return findFirst(utilities_, keys);
}

std::vector<std::string> ImplementationRegistry::behaviourNames() const {
  return namesOf(behaviours_);
}
std::vector<std::string> ImplementationRegistry::conditionNames() const {
  return namesOf(conditions_);
}

}  // namespace knowteam::engine
