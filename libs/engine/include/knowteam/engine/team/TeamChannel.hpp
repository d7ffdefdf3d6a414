#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "knowteam/core/AgentId.hpp"
#include "knowteam/engine/model/ElementId.hpp"

namespace knowteam::engine {

// Messages between engines, as plain values with the fields the ALICA lineage uses
// (libs/net/schemas/EngineMessages.capnp is their wire form).

// Where the sender is in its running-plan tree: the states it occupies, depth-first, each with
// the entry point it holds in that state's plan, and the entry points whose success state it
// reached (TSuccess). Sent when the tree changes, but at least and at most at configured rates.
struct PlanTreeInfo {
  AgentId sender;
  std::vector<model::ElementId> stateIds;
  std::vector<model::ElementId> entryPointIds;  // parallel to stateIds
  std::vector<model::ElementId> succeededEntryPoints;
};

struct EntryPointAgents {
  model::ElementId entryPoint = 0;
  std::vector<AgentId> agents;
};

// The authority's allocation of one plan in one parent state; agents with less authority adopt
// it (conflict handling).
struct AllocationAuthorityInfo {
  AgentId sender;
  model::ElementId planId = 0;
  model::ElementId parentState = 0;  // 0: the master plan
  model::ElementId planType = 0;     // 0: not chosen from a plantype
  AgentId authority;
  std::vector<EntryPointAgents> entryPointAgents;
};

// One row of the synchronisation handshake: `agent` is at `transitionId` and its condition holds
// or not; ack: the sender has received this row from `agent` (thesis §3.1.6).
struct SyncData {
  AgentId agent;
  model::ElementId transitionId = 0;
  bool conditionHolds = false;
  bool ack = false;
};
struct SyncTalk {
  AgentId sender;
  model::ElementId synchronisationId = 0;
  std::vector<SyncData> syncData;
};
// The sender believes that every involved agent knows that every involved agent is ready.
struct SyncReady {
  AgentId sender;
  model::ElementId synchronisationId = 0;
};

struct RoleSwitch {
  AgentId sender;
  model::ElementId roleId = 0;
};

// What a monitor shows about one engine.
struct EngineInfo {
  AgentId sender;
  std::string masterPlan;
  std::string currentPlan;
  std::string currentState;
  std::string currentRole;
  std::string currentTask;
  std::vector<AgentId> agentsWithMe;
};

// Discovery: a newcomer (or an agent that hears from an agent it does not know) asks; every
// agent answers with an announcement, and announces itself periodically anyway.
struct AgentQuery {
  AgentId sender;
  std::uint64_t planHash = 0;
};
struct AgentAnnouncement {
  AgentId sender;
  std::string name;
  std::uint64_t planHash = 0;
  model::ElementId roleId = 0;
  std::map<std::string, std::string> capabilities;
};

// Values a solver found, shared with the team periodically (thesis §6.2): teammates seed their own
// search with them and keep agreed values. `id` is the model variable of a free variable (sort 0),
// or the quantifier of an agent variable with the index of its sort; the value is the sender's own.
struct SolverVar {
  model::ElementId id = 0;
  std::uint8_t sort = 0;
  std::vector<std::uint8_t> value;  // SolverValue::encode()
};
struct SolverResult {
  AgentId sender;
  std::vector<SolverVar> vars;
};

using TeamMessage =
    std::variant<PlanTreeInfo, AllocationAuthorityInfo, SyncTalk, SyncReady, RoleSwitch, EngineInfo,
                 AgentQuery, AgentAnnouncement, SolverResult>;

AgentId senderOf(const TeamMessage& message);
const char* typeName(const TeamMessage& message);

// How an engine talks to its team: broadcast to every reachable teammate. The engine never knows
// the transport (in-process: InProcessTeamNetwork; the middleware's adapter lives beside it).
// The receiver may be called on any thread; the engine queues what it gets and handles it in its
// next iteration.
class TeamChannel {
 public:
  using Receiver = std::function<void(const TeamMessage&)>;
  virtual ~TeamChannel() = default;
  virtual void send(const TeamMessage& message) = 0;
  virtual void setReceiver(Receiver receiver) = 0;
};

}  // namespace knowteam::engine
