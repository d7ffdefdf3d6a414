#include "knowteam/solvers/asp/AspSolver.hpp"

#include <algorithm>
#include <memory>
#include <optional>

#include "AspQueryProgram.hpp"
#include "AspValue.hpp"
#include "QueryCache.hpp"
#include "knowteam/core/Error.hpp"

namespace knowteam::solvers::asp {

namespace {

// Turns the query off again however the solve ends.
class ActiveQuery {
 public:
  ActiveQuery(QueryCache& cache, QueryCache::Lease lease)
      : cache_(cache), lease_(std::move(lease)) {}
  ~ActiveQuery() { cache_.deactivate(lease_); }
  ActiveQuery(const ActiveQuery&) = delete;
  ActiveQuery& operator=(const ActiveQuery&) = delete;
  const QueryCache::Lease& lease() const { return lease_; }

 private:
  QueryCache& cache_;
  QueryCache::Lease lease_;
};

kb::FilterQuery chosenTemplate(std::size_t arity) {
  std::vector<Clingo::Symbol> arguments(arity, kb::wildcard());
  return kb::FilterQuery({Clingo::Function(kChosenAtom, arguments)});
}

}  // namespace

AspSolver::AspSolver(kb::KnowledgeBase& kb, AspSolverOptions options)
    : queries_(std::make_unique<QueryCache>(kb, options.cachedQueries)) {}

AspSolver::~AspSolver() = default;

std::string AspSolver::queryProgram(const engine::ConstraintProblem& problem) {
  return composeQuery(problem).rules;
}

bool AspSolver::existsSolution(const engine::ConstraintProblem& problem) {
  return solve(problem, false).found;
}

engine::Solution AspSolver::getSolution(const engine::ConstraintProblem& problem) {
  return solve(problem, true);
}

engine::Solution AspSolver::solve(const engine::ConstraintProblem& problem, bool optimise) {
  const auto program = composeQuery(problem);  // throws before the knowledge base is touched
  engine::Solution solution;
  solution.values.resize(problem.variables.size());
  for (const auto* queried : problem.queried) {
    const auto index = queried->description().index;
    if (std::find(program.tuple.begin(), program.tuple.end(), index) == program.tuple.end()) {
      solution.message = "no ASP constraint binds variable '" + queried->description().name + "'";
      return solution;
    }
  }

  std::lock_guard lock(mutex_);
  std::optional<ActiveQuery> active;
  try {
    active.emplace(*queries_,
                   queries_->activate(program.rules, chosenTemplate(program.tuple.size())));
  } catch (const InputError& e) {
    throw InputError("the ASP query composed of " + program.origins +
                         " is refused by the knowledge base: " + e.message(),
                     Location::ofElement(program.origins));
  }
  kb::SolveOptions options;
  options.models = 1;
  options.optimalOnly = optimise && program.optimises;
  const auto result = queries_->knowledgeBase().solve(options);
  if (result.models.empty()) {
    solution.message = "the knowledge base has no model";
    return solution;
  }
  const auto chosen = active->lease().matches->at(result.solveNumber);
  if (chosen.empty()) {
    solution.message = "no tuple satisfies the ASP constraints of " + program.origins;
    return solution;
  }
  const auto tuple = chosen.front();
  const auto arguments = tuple.type() == Clingo::SymbolType::Function
                             ? tuple.arguments()
                             : Clingo::SymbolSpan{nullptr, std::size_t{0}};
  for (std::size_t i = 0; i < program.tuple.size() && i < arguments.size(); ++i) {
    solution.values[program.tuple[i]] = toSolverValue(arguments[i]);
  }
  solution.found = true;
  const auto& costs = result.models.front().costs;
  if (program.optimises && !costs.empty()) {
    solution.utility = -static_cast<double>(costs.front());
  }
  return solution;
}

}  // namespace knowteam::solvers::asp
