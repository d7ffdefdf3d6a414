#pragma once

#include <functional>

#include "knowteam/engine/constraints/Solver.hpp"
#include "knowteam/solvers/csp/CspBuilder.hpp"

namespace knowteam::solvers::csp {

// A constraint for the CSP solver written in C++, registered for a condition in place of text.
// The function gets the builder and the part: part.variables / part.names for free variables,
// part.quantified for every agent's copies of a quantifier's sorts. For example, every two agents
// at least d apart:
//   CspConstraint([d](CspBuilder& b, const engine::ConstraintPart& part) {
//     const auto& agents = part.quantified.at(0).agents;  // sorts: x, y
//     for (i < j) b.require(pow(b.term(x_i) - b.term(x_j), 2) + ... >= d * d);
//   });
class CspConstraint : public engine::Constraint {
 public:
  using Function = std::function<void(CspBuilder&, const engine::ConstraintPart&)>;
  explicit CspConstraint(Function function) : function_(std::move(function)) {}

  void apply(CspBuilder& builder, const engine::ConstraintPart& part) const {
    function_(builder, part);
  }

 private:
  Function function_;
};

}  // namespace knowteam::solvers::csp
