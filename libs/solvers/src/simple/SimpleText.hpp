#pragma once

#include <vector>

#include "knowteam/engine/constraints/Solver.hpp"

namespace knowteam::solvers::simple {

// One statement `x in {a, b, 3}`: the variables it names and the values, duplicates removed.
struct DomainStatement {
  std::vector<engine::SolverVariable*> variables;
  std::vector<engine::SolverValue> values;
};

// The statements of a part's "Simple" text. Throws knowteam::InputError naming the part's origin,
// line and column for text it cannot read or a name the part does not know.
std::vector<DomainStatement> readSimpleText(const engine::ConstraintPart& part);

// Equal as domain values: numbers by value (3 == 3.0), symbols by text.
bool sameValue(const engine::SolverValue& a, const engine::SolverValue& b);

}  // namespace knowteam::solvers::simple
