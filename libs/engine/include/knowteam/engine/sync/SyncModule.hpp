#pragma once

#include <map>
#include <set>
#include <vector>

#include "knowteam/core/AgentId.hpp"
#include "knowteam/core/Time.hpp"
#include "knowteam/engine/model/Plan.hpp"
#include "knowteam/engine/team/TeamChannel.hpp"

namespace knowteam::engine {

enum class SyncDecision { Wait, Pass, TimedOut };

// Synchronised transitions (STrans, thesis §3.1.6): an agent passes a transition of a
// synchronisation only when every involved agent's condition holds and every one of them knows
// it. The engine asks every iteration it sits in a state with such a transition.
class SyncModule {
 public:
  virtual ~SyncModule() = default;
  // `involved`: the agents at a state with a transition of `sync` (self included, id order).
  virtual SyncDecision ready(const model::Synchronisation& sync,
                             const model::Transition& transition, bool conditionHolds,
                             const std::vector<AgentId>& involved, TimePoint now) = 0;
  // The agent passed a transition of `sync`.
  virtual void passed(const model::Synchronisation& sync, TimePoint now) = 0;
  // A message of the team (SyncTalk, SyncReady); others are ignored.
  virtual void receive(const TeamMessage& message, TimePoint now) = 0;
  // Once an iteration, after the rules.
  virtual void tick(TimePoint now) = 0;
};

// A team of one: the agent's own belief is the mutual belief.
class LocalSyncModule final : public SyncModule {
 public:
  SyncDecision ready(const model::Synchronisation&, const model::Transition&, bool conditionHolds,
                     const std::vector<AgentId>&, TimePoint) override {
    return conditionHolds ? SyncDecision::Pass : SyncDecision::Wait;
  }
  void passed(const model::Synchronisation&, TimePoint) override {}
  void receive(const TeamMessage&, TimePoint) override {}
  void tick(TimePoint) override {}
};

enum class SyncTimeoutPolicy {
  Restart,  // start the handshake over and keep waiting
  Fail,     // the plan fails (PAbort, then the repair rules)
};

struct SyncOptions {
  // A row or a ready heard longer ago than this is stale and forgotten; also how long an agent
  // that passed keeps repeating its SyncReady for teammates that missed it.
  Duration talkTimeout = std::chrono::milliseconds(500);
  // A handshake not completed within this is timed out.
  Duration syncTimeout = std::chrono::seconds(3);
  SyncTimeoutPolicy onTimeout = SyncTimeoutPolicy::Restart;
};

// The three-way handshake over the team channel: (1) talk: each agent broadcasts its row
// (transition, condition holds) every iteration, with the rows it has heard acknowledged;
// (2) when every involved agent's row holds and every involved agent has acknowledged every
// row, it broadcasts SyncReady; (3) it passes when it has a SyncReady from every involved agent.
// Under zero delay, all involved agents pass in the same iteration.
class TeamSyncModule final : public SyncModule {
 public:
  TeamSyncModule(TeamChannel& channel, AgentId self, SyncOptions options = {});

  SyncDecision ready(const model::Synchronisation& sync, const model::Transition& transition,
                     bool conditionHolds, const std::vector<AgentId>& involved,
                     TimePoint now) override;
  void passed(const model::Synchronisation& sync, TimePoint now) override;
  void receive(const TeamMessage& message, TimePoint now) override;
  void tick(TimePoint now) override;

 private:
  struct Row {
    model::ElementId transition = 0;
    bool holds = false;
    TimePoint heard{};
  };
  struct Handshake {
    bool active = false;
    TimePoint started{};
    std::map<AgentId, Row> rows;
    std::map<AgentId, std::set<AgentId>> acks;  // whose rows each agent has acknowledged
    std::map<AgentId, TimePoint> readies;
    bool sentReady = false;
    TimePoint lingerUntil{};  // passed: repeat SyncReady until then
  };
  void forgetStale(Handshake& h, TimePoint now) const;

  TeamChannel& channel_;
  AgentId self_;
  SyncOptions options_;
  std::map<model::ElementId, Handshake> handshakes_;
};

}  // namespace knowteam::engine
