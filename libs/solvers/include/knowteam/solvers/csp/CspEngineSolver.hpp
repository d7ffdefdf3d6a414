#pragma once

#include <string>
#include <vector>

#include "knowteam/engine/constraints/Solver.hpp"
#include "knowteam/solvers/csp/CspSolver.hpp"

namespace knowteam::solvers::csp {

struct CspEngineOptions {
  CspOptions csp;                         // the solver's budgets and seed
  Domain defaultDomain{-1000.0, 1000.0};  // for variables no part gives a domain
  double clusterTolerance = 0.1;          // teammates' values this close (per variable) agree
};

// The continuous CSP solver behind the engine's solver interface (registered as "csp", say).
// A part is either a CspConstraint (C++) or text of the condition with plugin "CSP": statements
// separated by ';', each
//   x in [lo, hi]       a domain (lo and hi constant terms; a quantifier's sort: every agent's
//   copy) maximise <term>     a utility; the utilities of all parts are summed <formula> anything
//   else, in ExpressionParser's syntax
// with names read through the part's names. Text of plugin "Simple" (`x in {1, 2.5}`, numbers
// only) is read too, as x equal to one of the values, so that a plan written for the simple
// solver can be answered by this one. Seeds: this agent's previous solution and teammates'
// shared values, clustered (SeedClusters.hpp), biggest cluster first. Values come back as reals.
// Stateless and thread-safe.
class CspEngineSolver : public engine::Solver {
 public:
  explicit CspEngineSolver(CspEngineOptions options = {}) : options_(options) {}

  bool existsSolution(const engine::ConstraintProblem& problem) override;
  engine::Solution getSolution(const engine::ConstraintProblem& problem) override;

  // The composed csp problem and its seeds; `emptyDomain` says why there is no solution without
  // solving. Throws knowteam::InputError naming the origin of a part it cannot read.
  struct Composed {
    Problem problem;
    std::vector<std::vector<double>> seeds;
    std::string emptyDomain;
  };
  Composed compose(const engine::ConstraintProblem& problem) const;

  const CspEngineOptions& options() const { return options_; }

 private:
  CspEngineOptions options_;
};

}  // namespace knowteam::solvers::csp
