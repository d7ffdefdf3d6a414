#include "knowteam/solvers/asp/AspSolver.hpp"

#include <map>
#include <memory>

#include "AspQueryProgram.hpp"
#include "AspValue.hpp"
#include "knowteam/core/Error.hpp"

namespace knowteam::solvers::asp {

namespace {

// What the query's subscription saw: its matches after each solve that changed them.
struct Matches {
  std::mutex mutex;
  std::map<std::uint64_t, std::vector<Clingo::Symbol>> bySolve;

  // The matches right after solve `number`: the last change at or before it.
  std::vector<Clingo::Symbol> at(std::uint64_t number) {
    std::lock_guard lock(mutex);
    auto it = bySolve.upper_bound(number);
    if (it == bySolve.begin()) {
      return {};
    }
    return std::prev(it)->second;
  }
};

// Unregisters the temporary query however the solve ends.
class TemporaryQuery {
 public:
  TemporaryQuery(kb::KnowledgeBase& kb, kb::QueryId id) : kb_(kb), id_(id) {}
  ~TemporaryQuery() {
    try {
      kb_.unregister(id_);
    } catch (const std::exception&) {
      // already gone (the knowledge base removed it); nothing left to undo
    }
  }
  TemporaryQuery(const TemporaryQuery&) = delete;
  TemporaryQuery& operator=(const TemporaryQuery&) = delete;

 private:
  kb::KnowledgeBase& kb_;
  kb::QueryId id_;
};

kb::FilterQuery chosenTemplate(std::size_t arity) {
  std::vector<Clingo::Symbol> arguments(arity, kb::wildcard());
  return kb::FilterQuery({Clingo::Function(kChosenAtom, arguments)});
}

}  // namespace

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
  auto matches = std::make_shared<Matches>();
  kb::QueryId id = 0;
  try {
    id = kb_.extend(
        program.rules, chosenTemplate(program.tuple.size()), kb::Lifetime::untilUnregistered(),
        [matches](const kb::QueryUpdate& update) {
          std::lock_guard l(matches->mutex);
          matches->bySolve[update.solveNumber] = update.current;
        },
        "ASP query");
  } catch (const InputError& e) {
    throw InputError("the ASP query composed of " + program.origins +
                         " is refused by the knowledge base: " + e.message(),
                     Location::ofElement(program.origins));
  }
  TemporaryQuery temporary(kb_, id);
  kb::SolveOptions options;
  options.models = 1;
  options.optimalOnly = optimise && program.optimises;
  const auto result = kb_.solve(options);
  if (result.models.empty()) {
    solution.message = "the knowledge base has no model";
    return solution;
  }
  const auto chosen = matches->at(result.solveNumber);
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
