#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "knowteam/engine/constraints/Solver.hpp"
#include "knowteam/engine/runtime/Behaviour.hpp"
#include "knowteam/engine/runtime/Condition.hpp"
#include "knowteam/engine/runtime/UtilityFunction.hpp"

namespace knowteam::engine {

// Names to C++ implementations. A behaviour is found by its implementationName (2023), its name,
// then its id in decimal; a condition by its name, then its id; a utility function by its plan's
// name, then id. An ordinary value: each engine gets the registry it is built with.
class ImplementationRegistry {
 public:
  using BehaviourFactory = std::function<std::unique_ptr<Behaviour>()>;
  using ConditionFactory = std::function<std::unique_ptr<Condition>()>;
  using UtilityFactory = std::function<std::unique_ptr<UtilityFunction>()>;
  // A condition's constraint written in C++ for one solver (the Default plugin's code).
  using ConstraintFactory = std::function<std::shared_ptr<const Constraint>()>;

  // With the standard conditions and the generic behaviours already registered.
  static ImplementationRegistry withStandardLibrary();

  void addBehaviour(std::string key, BehaviourFactory factory);
  void addCondition(std::string key, ConditionFactory factory);
  void addUtility(std::string key, UtilityFactory factory);
  // Keyed like conditions: the condition's name, then its id.
  void addConstraint(std::string key, ConstraintFactory factory);
  // Makes the model's element `name` run what is registered as `generic` (a behaviour, else a
  // condition), e.g. a model's Move the generic RunFor. False when nothing is registered so.
  bool bind(const std::string& name, const std::string& generic);

  // nullptr when nothing is registered under any of the keys.
  const BehaviourFactory* findBehaviour(const std::vector<std::string>& keys) const;
  const ConditionFactory* findCondition(const std::vector<std::string>& keys) const;
  const UtilityFactory* findUtility(const std::vector<std::string>& keys) const;
  const ConstraintFactory* findConstraint(const std::vector<std::string>& keys) const;

  std::vector<std::string> behaviourNames() const;
  std::vector<std::string> conditionNames() const;

 private:
  std::map<std::string, BehaviourFactory> behaviours_;
  std::map<std::string, ConditionFactory> conditions_;
  std::map<std::string, UtilityFactory> utilities_;
  std::map<std::string, ConstraintFactory> constraints_;
};

}  // namespace knowteam::engine
