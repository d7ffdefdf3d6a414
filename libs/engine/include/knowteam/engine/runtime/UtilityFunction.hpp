#pragma once

#include "knowteam/engine/model/Plan.hpp"
#include "knowteam/engine/model/Role.hpp"
#include "knowteam/engine/runtime/Blackboard.hpp"

namespace knowteam::engine {

struct UtilityContext {
  const model::Plan& plan;
  const model::EntryPoint& entryPoint;
  const model::Role* role;  // null without role sets
  const Blackboard& world;
};

// A domain summand of a plan's utility (thesis §3.4.3: U = w_pri f_pri + w_sim f_sim + sum of
// domain summands). The engine adds the priority and similarity summands itself.
class UtilityFunction {
 public:
  virtual ~UtilityFunction() = default;
  virtual double evaluate(const UtilityContext& context) = 0;
};

}  // namespace knowteam::engine
