#pragma once

#include "knowteam/engine/runtime/ImplementationRegistry.hpp"

namespace knowteam::servicerobots::agent {

class RobotAgent;

// The behaviours (WaitForTask, Search, Move, Manipulate) and conditions (plans/conditions.cnd)
// of the transport plans, acting on and reading `robot`, which must outlive the registry's use.
void addTransportImplementations(engine::ImplementationRegistry& registry, RobotAgent& robot);

}  // namespace knowteam::servicerobots::agent
