#include "knowteam/solvers/csp/CspEngineSolver.hpp"

#include <algorithm>
#include <random>

#include "../simple/SimpleText.hpp"
#include "../text/PartVariables.hpp"
#include "../text/Statements.hpp"
#include "CspText.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/solvers/csp/CspConstraint.hpp"
#include "knowteam/solvers/csp/SeedClusters.hpp"

namespace knowteam::solvers::csp {

namespace {

// The simple solver's finite domains `x in {1, 2.5}`, when they are numbers: x within their range
// and equal to one of them. So a plan written for the simple solver can be answered by this one.
void readFiniteDomains(const engine::ConstraintPart& part, CspBuilder& builder) {
  for (const auto& statement : simple::readSimpleText(part)) {
    std::vector<double> numbers;
    for (const auto& value : statement.values) {
      const auto number = value.number();
      if (!number) {
        throw InputError(
            "the CSP solver takes only numbers, not the symbol '" + value.toString() + "'",
            Location(part.origin));
      }
      numbers.push_back(*number);
    }
    for (const auto* variable : statement.variables) {
      if (!numbers.empty()) {
        builder.domain(variable, {*std::min_element(numbers.begin(), numbers.end()),
                                  *std::max_element(numbers.begin(), numbers.end())});
      }
      std::vector<Formula> choices;
      for (const double number : numbers) {
        choices.push_back(equal(builder.term(variable), number));
      }
      builder.require(Formula::any(std::move(choices)));
    }
  }
}

void readPart(const engine::ConstraintPart& part, CspBuilder& builder) {
  builder.setOrigin(part.origin);
  if (part.code) {
    const auto* code = dynamic_cast<const CspConstraint*>(part.code.get());
    if (code == nullptr) {
      throw InputError(
          "the C++ constraint of this condition is not a csp::CspConstraint "
          "(code for another solver)",
          Location(part.origin));
    }
    code->apply(builder, part);
    return;
  }
  if (text::trim(text::constraintText(part)).empty()) {
    return;  // a condition without constraints contributes nothing
  }
  if (text::hasPlugin(part, "Simple")) {
    readFiniteDomains(part, builder);
    return;
  }
  if (!text::hasPlugin(part, "CSP")) {
    throw InputError("the constraint is written for plugin '" + part.condition->pluginName +
                         "', the CSP solver reads plugins 'CSP' and 'Simple' (numbers)",
                     Location(part.origin));
  }
  readCspText(part, builder);
}

// This agent's previous solution first, then every teammate's values, in agent id order.
std::vector<SeedVote> votesOf(const engine::ConstraintProblem& problem) {
  std::map<AgentId, std::map<std::size_t, double>> byAgent;
  for (const auto& [index, known] : problem.teamValues) {
    for (const auto& k : known) {
      if (k.agent == problem.self) {
        continue;  // the previous solution speaks for this agent
      }
      if (const auto v = k.value.number()) {
        byAgent[k.agent][index] = *v;
      }
    }
  }
  std::vector<SeedVote> votes;
  SeedVote own{problem.self, {}};
  for (const auto& [index, value] : problem.previous) {
    if (const auto v = value.number(); v && index < problem.variables.size()) {
      own.values[index] = *v;
    }
  }
  if (!own.values.empty()) {
    votes.push_back(std::move(own));
  }
  for (auto& [agent, values] : byAgent) {
    votes.push_back({agent, std::move(values)});
  }
  return votes;
}

}  // namespace

CspEngineSolver::Composed CspEngineSolver::compose(const engine::ConstraintProblem& problem) const {
  CspBuilder builder(problem);
  for (const auto& part : problem.parts) {
    readPart(part, builder);
  }
  Composed out;
  out.problem = builder.build(options_.defaultDomain, out.emptyDomain);
  if (!out.emptyDomain.empty()) {
    return out;
  }

  // Values a cluster does not give are drawn at random (from the options' seed) in the domain.
  std::mt19937_64 rng(options_.csp.seed ^ 0x9e3779b97f4a7c15ULL);
  const std::size_t n = problem.variables.size();
  for (const auto& cluster : clusterSeeds(votesOf(problem), options_.clusterTolerance)) {
    std::vector<double> seed(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Domain d = out.problem.domain(i);
      const auto given = cluster.values.find(i);
      seed[i] = given != cluster.values.end()
                    ? std::clamp(given->second, d.lower, d.upper)
                    : std::uniform_real_distribution<double>(d.lower, d.upper)(rng);
    }
    out.seeds.push_back(std::move(seed));
  }
  return out;
}

bool CspEngineSolver::existsSolution(const engine::ConstraintProblem& problem) {
  const Composed composed = compose(problem);
  if (!composed.emptyDomain.empty()) {
    return false;
  }
  return CspSolver(options_.csp).existsSolution(composed.problem, composed.seeds);
}

engine::Solution CspEngineSolver::getSolution(const engine::ConstraintProblem& problem) {
  const Composed composed = compose(problem);
  engine::Solution solution;
  solution.values.resize(problem.variables.size());
  if (!composed.emptyDomain.empty()) {
    solution.message = composed.emptyDomain;
    return solution;
  }
  const CspResult result = CspSolver(options_.csp).solve(composed.problem, composed.seeds);
  if (!result.satisfied) {
    solution.message = "csp: no solution found in " + std::to_string(result.restarts) +
                       " restarts and " + std::to_string(result.evaluations) +
                       " evaluations (least violation " + std::to_string(result.violation) + ")";
    return solution;
  }
  solution.found = true;
  for (std::size_t i = 0; i < result.values.size() && i < solution.values.size(); ++i) {
    solution.values[i] = engine::SolverValue::real(result.values[i]);
  }
  solution.utility = result.utility;
  return solution;
}

}  // namespace knowteam::solvers::csp
