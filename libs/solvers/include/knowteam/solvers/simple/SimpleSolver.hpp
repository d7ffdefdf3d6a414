#pragma once

#include "knowteam/engine/constraints/Solver.hpp"

namespace knowteam::solvers::simple {

// The simple solver of thesis §6.2: assigns values from domains, without optimisation (registered
// as "simple"). Parts are text of conditions with plugin "Simple": statements separated by ';' of
// the form
//   x in {a, b, 3, 2.5}        symbols, integers, reals (a quantifier's sort: every agent's copy)
// A variable's domain is the intersection over all parts, in the order of the first. It gets the
// first value of its domain, except that
//   - a free variable keeps the value most teammates share for it, else this agent's previous
//     one, when that is in its domain (agreement in the team);
//   - the agents' copies of one quantifier's sort get distinct values while the domain has enough
//     (agents pick different items), each preferring what its own agent last had.
// A variable without a domain, or with an empty intersection: no solution, with a message.
// Text it cannot read, another plugin, or C++ code throw knowteam::InputError naming the origin.
// Stateless and thread-safe.
class SimpleSolver : public engine::Solver {
 public:
  bool existsSolution(const engine::ConstraintProblem& problem) override;
  engine::Solution getSolution(const engine::ConstraintProblem& problem) override;
};

}  // namespace knowteam::solvers::simple
