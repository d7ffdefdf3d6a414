#pragma once

#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "knowteam/core/AgentId.hpp"
#include "knowteam/engine/model/ElementId.hpp"

namespace knowteam::engine {

// Messages between engines, with the fields the ALICA lineage uses. The team issue fills in the
// rest of the protocol; this engine already sends PlanTreeInfo and RoleSwitch.
struct PlanTreeInfo {
  AgentId sender;
  std::vector<model::ElementId> stateIds;
  std::vector<model::ElementId> succeededEntryPoints;
};
struct RoleSwitch {
  AgentId sender;
  model::ElementId roleId = 0;
};
struct SyncTalk {
  AgentId sender;
  model::ElementId synchronisationId = 0;
  model::ElementId transitionId = 0;
  bool conditionHolds = false;
};
struct SyncReady {
  AgentId sender;
  model::ElementId synchronisationId = 0;
};
struct AllocationAuthorityInfo {
  AgentId sender;
  AgentId authority;
  model::ElementId planId = 0;
  std::vector<std::pair<AgentId, model::ElementId>> entryPoints;
};
struct EngineInfo {
  AgentId sender;
  std::string masterPlan;
  std::string currentPlan;
  std::string currentState;
  std::string currentRole;
};

using TeamMessage = std::variant<PlanTreeInfo, RoleSwitch, SyncTalk, SyncReady,
                                 AllocationAuthorityInfo, EngineInfo>;

// How an engine talks to its team. Adapters for the middleware live beside the middleware; the
// engine never knows the transport.
class TeamChannel {
 public:
  using Receiver = std::function<void(const TeamMessage&)>;
  virtual ~TeamChannel() = default;
  virtual void send(const TeamMessage& message) = 0;
  virtual void setReceiver(Receiver receiver) = 0;
};

}  // namespace knowteam::engine
