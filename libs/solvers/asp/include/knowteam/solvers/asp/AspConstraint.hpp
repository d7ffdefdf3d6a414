#pragma once

#include <functional>
#include <string>

#include "knowteam/engine/constraints/Solver.hpp"
#include "knowteam/solvers/asp/AspText.hpp"

namespace knowteam::solvers::asp {

// The problem-wide ASP variable of a solver variable, "KT_<index>". Code that builds an
// AspConstraint writes it for a variable it takes from the part, e.g. one agent's copy of a
// quantified sort (ConstraintPart::quantified). Text must not use KT_<n> for anything else.
std::string aspVariable(const engine::SolverVariable& variable);

// An ASP constraint written in C++ (ConstraintPart::code): the same body and optimisation text as
// a condition string, built in code when the query is composed, e.g. one literal per pair of
// agents for an agent-quantified variable. Names of the part (ConstraintPart::names) and
// quantifier sorts are renamed as in a condition string.
class AspConstraint : public engine::Constraint {
 public:
  using Builder = std::function<AspText(const engine::ConstraintPart&)>;

  explicit AspConstraint(AspText text);
  explicit AspConstraint(Builder builder);

  AspText text(const engine::ConstraintPart& part) const { return builder_(part); }

 private:
  Builder builder_;
};

}  // namespace knowteam::solvers::asp
