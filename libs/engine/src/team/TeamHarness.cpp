#include "knowteam/engine/team/TeamHarness.hpp"

#include <algorithm>

#include "knowteam/core/Error.hpp"

namespace knowteam::engine {

TeamHarness::TeamHarness(const model::Model& model, const ImplementationRegistry& registry,
                         std::uint64_t seed, LinkFaults faults, double frequency)
    : model_(model),
      registry_(registry),
      network_(clock_, seed, faults),
      period_(std::chrono::duration_cast<Duration>(std::chrono::duration<double>(1.0 / frequency))),
      start_(clock_.now()) {
  if (frequency <= 0.0) {
    throw InputError("team harness frequency must be positive");
  }
}

TeamHarness::~TeamHarness() {
  // Engines first: they unhook themselves from their channels.
  for (auto& [id, m] : members_) {
    m.engine.reset();
  }
  members_.clear();
}

Engine& TeamHarness::add(AgentId agent, EngineOptions options) {
  return add(agent, std::move(options), model_);
}

Engine& TeamHarness::add(AgentId agent, EngineOptions options, const model::Model& model) {
  return add(agent, std::move(options), model, registry_);
}

Engine& TeamHarness::add(AgentId agent, EngineOptions options, const model::Model& model,
                         const ImplementationRegistry& registry) {
  if (members_.count(agent) > 0) {
    throw StateError("agent " + agent.toString() + " is in the team harness already");
  }
  options.agent = agent;
  Member m;
  m.channel = network_.join(agent);
  EngineSeams seams;
  seams.teamChannel = m.channel.get();
  Logger logger = sink_ ? Logger("agent-" + agent.toString(), sink_) : Logger{};
  m.engine = std::make_unique<Engine>(model, registry, clock_, std::move(options), logger, seams);
  auto& engine = *m.engine;
  members_.emplace(agent, std::move(m));
  return engine;
}

void TeamHarness::remove(AgentId agent) {
  const auto it = members_.find(agent);
  if (it == members_.end()) {
    return;
  }
  it->second.engine.reset();
  members_.erase(it);
}

void TeamHarness::at(Duration offset, std::function<void(TeamHarness&)> action) {
  actions_.push_back({start_ + offset, actionOrder_++, std::move(action)});
}

void TeamHarness::step() {
  const TimePoint now = clock_.now();
  std::vector<Action> due;
  for (auto it = actions_.begin(); it != actions_.end();) {
    if (it->due <= now) {
      due.push_back(std::move(*it));
      it = actions_.erase(it);
    } else {
      ++it;
    }
  }
  std::sort(due.begin(), due.end(), [](const Action& a, const Action& b) {
    return a.due != b.due ? a.due < b.due : a.order < b.order;
  });
  for (auto& a : due) {
    a.run(*this);
  }
  network_.deliver();
  for (auto& [id, m] : members_) {
    m.engine->step();
  }
  clock_.advance(period_);
  ++steps_;
}

void TeamHarness::runFor(Duration duration) {
  const TimePoint end = clock_.now() + duration;
  while (clock_.now() < end) {
    step();
  }
}

bool TeamHarness::runUntil(const std::function<bool()>& done, Duration limit) {
  const TimePoint end = clock_.now() + limit;
  while (clock_.now() < end) {
    if (done()) {
      return true;
    }
    step();
  }
  return done();
}

Engine* TeamHarness::engine(AgentId agent) {
  const auto it = members_.find(agent);
  return it == members_.end() ? nullptr : it->second.engine.get();
}

std::vector<AgentId> TeamHarness::agents() const {
  std::vector<AgentId> out;
  for (const auto& [id, m] : members_) {
    out.push_back(id);
  }
  return out;
}

namespace {

const NodeSnapshot* findPlan(const NodeSnapshot& node, const std::string& plan) {
  if (!node.behaviour && node.name == plan) {
    return &node;
  }
  for (const auto& c : node.children) {
    if (const auto* f = findPlan(c, plan)) {
      return f;
    }
  }
  return nullptr;
}

}  // namespace

std::map<AgentId, std::string> TeamHarness::tasksIn(const std::string& plan) const {
  std::map<AgentId, std::string> out;
  for (const auto& [id, m] : members_) {
    const auto snapshot = m.engine->snapshot();
    if (snapshot.root) {
      if (const auto* node = findPlan(*snapshot.root, plan)) {
        out[id] = node->task;
      }
    }
  }
  return out;
}

}  // namespace knowteam::engine
