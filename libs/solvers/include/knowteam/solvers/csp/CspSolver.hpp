#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "knowteam/core/Clock.hpp"
#include "knowteam/solvers/csp/Problem.hpp"
#include "knowteam/solvers/csp/Violation.hpp"

namespace knowteam::solvers::csp {

struct CspOptions {
  std::uint64_t seed = 1;               // random restarts are drawn from this seed
  std::size_t maxEvaluations = 200000;  // gradient evaluations over all restarts
  std::size_t maxRestarts = 50;
  std::size_t iterationsPerRestart = 400;  // RPROP steps searching for a solution
  std::size_t utilityIterations = 300;     // RPROP steps improving the utility of a solution
  double penalty = 1e4;                    // weight of the violation while improving utility
  ViolationOptions violation;
  // Wall-time budget through a Clock (none when clock is null or maxTime is zero).
  const Clock* clock = nullptr;
  Duration maxTime = Duration::zero();
};

struct CspResult {
  bool satisfied = false;
  std::vector<double> values;     // best point found (a solution when satisfied)
  std::optional<double> utility;  // of values, when the problem has a utility and satisfied
  double violation = 0.0;         // v(values); 0 exactly when satisfied
  std::size_t evaluations = 0;
  std::size_t restarts = 0;
  std::size_t solutionsFound = 0;  // restarts that ended in a solution
};

// The continuous CSP solver of thesis §3.2.5: the formula is lowered to a violation term,
// differentiated automatically (reverse mode), and minimised with RPROP (iRPROP-) from random
// restarts within the domains; seeds (e.g. a previous solution, or teammates' solutions) are tried
// first. With a utility, every solution is then moved uphill on the utility while staying feasible,
// and the best is returned. Incomplete like every local method: no solution found does not prove
// that none exists. Deterministic for a given seed and evaluation budget.
class CspSolver {
 public:
  explicit CspSolver(CspOptions options = {}) : options_(options) {}

  CspResult solve(const Problem& problem, const std::vector<std::vector<double>>& seeds = {}) const;
  // Stops at the first solution and ignores the utility.
  bool existsSolution(const Problem& problem,
                      const std::vector<std::vector<double>>& seeds = {}) const;

  const CspOptions& options() const { return options_; }

 private:
  CspResult run(const Problem& problem, const std::vector<std::vector<double>>& seeds,
                bool optimise) const;
  CspOptions options_;
};

}  // namespace knowteam::solvers::csp
