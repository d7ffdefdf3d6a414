#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "knowteam/net/Context.hpp"
#include "knowteam/net/Publisher.hpp"
#include "knowteam/net/Subscriber.hpp"
#include "knowteam/servicerobots/Protocol.hpp"
#include "knowteam/servicerobots/Simulator.hpp"

namespace knowteam::servicerobots {

// An agent's (or a control panel's) end of the simulator protocol: sends commands, collects
// command results, the latest perception and the world's events. Belongs to one thread.
class SimulatorClient {
 public:
  SimulatorClient(net::Context& context, const std::string& publishEndpoint,
                  const std::string& commandEndpoint, int agentId);

  int agentId() const { return agentId_; }

  // Each returns the command id that its CommandDone will carry.
  std::uint64_t spawn(std::optional<Cell> at = std::nullopt);
  std::uint64_t act(const Action& action);
  std::uint64_t giveTask();
  std::uint64_t teach(std::string asp);

  // Handles what arrived within `timeout`; returns the number of messages handled.
  std::size_t poll(std::chrono::milliseconds timeout);

  const std::optional<Perception>& perception() const { return perception_; }
  std::uint64_t perceptionTick() const { return perceptionTick_; }
  std::uint64_t perceptionsReceived() const { return perceptions_; }
  // The latest WorldSnapshot (the simulator publishes one a simulated second), nullopt: none yet.
  const std::optional<WorldState>& snapshot() const { return snapshot_; }
  // Results and events since the last take.
  std::vector<CommandDone> takeResults();
  std::vector<Event> takeEvents();

 private:
  std::uint64_t send(Command command);

  int agentId_;
  std::uint64_t nextCommandId_ = 1;
  net::Publisher publisher_;
  net::Subscriber subscriber_;
  std::optional<Perception> perception_;
  std::optional<WorldState> snapshot_;
  std::uint64_t perceptionTick_ = 0, perceptions_ = 0;
  std::vector<CommandDone> results_;
  std::vector<Event> events_;
};

}  // namespace knowteam::servicerobots
