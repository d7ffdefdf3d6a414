#pragma once

#include "ChildProcess.hpp"
#include "ChildRules.hpp"

namespace knowteam::launch {

// One process of a launched team: what runs and what happens when it ends.
struct TeamMember {
  ChildRules rules;
  ChildSpec spec;
};

}  // namespace knowteam::launch
