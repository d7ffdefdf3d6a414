#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <variant>

#include "ProblemComposer.hpp"
#include "SolverResults.hpp"
#include "knowteam/core/Clock.hpp"
#include "knowteam/engine/constraints/Query.hpp"
#include "knowteam/engine/constraints/Solver.hpp"

namespace knowteam::engine {

// Behaviours' queries (thesis §3.2.4): composes the problem from the running-plan tree between
// engine iterations (the tree does not change while it is read; a query from a behaviour run
// inline by the engine composes at once), solves it outside every engine lock, keeps the result to
// share with the team and as the next seed. A query from a behaviour being stopped gives up.
class QueryService {
 public:
  using Composer = std::function<std::variant<ComposedProblem, std::string>(
      const RunningPlan& behaviour, const Query& query, Solver& solver)>;

  QueryService(AgentId self, Clock& clock) : results_(self), clock_(clock) {}

  void setComposer(Composer composer) { composer_ = std::move(composer); }
  void registerSolver(std::string name, std::shared_ptr<Solver> solver);
  std::shared_ptr<Solver> solver(const std::string& name) const;

  // The engine's iteration: waits for compositions in progress, then keeps new ones out.
  void beginIteration();
  void endIteration();
  // Wakes queries waiting for the iteration to end (a behaviour is being stopped).
  void wake();

  QueryResult solve(const RunningPlan& behaviour, const Query& query, bool existsOnly,
                    const std::atomic<bool>& stopping);

  SolverResults& results() { return results_; }

 private:
  mutable std::mutex solversMutex_;
  std::map<std::string, std::shared_ptr<Solver>, std::less<>> solvers_;
  Composer composer_;
  SolverResults results_;
  Clock& clock_;

  std::mutex gateMutex_;
  std::condition_variable gateCv_;
  bool iterating_ = false;
  int composing_ = 0;
  std::thread::id engineThread_;
};

}  // namespace knowteam::engine
