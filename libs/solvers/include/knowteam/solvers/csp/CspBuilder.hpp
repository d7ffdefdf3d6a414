#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "knowteam/engine/constraints/Solver.hpp"
#include "knowteam/solvers/csp/Problem.hpp"

namespace knowteam::solvers::csp {

// Collects what the parts of one composed problem say (CspConstraint code and "CSP" text alike):
// the terms of the problem's variables, the formulas required, utilities (summed) and domains
// (intersected). The variable with index i in the ConstraintProblem is Term::variable(i).
class CspBuilder {
 public:
  explicit CspBuilder(const engine::ConstraintProblem& problem);

  // The term of a variable of this problem. Throws knowteam::InputError naming the current part
  // for a variable of another problem.
  Term term(const engine::SolverVariable* variable) const;
  void require(Formula formula);
  void maximise(Term utility);  // added to the utilities of the other parts
  // Narrows the variable's domain to its intersection with `domain`. Throws InputError for an
  // empty or non-finite domain.
  void domain(const engine::SolverVariable* variable, Domain domain);

  // The origin named in errors (the part being read).
  void setOrigin(std::string origin) { origin_ = std::move(origin); }
  const std::string& origin() const { return origin_; }

  // The problem: one csp variable per problem variable, in index order, with its domain or
  // `defaultDomain`. Sets `emptyDomain` (and returns an unconstrained problem) when the parts'
  // domains of a variable do not meet.
  Problem build(Domain defaultDomain, std::string& emptyDomain) const;
  // The domain of variable i as build() gives it.
  Domain domainOf(std::size_t index, Domain defaultDomain) const;

 private:
  std::size_t indexOf(const engine::SolverVariable* variable) const;

  const engine::ConstraintProblem* problem_;
  std::string origin_;
  std::vector<Formula> required_;
  std::vector<Term> utilities_;
  std::vector<std::optional<Domain>> domains_;
};

}  // namespace knowteam::solvers::csp
