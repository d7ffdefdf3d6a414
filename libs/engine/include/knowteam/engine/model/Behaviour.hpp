#pragma once

#include "knowteam/engine/model/AbstractPlan.hpp"

namespace knowteam::engine::model {

// A domain-specific black box the engine starts and stops (thesis §3.1.2). Unlike the older
// engine, its pre-, runtime- and postconditions are bound and evaluated (thesis §6.3.4).
struct Behaviour : AbstractPlan {
  Behaviour() : AbstractPlan(AbstractPlanKind::Behaviour) {}
  int frequency = 30;   // Hz; 0 or less: run() is called once
  int deferringMs = 0;  // delay before the first run
  bool eventDriven = false;
  const Condition* postCondition = nullptr;
};

// A 2023 placeholder (.plh): an interface that the engine's configuration binds to a plan or a
// behaviour by name.
struct Placeholder : AbstractPlan {
  Placeholder() : AbstractPlan(AbstractPlanKind::Placeholder) {}
};

}  // namespace knowteam::engine::model
