#pragma once

#include "knowteam/engine/constraints/Solver.hpp"
#include "knowteam/solvers/csp/CspBuilder.hpp"

namespace knowteam::solvers::csp {

// Reads a part's "CSP" text (statements separated by ';': `x in [lo, hi]`, `maximise <term>`, or
// a formula) into the builder. Throws knowteam::InputError naming the part's origin, line and
// column.
void readCspText(const engine::ConstraintPart& part, CspBuilder& builder);

}  // namespace knowteam::solvers::csp
