#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <set>
#include <vector>

#include "knowteam/core/Clock.hpp"
#include "knowteam/engine/team/TeamChannel.hpp"

namespace knowteam::engine {

// What the in-process network does to each message on each link (sender -> one receiver).
struct LinkFaults {
  Duration delay{0};         // every message takes at least this long
  Duration jitter{0};        // plus a uniform random extra in [0, jitter]
  double loss = 0.0;         // probability that a copy is dropped
  double duplication = 0.0;  // probability that a copy arrives twice
  double reordering = 0.0;   // probability that a copy is held back by up to reorderWindow
  Duration reorderWindow{std::chrono::milliseconds(200)};
};

struct NetworkStats {
  std::uint64_t sent = 0;    // send() calls
  std::uint64_t copies = 0;  // one per reachable receiver
  std::uint64_t delivered = 0;
  std::uint64_t lost = 0;
  std::uint64_t duplicated = 0;
  std::uint64_t blocked = 0;  // dropped by a partition
};

// Many engines in one process: each join()s with its agent id and gets a TeamChannel endpoint;
// a message goes to every other endpoint, through the configured faults, and is due at
// now + delay. deliver() hands every due message to its receiver in (due time, send order), so a
// run on a SimulatedClock with a fixed seed is exactly repeatable. Thread-safe; receivers are
// called by deliver()'s caller, outside the network's lock.
class InProcessTeamNetwork {
 public:
  InProcessTeamNetwork(Clock& clock, std::uint64_t seed, LinkFaults faults = {});
  ~InProcessTeamNetwork();
  InProcessTeamNetwork(const InProcessTeamNetwork&) = delete;
  InProcessTeamNetwork& operator=(const InProcessTeamNetwork&) = delete;

  // The endpoint of `agent`; the agent leaves when it is destroyed (messages in flight to it are
  // dropped). Throws StateError when the id has an endpoint already.
  std::unique_ptr<TeamChannel> join(AgentId agent);

  void setFaults(LinkFaults faults);
  // Agents in different groups cannot reach each other; agents in no group form one more group.
  void partition(std::vector<std::set<AgentId>> groups);
  void heal();

  // Delivers every message due by the clock's now; returns how many.
  std::size_t deliver();
  NetworkStats stats() const;

 private:
  class Endpoint;
  struct InFlight {
    TimePoint due;
    std::uint64_t sequence;
    AgentId to;
    TeamMessage message;
  };
  void post(AgentId from, const TeamMessage& message);
  void leave(AgentId agent);
  int groupOf(AgentId agent) const;
  Duration drawDelay();

  Clock& clock_;
  mutable std::mutex mutex_;
  std::mt19937_64 random_;
  LinkFaults faults_;
  std::vector<std::set<AgentId>> groups_;
  std::map<AgentId, Endpoint*> endpoints_;
  std::vector<InFlight> inFlight_;
  std::uint64_t sequence_ = 0;
  NetworkStats stats_;
};

}  // namespace knowteam::engine
