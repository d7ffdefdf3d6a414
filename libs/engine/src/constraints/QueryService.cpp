#include "QueryService.hpp"

#include "knowteam/core/Error.hpp"

namespace knowteam::engine {

void QueryService::registerSolver(std::string name, std::shared_ptr<Solver> solver) {
  if (name.empty() || !solver) {
    throw InputError("a solver needs a name and an instance");
  }
  std::lock_guard lock(solversMutex_);
  solvers_.insert_or_assign(std::move(name), std::move(solver));
}

std::shared_ptr<Solver> QueryService::solver(const std::string& name) const {
  std::lock_guard lock(solversMutex_);
  const auto it = solvers_.find(name);
  return it == solvers_.end() ? nullptr : it->second;
}

void QueryService::beginIteration() {
  std::unique_lock lock(gateMutex_);
  gateCv_.wait(lock, [&] { return composing_ == 0; });
  iterating_ = true;
  engineThread_ = std::this_thread::get_id();
}

void QueryService::endIteration() {
  {
    std::lock_guard lock(gateMutex_);
    iterating_ = false;
    engineThread_ = {};
  }
  gateCv_.notify_all();
}

void QueryService::wake() {
  { std::lock_guard lock(gateMutex_); }
  gateCv_.notify_all();
}

QueryResult QueryService::solve(const RunningPlan& behaviour, const Query& query, bool existsOnly,
                                const std::atomic<bool>& stopping) {
  QueryResult result;
  const auto solver = this->solver(query.solver);
  if (!solver) {
    std::string known;
    {
      std::lock_guard lock(solversMutex_);
      for (const auto& [name, s] : solvers_) {
        known += (known.empty() ? "" : ", ") + name;
      }
    }
    result.error = "no solver '" + query.solver + "' is registered" +
                   (known.empty() ? std::string(" (none is)") : " (registered: " + known + ")");
    return result;
  }

  std::variant<ComposedProblem, std::string> composed;
  {
    std::unique_lock lock(gateMutex_);
    const bool inline_ = iterating_ && engineThread_ == std::this_thread::get_id();
    if (!inline_) {
      gateCv_.wait(lock, [&] { return !iterating_ || stopping.load(); });
      if (stopping.load()) {
        result.error = "the behaviour is being stopped";
        return result;
      }
      ++composing_;
    }
    lock.unlock();
    try {
      composed = composer_(behaviour, query, *solver);
    } catch (const std::exception& e) {
      composed = std::string("cannot compose the problem: ") + e.what();
    }
    if (!inline_) {
      lock.lock();
      --composing_;
      lock.unlock();
      gateCv_.notify_all();
    }
  }
  if (auto* error = std::get_if<std::string>(&composed)) {
    result.error = *error;
    return result;
  }
  auto& c = std::get<ComposedProblem>(composed);
  result.constraintParts = c.problem.parts.size();
  try {
    if (existsOnly) {
      result.found = solver->existsSolution(c.problem);
      return result;
    }
    const Solution solution = solver->getSolution(c.problem);
    if (!solution.found) {
      result.error = solution.message;
      return result;
    }
    if (solution.values.size() != c.problem.variables.size()) {
      result.error = "solver '" + query.solver + "' returned " +
                     std::to_string(solution.values.size()) + " values for " +
                     std::to_string(c.problem.variables.size()) + " variables";
      return result;
    }
    result.found = true;
    result.utility = solution.utility;
    for (std::size_t i = 0; i < query.variables.size(); ++i) {
      const auto& name = query.variables[i];
      if (const auto& v = solution.values[c.named[i]->description().index]) {
        result.values.insert_or_assign(name, *v);
      }
      for (const auto* copy : c.copies[i]) {
        if (const auto& v = solution.values[copy->description().index]) {
          result.agentValues[name].insert_or_assign(*copy->description().agent, *v);
        }
      }
    }
    const TimePoint now = clock_.now();
    for (const auto& [index, key] : c.ownKeys) {
      if (const auto& v = solution.values[index]) {
        results_.storeOwn(key, *v, now);
      }
    }
  } catch (const std::exception& e) {
    result.found = false;
    result.error = e.what();
  }
  return result;
}

}  // namespace knowteam::engine
