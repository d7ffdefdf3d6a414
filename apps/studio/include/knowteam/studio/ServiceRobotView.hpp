#pragma once

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "knowteam/servicerobots/Event.hpp"
#include "knowteam/servicerobots/Perception.hpp"
#include "knowteam/servicerobots/Protocol.hpp"
#include "knowteam/servicerobots/World.hpp"

namespace knowteam {
class SystemClock;
}
#include "knowteam/studio/ChangeSignal.hpp"

namespace knowteam::dialogue {
class DialogueAgent;
}
namespace knowteam::net {
class Context;
class Publisher;
class Subscriber;
}  // namespace knowteam::net

namespace knowteam::studio {

struct ServiceRobotViewOptions {
  std::filesystem::path map;      // the Tiled map the simulator runs (walls, rooms, doors)
  std::filesystem::path objects;  // its objects file (default: Objects.conf beside the map)
  std::string connect;            // the simulator's publish address (srsim serve --publish)
  std::string commands;           // the simulator's command address (srsim serve --commands)
  // Speech acts to robot agents (knowteam srsim agent): the person at the panel (NAME.id) and
  // each robot as "NAME.pub=INBOX,OUTBOX".
  std::filesystem::path identity;
  std::vector<std::string> robots;
};

// The Studio's control panel over a running service-robot simulator (issue 11, thesis §11.2.1):
// the map it loads itself (the simulator publishes no map), and the moving objects as the
// simulator's messages show them: robots from their perceptions (srsim/agent/<id>), cups and
// doors from what robots see and from beam events, tasks and teachings from srsim/events.
// Starts from the objects file's state; a panel connected late is corrected as robots see things.
// Commands typed by a person go to srsim/commands.
class ServiceRobotView {
 public:
  // Throws InputError (file, line, object) for a map or objects file the simulator would refuse.
  explicit ServiceRobotView(ServiceRobotViewOptions options);
  ~ServiceRobotView();
  ServiceRobotView(const ServiceRobotView&) = delete;
  ServiceRobotView& operator=(const ServiceRobotView&) = delete;

  void start();
  void close();

  // {width, height, rows: ["#..", ...] ('#' wall, '.' free), rooms: [{name, type, cells}]}
  nlohmann::json map() const;
  // {version, tick, connect, commands, agents, cups, doors, tasks, completed, taught, results}
  nlohmann::json snapshot() const;
  std::uint64_t waitNewer(std::uint64_t seen, std::chrono::milliseconds timeout) const;

  // A person's command line, sent to the simulator's command topic; returns what was sent.
  //   task [HUMAN]         a transport task from HUMAN (default 0, the department)
  //   teach ASP...         the department teaches the robots ASP text
  //   spawn ROBOT [X Y]    move ROBOT up|down|left|right    open|close ROBOT DOOR
  //   pickup ROBOT CUP     putdown ROBOT X Y
  //   say NAME command TASK [key=value...] | inform ASP | query TEMPLATES
  //                        a sealed speech act to the robot agent NAME (options.robots), sent
  //                        until it replies (at most 3 s); returns its reply
  // Throws InputError naming the problem for text it cannot read; nothing is sent then.
  nlohmann::json send(const std::string& line);

  // Applied by the subscriber; public for tests.
  void apply(const servicerobots::Perception& p, std::uint64_t tick);
  void apply(const servicerobots::Event& e);
  // The simulator's WorldSnapshot (once a simulated second): robots, humans, cups, doors and open
  // tasks as they are, replacing what the panel pieced together (a panel that joined late).
  void apply(const servicerobots::WorldState& s);

 private:
  nlohmann::json say(const std::string& line);

  ServiceRobotViewOptions options_;
  servicerobots::World initial_;
  std::unique_ptr<net::Context> context_;
  std::unique_ptr<net::Subscriber> subscriber_;
  std::unique_ptr<net::Publisher> publisher_;
  std::unique_ptr<SystemClock> clock_;
  std::unique_ptr<dialogue::DialogueAgent> dialogue_;
  std::map<std::string, std::uint64_t> robotIds_;  // by name
  mutable std::mutex mutex_;
  mutable ChangeSignal changes_;
  std::map<int, servicerobots::Agent> agents_;
  std::map<int, servicerobots::Cup> cups_;
  std::map<int, servicerobots::Door> doors_;
  std::map<int, servicerobots::TransportTask> tasks_;
  std::deque<nlohmann::json> completed_, taught_, results_;
  std::uint64_t tick_ = 0;
  std::uint64_t nextCommandId_ = 1;
};

}  // namespace knowteam::studio
