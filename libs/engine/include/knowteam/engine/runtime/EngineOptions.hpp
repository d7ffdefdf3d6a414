#pragma once

#include <map>
#include <string>

#include "knowteam/core/AgentId.hpp"
#include "knowteam/core/Time.hpp"
#include "knowteam/engine/sync/SyncModule.hpp"

namespace knowteam::engine {

enum class BehaviourThreading {
  Inline,   // behaviours run on the engine thread, inside step(): deterministic (tests, simulation)
  Threads,  // each running behaviour on a thread of its own, at its frequency
  Pool,     // behaviours share EngineOptions::poolThreads worker threads, at their frequencies
};

struct EngineOptions {
  AgentId agent{1};
  std::string masterPlan;  // name of the top-level plan
  // Role name (a fixed role, Alica.yaml's DefaultRole); empty: roles from capabilities
  // (CapabilityRoleAllocator), which for an agent alone is the first role of the default set.
  std::string role;
  BehaviourThreading threading = BehaviourThreading::Inline;
  std::size_t poolThreads = 4;  // BehaviourThreading::Pool
  // Rule applications per running plan and iteration (ALICA's MaxRuleApplications).
  int maxRuleApplications = 20;
  // Retry counts of the repair rules: BRedo restarts a failed behaviour this many times before
  // BProp; PRedo restarts a failed plan's task this many times, PReplace then re-allocates this
  // many times, before PProp hands the failure to the parent.
  int behaviourRetries = 1;
  int planRedoRetries = 1;
  int planReplaceRetries = 1;
  // Adapt re-evaluates allocations this often (0: never).
  Duration adaptPeriod = std::chrono::seconds(1);
  // Utility weights of the priority and similarity summands (thesis §3.4.3).
  double priorityWeight = 1.0;
  double similarityWeight = 0.1;
  // Placeholder name -> name of the plan or behaviour that implements it.
  std::map<std::string, std::string> placeholders;
  // Fallbacks for elements without an implementation (e.g. "Idle", "AlwaysFalse"); empty: a
  // missing implementation is an error at start.
  std::string defaultBehaviour;
  std::string defaultCondition;
  // When true, a plan without a registered utility function is reported at start.
  bool requireUtilityFunctions = false;

  // The team (used when EngineSeams::teamChannel is set; thesis §3.4.1).
  std::string agentName;                            // for logs and monitors
  std::map<std::string, std::string> capabilities;  // what role allocation matches roles with
  Duration agentTimeout = std::chrono::seconds(1);  // a teammate silent this long is dropped
  Duration announcePeriod = std::chrono::milliseconds(250);  // AgentAnnouncement heartbeat
  // Plan-tree broadcasts: when the tree changes, but at most once per minimum interval and at
  // least once per maximum interval.
  Duration planTreeMinInterval = std::chrono::milliseconds(30);
  Duration planTreeMaxInterval = std::chrono::milliseconds(250);
  // How long the observed allocation of a plan may disagree with the local agent's before the
  // authority (the agent with the lowest id in the plan's context) decides, and how long an
  // authority's decision then overrides the agent's own allocation.
  Duration conflictTimeout = std::chrono::milliseconds(300);
  Duration authorityHold = std::chrono::seconds(2);
  SyncOptions sync;  // synchronised transitions (TeamSyncModule)
  // Solver results (thesis §6.2): how often this agent shares what its queries found, and how long
  // a result (its own or a teammate's) counts before it is forgotten.
  Duration solverResultPeriod = std::chrono::milliseconds(100);
  Duration solverResultLifetime = std::chrono::seconds(1);
};

}  // namespace knowteam::engine
