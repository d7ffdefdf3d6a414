#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <stop_token>
#include <string>
#include <thread>
#include <vector>

#include "knowteam/core/Clock.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/core/Logger.hpp"
#include "knowteam/engine/allocation/RoleAllocator.hpp"
#include "knowteam/engine/allocation/TaskAllocator.hpp"
#include "knowteam/engine/constraints/Solver.hpp"
#include "knowteam/engine/model/Model.hpp"
#include "knowteam/engine/runtime/EngineOptions.hpp"
#include "knowteam/engine/runtime/ImplementationRegistry.hpp"
#include "knowteam/engine/runtime/Rule.hpp"
#include "knowteam/engine/runtime/RunningPlan.hpp"
#include "knowteam/engine/runtime/Snapshot.hpp"
#include "knowteam/engine/sync/SyncModule.hpp"
#include "knowteam/engine/team/TeamChannel.hpp"

namespace knowteam::engine {

class RuleBook;
class QueryService;

// The seams an engine is built with; null members get the single-agent defaults. They are not
// owned and must outlive the engine.
struct EngineSeams {
  TaskAllocator* taskAllocator = nullptr;
  RoleAllocator* roleAllocator = nullptr;
  SyncModule* syncModule = nullptr;
  TeamChannel* teamChannel = nullptr;
};

// Raised at start when behaviours, conditions, utility functions or placeholders have no
// implementation: all of them, by kind, name and id, one a line.
class MissingImplementationError : public InputError {
 public:
  // "N element(s) without an implementation:" and one element a line.
  explicit MissingImplementationError(std::vector<std::string> elements);
  // Each element: kind, name, id and file, as the message has it.
  const std::vector<std::string>& elements() const { return elements_; }

 private:
  std::vector<std::string> elements_;
};

// One agent's ALICA engine: the running-plan tree and the rule book over it (thesis §3.4).
// step() runs exactly one iteration (step mode); start() runs iterations at a frequency on a
// thread of its own, timed by the clock. Time comes only from the clock.
class Engine {
 public:
  // Binds every implementation; throws MissingImplementationError listing all that are missing,
  // InputError for an unknown master plan or role.
  Engine(const model::Model& model, const ImplementationRegistry& registry, Clock& clock,
         EngineOptions options, Logger logger = {}, EngineSeams seams = {});
  ~Engine();
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  // One iteration: collect behaviour outcomes, apply the rules top-down.
  void step();
  // Iterations at `frequency` Hz until stop() (or destruction).
  void start(double frequency);
  void stop();

  // The team changed (agents joined or left, capabilities changed): RoleAlloc applies next.
  void notifyTeamChanged();
  // Makes `solver` answer behaviours' queries for `name` (BehaviourContext::solve), replacing one
  // registered before under that name; any thread, any time. The engine knows solvers only
  // through the Solver interface.
  void registerSolver(std::string name, std::shared_ptr<Solver> solver);

  // The local agent's capabilities changed (e.g. a broken arm): announced, and RoleAlloc
  // applies next in the whole team.
  void setCapabilities(std::map<std::string, std::string> capabilities);

  Snapshot snapshot() const;
  RuleLog& ruleLog() { return log_; }
  Blackboard& world() { return world_; }
  std::uint64_t iteration() const;
  const model::Role* role() const;
  const EngineOptions& options() const { return options_; }
  // Team messages received so far.
  std::size_t receivedMessages() const;
  // The live agents this engine knows, itself included, in id order.
  std::vector<AgentId> team() const;
  // The role of a teammate as this engine sees it (null: unknown or none).
  const model::Role* roleOf(AgentId agent) const;

 private:
  friend class RuleBook;

  const model::Model& model_;
  ImplementationRegistry registry_;
  Clock& clock_;
  EngineOptions options_;
  Logger logger_;
  Blackboard world_;
  RuleLog log_;
  std::unique_ptr<TaskAllocator> ownTaskAllocator_;
  std::unique_ptr<RoleAllocator> ownRoleAllocator_;
  std::unique_ptr<SyncModule> ownSyncModule_;
  EngineSeams seams_;
  std::unique_ptr<QueryService> queries_;  // outlives rules_ (behaviours hold it)
  std::unique_ptr<RuleBook> rules_;

  mutable std::mutex mutex_;
  std::jthread runner_;

  // Team messages wait here, from whatever thread the channel calls on, for the next iteration.
  mutable std::mutex inboxMutex_;
  std::vector<TeamMessage> inbox_;
  std::size_t received_ = 0;
};

}  // namespace knowteam::engine
