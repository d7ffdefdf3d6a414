#pragma once

#include <map>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>

#include "knowteam/core/AgentId.hpp"
#include "knowteam/core/Time.hpp"
#include "knowteam/engine/constraints/Solver.hpp"
#include "knowteam/engine/team/TeamChannel.hpp"

namespace knowteam::engine {

// What this agent's queries found and what teammates shared (SolverResult), by (variable or
// quantifier id, sort index). Written by behaviour threads (own results) and the engine thread
// (teammates' results); every call locks.
class SolverResults {
 public:
  using Key = std::pair<model::ElementId, std::uint8_t>;

  explicit SolverResults(AgentId self) : self_(self) {}

  void storeOwn(const Key& key, SolverValue value, TimePoint now);
  // A teammate's message; values that do not decode are skipped.
  void storeShared(const SolverResult& message, TimePoint now);
  // Own results younger than `lifetime`, as the next SolverResult (nullopt: nothing to share).
  std::optional<SolverResult> ownToShare(TimePoint now, Duration lifetime) const;
  // Forgets results older than `lifetime`.
  void expire(TimePoint now, Duration lifetime);

  std::optional<SolverValue> own(const Key& key) const;
  // Teammates' values for the key, in agent order.
  std::vector<KnownValue> shared(const Key& key) const;

 private:
  struct Entry {
    SolverValue value;
    TimePoint at;
  };
  AgentId self_;
  mutable std::mutex mutex_;
  std::map<Key, Entry> own_;
  std::map<Key, std::map<AgentId, Entry>> shared_;
};

}  // namespace knowteam::engine
