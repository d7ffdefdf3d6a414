#include "knowteam/engine/team/InProcessTeamNetwork.hpp"

#include <algorithm>

#include "knowteam/core/Error.hpp"

namespace knowteam::engine {

class InProcessTeamNetwork::Endpoint final : public TeamChannel {
 public:
  Endpoint(InProcessTeamNetwork& network, AgentId agent) : network_(network), agent_(agent) {}
  ~Endpoint() override { network_.leave(agent_); }
  void send(const TeamMessage& message) override { network_.post(agent_, message); }
  void setReceiver(Receiver receiver) override {
    std::lock_guard lock(mutex_);
    receiver_ = std::move(receiver);
  }
  void receive(const TeamMessage& message) {
    Receiver r;
    {
      std::lock_guard lock(mutex_);
      r = receiver_;
    }
    if (r) {
      r(message);
    }
  }

 private:
  InProcessTeamNetwork& network_;
  AgentId agent_;
  std::mutex mutex_;
  Receiver receiver_;
};

InProcessTeamNetwork::InProcessTeamNetwork(Clock& clock, std::uint64_t seed, LinkFaults faults)
    : clock_(clock), random_(seed), faults_(faults) {}

InProcessTeamNetwork::~InProcessTeamNetwork() = default;

std::unique_ptr<TeamChannel> InProcessTeamNetwork::join(AgentId agent) {
  std::lock_guard lock(mutex_);
  if (endpoints_.count(agent) > 0) {
    throw StateError("agent " + agent.toString() + " has joined the in-process network already");
  }
  auto endpoint = std::make_unique<Endpoint>(*this, agent);
  endpoints_[agent] = endpoint.get();
  return endpoint;
}

void InProcessTeamNetwork::leave(AgentId agent) {
  std::lock_guard lock(mutex_);
  endpoints_.erase(agent);
  std::erase_if(inFlight_, [agent](const InFlight& m) { return m.to == agent; });
}

void InProcessTeamNetwork::setFaults(LinkFaults faults) {
  std::lock_guard lock(mutex_);
  faults_ = faults;
}

void InProcessTeamNetwork::partition(std::vector<std::set<AgentId>> groups) {
  std::lock_guard lock(mutex_);
  groups_ = std::move(groups);
}

void InProcessTeamNetwork::heal() {
  std::lock_guard lock(mutex_);
  groups_.clear();
}

int InProcessTeamNetwork::groupOf(AgentId agent) const {
  for (std::size_t i = 0; i < groups_.size(); ++i) {
    if (groups_[i].count(agent) > 0) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

Duration InProcessTeamNetwork::drawDelay() {
  Duration d = faults_.delay;
  if (faults_.jitter > Duration::zero()) {
    std::uniform_int_distribution<Duration::rep> extra(0, faults_.jitter.count());
    d += Duration(extra(random_));
  }
  if (faults_.reordering > 0.0 && std::bernoulli_distribution(faults_.reordering)(random_)) {
    std::uniform_int_distribution<Duration::rep> hold(0, faults_.reorderWindow.count());
    d += Duration(hold(random_));
  }
  return d;
}

void InProcessTeamNetwork::post(AgentId from, const TeamMessage& message) {
  std::lock_guard lock(mutex_);
  ++stats_.sent;
  const TimePoint now = clock_.now();
  const int fromGroup = groupOf(from);
  for (const auto& [to, endpoint] : endpoints_) {
    if (to == from) {
      continue;
    }
    ++stats_.copies;
    if (!groups_.empty() && groupOf(to) != fromGroup) {
      ++stats_.blocked;
      continue;
    }
    if (faults_.loss > 0.0 && std::bernoulli_distribution(faults_.loss)(random_)) {
      ++stats_.lost;
      continue;
    }
    inFlight_.push_back({now + drawDelay(), sequence_++, to, message});
    if (faults_.duplication > 0.0 && std::bernoulli_distribution(faults_.duplication)(random_)) {
      ++stats_.duplicated;
      inFlight_.push_back({now + drawDelay(), sequence_++, to, message});
    }
  }
}

std::size_t InProcessTeamNetwork::deliver() {
  std::vector<InFlight> due;
  {
    std::lock_guard lock(mutex_);
    const TimePoint now = clock_.now();
    auto split = std::stable_partition(inFlight_.begin(), inFlight_.end(),
                                       [now](const InFlight& m) { return m.due > now; });
    due.assign(std::make_move_iterator(split), std::make_move_iterator(inFlight_.end()));
    inFlight_.erase(split, inFlight_.end());
  }
  std::sort(due.begin(), due.end(), [](const InFlight& a, const InFlight& b) {
    return a.due != b.due ? a.due < b.due : a.sequence < b.sequence;
  });
  std::size_t n = 0;
  for (const auto& m : due) {
    Endpoint* endpoint = nullptr;
    {
      std::lock_guard lock(mutex_);
      const auto it = endpoints_.find(m.to);
      if (it == endpoints_.end()) {
        continue;  // left meanwhile
      }
      endpoint = it->second;
      ++stats_.delivered;
    }
    endpoint->receive(m.message);
    ++n;
  }
  return n;
}

NetworkStats InProcessTeamNetwork::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

}  // namespace knowteam::engine
