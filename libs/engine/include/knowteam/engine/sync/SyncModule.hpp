#pragma once

#include "knowteam/core/Time.hpp"
#include "knowteam/engine/model/Plan.hpp"

namespace knowteam::engine {

// Synchronised transitions (STrans, thesis §3.1.6): the team issue establishes the mutual belief
// by a three-way handshake over the team channel. The engine asks every iteration.
class SyncModule {
 public:
  virtual ~SyncModule() = default;
  // Whether the agent may pass `transition` of `sync` now; `conditionHolds` is its own view.
  virtual bool ready(const model::Synchronisation& sync, const model::Transition& transition,
                     bool conditionHolds, TimePoint now) = 0;
  // The agent passed a transition of `sync`.
  virtual void passed(const model::Synchronisation& sync) = 0;
};

// A team of one: the agent's own belief is the mutual belief.
class LocalSyncModule final : public SyncModule {
 public:
  bool ready(const model::Synchronisation&, const model::Transition&, bool conditionHolds,
             TimePoint) override {
    return conditionHolds;
  }
  void passed(const model::Synchronisation&) override {}
};

}  // namespace knowteam::engine
