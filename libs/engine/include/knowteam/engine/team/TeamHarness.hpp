#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "knowteam/core/SimulatedClock.hpp"
#include "knowteam/engine/runtime/Engine.hpp"
#include "knowteam/engine/team/InProcessTeamNetwork.hpp"

namespace knowteam::engine {

// N engines in one process on one SimulatedClock, stepped deterministically: every step delivers
// the messages that are due, runs the scripted actions whose time has come, runs one iteration
// of every engine in id order, and advances the clock by one period. With a fixed seed a
// scenario replays exactly (tests, benchmarks, experiments).
class TeamHarness {
 public:
  TeamHarness(const model::Model& model, const ImplementationRegistry& registry, std::uint64_t seed,
              LinkFaults faults = {}, double frequency = 30.0);
  ~TeamHarness();
  TeamHarness(const TeamHarness&) = delete;
  TeamHarness& operator=(const TeamHarness&) = delete;

  // A new engine for `agent` joins now (options.agent is set to it), on this harness's model.
  Engine& add(AgentId agent, EngineOptions options);
  // The same, on another model (an agent with another plan set).
  Engine& add(AgentId agent, EngineOptions options, const model::Model& model);
  // The same with its own implementations (which must outlive the harness).
  Engine& add(AgentId agent, EngineOptions options, const model::Model& model,
              const ImplementationRegistry& registry);
  // Where engines added from now on log (each as "agent-<id>"); none by default.
  void setLogSink(std::shared_ptr<LogSink> sink) { sink_ = std::move(sink); }
  // The agent goes silent and leaves (switched off, crashed): no goodbye.
  void remove(AgentId agent);

  // Runs `action` once the harness time reaches `offset` from its start.
  void at(Duration offset, std::function<void(TeamHarness&)> action);
  void step();
  void runFor(Duration duration);
  // Steps until `done` holds or `limit` has passed; whether it held.
  bool runUntil(const std::function<bool()>& done, Duration limit);

  SimulatedClock& clock() { return clock_; }
  InProcessTeamNetwork& network() { return network_; }
  Engine* engine(AgentId agent);
  std::vector<AgentId> agents() const;
  Duration elapsed() const { return clock_.now() - start_; }
  Duration period() const { return period_; }
  std::uint64_t steps() const { return steps_; }
  // The task each agent holds in the first running instance of the plan named `plan` (agents
  // not in it are left out; "(idle)" for an idle agent).
  std::map<AgentId, std::string> tasksIn(const std::string& plan) const;

 private:
  struct Member {
    std::unique_ptr<TeamChannel> channel;
    std::unique_ptr<Engine> engine;
  };
  struct Action {
    TimePoint due;
    std::uint64_t order;
    std::function<void(TeamHarness&)> run;
  };

  const model::Model& model_;
  const ImplementationRegistry& registry_;
  SimulatedClock clock_;
  InProcessTeamNetwork network_;
  Duration period_;
  TimePoint start_;
  std::map<AgentId, Member> members_;
  std::vector<Action> actions_;
  std::uint64_t actionOrder_ = 0;
  std::uint64_t steps_ = 0;
  std::shared_ptr<LogSink> sink_;
};

}  // namespace knowteam::engine
