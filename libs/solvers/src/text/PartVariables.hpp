#pragma once

#include <string_view>
#include <vector>

#include "knowteam/engine/constraints/Solver.hpp"

namespace knowteam::solvers::text {

// The variables a name in a part's text stands for: a sort of one of the part's quantifiers names
// every agent's copy of it (in agent id order); any other name the variable part.names gives it.
// Empty when the part knows no such name.
std::vector<engine::SolverVariable*> variablesNamed(const engine::ConstraintPart& part,
                                                    std::string_view name);

// Whether the part's condition names this plugin (compared without regard to case).
bool hasPlugin(const engine::ConstraintPart& part, std::string_view plugin);

// The part's constraint text; empty without a condition.
std::string_view constraintText(const engine::ConstraintPart& part);

}  // namespace knowteam::solvers::text
