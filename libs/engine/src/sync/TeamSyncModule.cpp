#include <algorithm>

#include "knowteam/engine/sync/SyncModule.hpp"

namespace knowteam::engine {

TeamSyncModule::TeamSyncModule(TeamChannel& channel, AgentId self, SyncOptions options)
    : channel_(channel), self_(self), options_(options) {}

void TeamSyncModule::forgetStale(Handshake& h, TimePoint now) const {
  const auto stale = [&](TimePoint heard) { return now - heard > options_.talkTimeout; };
  for (auto it = h.rows.begin(); it != h.rows.end();) {
    if (it->first != self_ && stale(it->second.heard)) {
      h.acks.erase(it->first);
      it = h.rows.erase(it);
    } else {
      ++it;
    }
  }
  std::erase_if(h.readies, [&](const auto& r) { return r.first != self_ && stale(r.second); });
}

SyncDecision TeamSyncModule::ready(const model::Synchronisation& sync,
                                   const model::Transition& transition, bool conditionHolds,
                                   const std::vector<AgentId>& involved, TimePoint now) {
  Handshake& h = handshakes_[sync.id];
  forgetStale(h, now);
  h.rows[self_] = {transition.id, conditionHolds, now};
  if (!conditionHolds) {
    // Not (or no longer) ready: say so; the handshake and its timeout start when it holds.
    h.active = false;
    h.sentReady = false;
    h.readies.erase(self_);
    channel_.send(SyncTalk{self_, sync.id, {{self_, transition.id, false, false}}});
    return SyncDecision::Wait;
  }
  if (!h.active) {
    h.active = true;
    h.started = now;
    h.sentReady = false;
    h.readies.erase(self_);
  }
  // Talk: my row, and every row I have heard, acknowledged.
  SyncTalk talk{self_, sync.id, {}};
  for (const auto& [agent, row] : h.rows) {
    talk.syncData.push_back({agent, row.transition, row.holds, agent != self_});
  }
  std::set<AgentId>& mine = h.acks[self_];
  mine.clear();
  for (const auto& [agent, row] : h.rows) {
    mine.insert(agent);
  }
  channel_.send(talk);

  const bool allHold = std::all_of(involved.begin(), involved.end(), [&](AgentId a) {
    const auto it = h.rows.find(a);
    return it != h.rows.end() && it->second.holds;
  });
  const bool allKnow = std::all_of(involved.begin(), involved.end(), [&](AgentId a) {
    const auto it = h.acks.find(a);
    return it != h.acks.end() && std::all_of(involved.begin(), involved.end(), [&](AgentId b) {
             return b == a || it->second.count(b) > 0;
           });
  });
  if (allHold && allKnow && !h.sentReady) {
    h.sentReady = true;
    h.readies[self_] = now;
  }
  if (h.sentReady) {
    channel_.send(SyncReady{self_, sync.id});
  }
  const bool everyoneReady = std::all_of(involved.begin(), involved.end(),
                                         [&](AgentId a) { return h.readies.count(a) > 0; });
  // Pass only after the own SyncReady has been out for an iteration: an agent that becomes ready
  // one iteration after a teammate then still passes in the same iteration as that teammate.
  if (h.sentReady && everyoneReady && h.readies[self_] < now) {
    return SyncDecision::Pass;
  }
  if (now - h.started > options_.syncTimeout) {
    h.active = false;
    h.sentReady = false;
    h.readies.erase(self_);
    return options_.onTimeout == SyncTimeoutPolicy::Fail ? SyncDecision::TimedOut
                                                         : SyncDecision::Wait;
  }
  return SyncDecision::Wait;
}

void TeamSyncModule::passed(const model::Synchronisation& sync, TimePoint now) {
  Handshake& h = handshakes_[sync.id];
  h.active = false;
  h.lingerUntil = now + options_.talkTimeout;
  // This round is over: what teammates said in it must not pass the next one.
  h.rows.clear();
  h.acks.clear();
  std::erase_if(h.readies, [this](const auto& r) { return r.first != self_; });
}

void TeamSyncModule::receive(const TeamMessage& message, TimePoint now) {
  if (const auto* talk = std::get_if<SyncTalk>(&message)) {
    if (talk->sender == self_) {
      return;
    }
    Handshake& h = handshakes_[talk->synchronisationId];
    auto& acked = h.acks[talk->sender];
    acked.clear();
    acked.insert(talk->sender);
    for (const auto& row : talk->syncData) {
      if (row.agent == talk->sender) {
        h.rows[row.agent] = {row.transitionId, row.conditionHolds, now};
      } else if (row.ack) {
        acked.insert(row.agent);
      }
    }
  } else if (const auto* ready = std::get_if<SyncReady>(&message)) {
    if (ready->sender != self_) {
      handshakes_[ready->synchronisationId].readies[ready->sender] = now;
    }
  }
}

void TeamSyncModule::tick(TimePoint now) {
  for (auto& [id, h] : handshakes_) {
    if (!h.active && h.sentReady) {
      if (now <= h.lingerUntil) {
        channel_.send(SyncReady{self_, id});
      } else {
        h.sentReady = false;
        h.readies.erase(self_);
      }
    }
  }
}

}  // namespace knowteam::engine
