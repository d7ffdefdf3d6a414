#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "knowteam/core/Logger.hpp"
#include "knowteam/core/Time.hpp"
#include "knowteam/engine/model/Model.hpp"
#include "knowteam/engine/team/TeamChannel.hpp"

namespace knowteam::engine {

// What one agent knows about one teammate.
struct Teammate {
  AgentId id;
  std::string name;
  std::map<std::string, std::string> capabilities;
  model::ElementId roleId = 0;  // from its RoleSwitch or announcement; 0: unknown
  TimePoint lastHeard{};
  bool hasTree = false;
  PlanTreeInfo tree;  // its last plan-tree broadcast
  TimePoint treeHeard{};
};

// The local view of the team (thesis §3.4.1): who is there, alive by the last message heard
// within the timeout (on the Clock), and where each teammate is in the plan tree. Agents are
// learnt from their announcements; an agent running another plan set (different plan hash) is
// ignored, with one log line. Not thread-safe: the engine calls it from its iteration.
class TeamObserver {
 public:
  TeamObserver(AgentId self, std::uint64_t planHash, Duration timeout, Logger logger = {});

  // Handles one message; true when the team's composition or capabilities changed.
  bool receive(const TeamMessage& message, TimePoint now);
  // Drops teammates silent for longer than the timeout; true when any was dropped.
  bool expire(TimePoint now);
  // Whether `message` came from an agent this observer has not met (the engine then asks).
  bool fromStranger(const TeamMessage& message) const;

  AgentId self() const { return self_; }
  // Grows whenever what the observer knows about positions or membership changes.
  std::uint64_t version() const { return version_; }
  // Every live agent, self included, in id order.
  std::vector<AgentId> agents() const;
  const Teammate* find(AgentId id) const;
  const std::map<AgentId, Teammate>& teammates() const { return teammates_; }

  // Teammates whose last tree shows them in state `stateId` (the optimistic assumption: a
  // teammate is where it said it went until it says otherwise).
  std::vector<AgentId> inState(model::ElementId stateId) const;
  // The entry point of `plan` the teammate's tree shows it in, if any.
  const model::EntryPoint* entryPointIn(AgentId id, const model::Plan& plan) const;
  // Entry points of `plan` that teammates reported as succeeded, one element per teammate.
  std::vector<const model::EntryPoint*> succeededIn(const model::Plan& plan) const;

 private:
  AgentId self_;
  std::uint64_t planHash_;
  Duration timeout_;
  Logger logger_;
  std::map<AgentId, Teammate> teammates_;
  std::set<AgentId> incompatible_;  // logged once each
  std::uint64_t version_ = 0;
};

}  // namespace knowteam::engine
