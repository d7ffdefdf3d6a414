#pragma once

#include <map>
#include <memory>
#include <string>

#include "knowteam/core/Time.hpp"
#include "knowteam/engine/model/Condition.hpp"
#include "knowteam/engine/runtime/Blackboard.hpp"

namespace knowteam::engine {

class RunningPlan;

// What a condition may look at: the running plan it guards (for a transition: the plan whose
// state it leaves, whose children are that state's plans and behaviours), the inputs mapped to
// it, the engine's world blackboard and the time. Conditions depend only on their own branch of
// the plan tree (ALICA's locality principle).
struct ConditionContext {
  const model::Condition& condition;
  const RunningPlan& plan;
  const std::map<std::string, nlohmann::json>& inputs;
  const Blackboard& world;
  TimePoint now;
};

// A black-box condition (thesis §3.1.2). C++ code implements it directly; a condition evaluated
// by another formalism (an ASP query on a knowledge base) implements it in an adapter, without
// the engine knowing that formalism. Called on the engine thread.
class Condition {
 public:
  virtual ~Condition() = default;
  virtual bool evaluate(const ConditionContext& context) = 0;
};

}  // namespace knowteam::engine
