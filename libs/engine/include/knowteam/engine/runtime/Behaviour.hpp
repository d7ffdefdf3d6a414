#pragma once

#include <nlohmann/json.hpp>

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "knowteam/core/Clock.hpp"
#include "knowteam/engine/constraints/Query.hpp"
#include "knowteam/engine/model/Behaviour.hpp"
#include "knowteam/engine/runtime/Blackboard.hpp"

namespace knowteam::engine {

class QueryService;
class RunningPlan;

// What a running behaviour sees: its model element, its parameters (the behaviour configuration
// of this occurrence, thesis §3.2.1), its blackboard, the world blackboard and the clock. It
// reports the outcome with succeed() or fail(); the engine applies BSuccess or BAbort.
class BehaviourContext {
 public:
  BehaviourContext(const model::Behaviour& behaviour, std::map<std::string, nlohmann::json> params,
                   std::shared_ptr<Blackboard> blackboard, Blackboard& world, Clock& clock)
      : behaviour_(behaviour),
        parameters_(std::move(params)),
        blackboard_(std::move(blackboard)),
        world_(world),
        clock_(clock),
        started_(clock.now()) {}

  const model::Behaviour& behaviour() const { return behaviour_; }
  const std::map<std::string, nlohmann::json>& parameters() const { return parameters_; }
  // A parameter, else `fallback`.
  nlohmann::json parameter(const std::string& key, nlohmann::json fallback = nullptr) const;
  Blackboard& blackboard() { return *blackboard_; }
  Blackboard& world() { return world_; }
  Clock& clock() { return clock_; }
  TimePoint startTime() const { return started_; }
  std::size_t runs() const { return runs_; }

  // Values for variables from the solver registered under query.solver (Engine::registerSolver):
  // the engine composes one problem from the active constraints of this behaviour and every plan
  // above it (thesis §3.2.4) and the solver answers. Never throws: a failure is in the result.
  QueryResult solve(const Query& query);
  // Whether the same problem has a solution (no optimisation).
  bool existsSolution(const Query& query);

  void succeed() { outcome_.store(1); }
  void fail() { outcome_.store(2); }
  // Fails with a reason (a behaviour that threw fails so, with what it threw).
  void fail(std::string reason) {
    {
      std::lock_guard lock(reasonMutex_);
      failureReason_ = std::move(reason);
    }
    fail();
  }
  std::string failureReason() const {
    std::lock_guard lock(reasonMutex_);
    return failureReason_;
  }
  // 0: still running, 1: succeeded, 2: failed.
  int outcome() const { return outcome_.load(); }

 private:
  friend class BehaviourRun;
  friend class RuleBook;
  // The engine is stopping this behaviour: a query waiting for the engine gives up.
  void requestStop();

  const model::Behaviour& behaviour_;
  std::map<std::string, nlohmann::json> parameters_;
  std::shared_ptr<Blackboard> blackboard_;
  Blackboard& world_;
  Clock& clock_;
  TimePoint started_;
  std::size_t runs_ = 0;
  std::atomic<int> outcome_{0};
  QueryService* queries_ = nullptr;  // set by the engine; null: no queries (e.g. in unit tests)
  const RunningPlan* node_ = nullptr;
  std::atomic<bool> stopping_{false};
  mutable std::mutex reasonMutex_;
  std::string failureReason_;
};

// A domain-specific behaviour. initialise() when it starts, run() at its frequency while it
// runs, terminate() when the engine stops it. A new instance is made for every start.
class Behaviour {
 public:
  virtual ~Behaviour() = default;
  virtual void initialise(BehaviourContext&) {}
  virtual void run(BehaviourContext& context) = 0;
  virtual void terminate(BehaviourContext&) {}
};

}  // namespace knowteam::engine
