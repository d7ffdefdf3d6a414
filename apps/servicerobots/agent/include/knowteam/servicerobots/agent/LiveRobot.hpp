#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "knowteam/core/Clock.hpp"
#include "knowteam/net/Context.hpp"
#include "knowteam/servicerobots/SimulatorClient.hpp"
#include "knowteam/servicerobots/agent/DialogueLink.hpp"
#include "knowteam/servicerobots/agent/RobotAgent.hpp"

namespace knowteam::net {
class NetworkTeamChannel;
}

namespace knowteam::servicerobots::agent {

struct LiveRobotOptions {
  RobotAgentOptions robot;
  std::string simulator;         // the simulator's publish address (srsim serve --publish)
  std::string commands;          // its command address (srsim serve --commands)
  std::optional<Cell> spawnAt;   // nullopt: a random free cell
  DialogueLinkOptions dialogue;  // inbox and outbox for speech acts
  std::string monitor;           // where the engine's messages go (Studio --connect); "": none
};

// One robot agent live (`knowteam srsim agent`): a RobotAgent on a simulator over the
// middleware, with its speech acts sealed over the middleware (DialogueLink: `knowteam teach`
// and teammates talk to it) and its engine's EngineInfo published for the Studio's monitor.
// poll() is one round: what the simulator and the dialogue sent, a step on a new perception,
// the action sent (one command in flight), the robot's speech acts sent. Belongs to one thread.
class LiveRobot {
 public:
  LiveRobot(net::Context& context, const GridMap& map, const engine::model::Model& plans,
            Clock& clock, dialogue::Identity self, dialogue::Directory peers,
            LiveRobotOptions options);
  ~LiveRobot();
  LiveRobot(const LiveRobot&) = delete;
  LiveRobot& operator=(const LiveRobot&) = delete;

  // Waits at most `wait` for the simulator's messages, then handles everything that arrived.
  void poll(std::chrono::milliseconds wait);

  bool spawned() const { return client_.perception().has_value(); }
  const RobotAgent& robot() const { return *robot_; }
  const DialogueLink& dialogue() const { return dialogue_; }
  const std::string& monitorEndpoint() const { return monitorEndpoint_; }
  std::uint64_t tasksCompleted() const { return completed_; }
  std::uint64_t actionsSent() const { return actions_; }

 private:
  LiveRobotOptions options_;
  SimulatorClient client_;
  DialogueLink dialogue_;
  std::unique_ptr<net::NetworkTeamChannel> monitor_;
  std::string monitorEndpoint_;
  std::unique_ptr<RobotAgent> robot_;
  std::uint64_t rounds_ = 0, lastTick_ = 0, inFlight_ = 0, completed_ = 0, actions_ = 0;
  bool stepped_ = false;
};

}  // namespace knowteam::servicerobots::agent
