#pragma once

#include "knowteam/solvers/csp/Formula.hpp"
#include "knowteam/solvers/csp/Term.hpp"

namespace knowteam::solvers::csp {

struct ViolationOptions {
  double tolerance = 1e-6;  // a = b holds when |a - b| <= tolerance
  double margin = 1e-6;     // a < b holds when a <= b - margin; a != b when |a - b| >= margin
};

// Lowers a formula to a term v(x) >= 0 that is exactly 0 where the formula holds and grows with
// the distance from it: a <= b becomes max(0, a - b), a conjunction the sum of its parts, a
// disjunction their minimum; negations are pushed down to the comparisons first. Minimising v with
// a gradient method searches for a solution; v(x) == 0 is the test that one was found.
Term violation(const Formula& formula, const ViolationOptions& options = {});

}  // namespace knowteam::solvers::csp
