#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "knowteam/core/Logger.hpp"
#include "knowteam/net/Context.hpp"
#include "knowteam/net/Publisher.hpp"
#include "knowteam/net/Subscriber.hpp"
#include "knowteam/servicerobots/Simulator.hpp"

namespace knowteam::servicerobots {

struct SimulatorServerOptions {
  std::string publishAddress = "tcp://127.0.0.1:*";  // where agents hear the simulator
  std::string commandAddress = "tcp://127.0.0.1:*";  // where agents send commands
  bool publishPerceptions = true;                    // every robot's Perception every tick
  // A WorldSnapshot on srsim/snapshot at the first tick and then every this many ticks (30: once
  // a simulated second), for panels and agents that join late; 0: never.
  std::uint64_t snapshotPeriodTicks = 30;
  std::function<void(const Event&)> onEvent;  // sees every event after it is published
  Logger log;
};

// The simulator over the middleware (thesis §11.2.2): one step() takes the commands that
// arrived, ticks the simulator, and publishes the command results and perceptions to each agent
// and the world's events to everyone. Drive it with a SimulationLoop; it belongs to the thread
// that steps it.
class SimulatorServer {
 public:
  SimulatorServer(net::Context& context, Simulator& simulator, SimulatorServerOptions options = {});

  const std::string& publishEndpoint() const { return publishEndpoint_; }
  const std::string& commandEndpoint() const { return commandEndpoint_; }

  void step();

  std::uint64_t commandsReceived() const { return received_; }
  std::uint64_t commandsMalformed() const { return malformed_; }
  std::uint64_t snapshotsPublished() const { return snapshots_; }

 private:
  void publish(const std::vector<Event>& events);

  Simulator& sim_;
  SimulatorServerOptions options_;
  net::Publisher publisher_;
  net::Subscriber subscriber_;
  std::string publishEndpoint_, commandEndpoint_;
  std::uint64_t received_ = 0, malformed_ = 0, snapshots_ = 0;
};

}  // namespace knowteam::servicerobots
