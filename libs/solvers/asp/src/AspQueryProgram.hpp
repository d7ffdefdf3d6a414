#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "knowteam/engine/constraints/Solver.hpp"

namespace knowteam::solvers::asp {

inline constexpr const char* kSolutionAtom = "knowteam_sol";
inline constexpr const char* kChosenAtom = "knowteam_chosen";

// The one extension query a problem becomes (see AspSolver).
struct AspQueryProgram {
  std::string rules;
  std::vector<std::size_t> tuple;  // problem variable indices, in argument order
  bool optimises = false;
  std::string origins;  // the parts' origins, "; "-separated, for messages
};

// Composes the query. Throws InputError naming the part's origin for a part that is no ASP
// constraint, a variable name that is no ASP variable, a body clingo cannot parse.
AspQueryProgram composeQuery(const engine::ConstraintProblem& problem);

}  // namespace knowteam::solvers::asp
