#include "knowteam/solvers/csp/CspSolver.hpp"

#include <algorithm>
#include <random>

#include "Rprop.hpp"
#include "knowteam/solvers/csp/Tape.hpp"

namespace knowteam::solvers::csp {

namespace {

std::vector<double> clamped(const std::vector<double>& seed, const std::vector<Domain>& domains) {
  std::vector<double> x(domains.size());
  for (std::size_t i = 0; i < domains.size(); ++i) {
    const double v = i < seed.size() ? seed[i] : 0.5 * (domains[i].lower + domains[i].upper);
    x[i] = std::clamp(v, domains[i].lower, domains[i].upper);
  }
  return x;
}

}  // namespace

bool CspSolver::existsSolution(const Problem& problem,
                               const std::vector<std::vector<double>>& seeds) const {
  return run(problem, seeds, false).satisfied;
}

CspResult CspSolver::solve(const Problem& problem,
                           const std::vector<std::vector<double>>& seeds) const {
  return run(problem, seeds, problem.utility().has_value());
}

CspResult CspSolver::run(const Problem& problem, const std::vector<std::vector<double>>& seeds,
                         bool optimise) const {
  const auto& domains = problem.domains();
  const std::size_t n = domains.size();
  Tape violationTape(violation(problem.constraint(), options_.violation));
  std::optional<Tape> utilityTape;
  if (optimise) {
    utilityTape.emplace(*problem.utility());
  }
  if (violationTape.variablesUsed() > n || (utilityTape && utilityTape->variablesUsed() > n)) {
    throw std::invalid_argument("csp: a term uses a variable the problem does not have");
  }

  std::mt19937_64 rng(options_.seed);
  const bool timed = options_.clock != nullptr && options_.maxTime > Duration::zero();
  const TimePoint deadline = timed ? options_.clock->now() + options_.maxTime : TimePoint{};
  const auto outOfBudget = [&](std::size_t evaluations) {
    return evaluations >= options_.maxEvaluations || (timed && options_.clock->now() >= deadline);
  };

  CspResult result;
  double bestViolation = std::numeric_limits<double>::infinity();
  std::vector<double> gradient(n);
  std::vector<double> utilityGradient(n);
  detail::Rprop rprop(domains);

  const auto findSolution = [&](std::span<const double> x, std::span<double> g) {
    return violationTape.gradient(x, g);
  };
  const auto improveUtility = [&](std::span<const double> x, std::span<double> g) {
    const double v = violationTape.gradient(x, g);
    const double u = utilityTape->gradient(x, utilityGradient);
    for (std::size_t i = 0; i < n; ++i) {
      g[i] = options_.penalty * g[i] - utilityGradient[i];
    }
    return options_.penalty * v - u;
  };

  while (result.restarts < options_.maxRestarts && !outOfBudget(result.evaluations)) {
    std::vector<double> x;
    if (result.restarts < seeds.size()) {
      x = clamped(seeds[result.restarts], domains);
    } else {
      x.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        x[i] = std::uniform_real_distribution<double>(domains[i].lower, domains[i].upper)(rng);
      }
    }
    ++result.restarts;

    const std::size_t budget =
        std::min(options_.iterationsPerRestart, options_.maxEvaluations - result.evaluations);
    result.evaluations += rprop.minimise(findSolution, x, budget, [&](double v, auto) {
      return v == 0.0 || (timed && options_.clock->now() >= deadline);
    });
    const double v = violationTape.value(x);
    if (v != 0.0) {
      if (!result.satisfied && v < bestViolation) {
        bestViolation = v;
        result.values = x;
        result.violation = v;
      }
      continue;
    }
    ++result.solutionsFound;
    if (!optimise) {
      result.satisfied = true;
      result.values = std::move(x);
      result.violation = 0.0;
      return result;
    }

    // Move uphill on the utility, remembering the best feasible point passed on the way.
    std::vector<double> best = x;
    double bestUtility = utilityTape->value(x);
    const std::size_t uphill =
        std::min(options_.utilityIterations, options_.maxEvaluations - result.evaluations);
    result.evaluations += rprop.minimise(improveUtility, x, uphill, [&](double, auto point) {
      if (violationTape.value(point) == 0.0) {
        const double u = utilityTape->value(point);
        if (u > bestUtility) {
          bestUtility = u;
          best.assign(point.begin(), point.end());
        }
      }
      return timed && options_.clock->now() >= deadline;
    });
    if (!result.satisfied || bestUtility > *result.utility) {
      result.satisfied = true;
      result.values = std::move(best);
      result.utility = bestUtility;
      result.violation = 0.0;
    }
  }
  return result;
}

}  // namespace knowteam::solvers::csp
