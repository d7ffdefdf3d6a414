#include "knowteam/servicerobots/agent/LiveRobot.hpp"

#include "knowteam/core/Error.hpp"
#include "knowteam/net/NetworkTeamChannel.hpp"

namespace knowteam::servicerobots::agent {

namespace {
constexpr std::uint64_t kSpawnEvery = 50;  // rounds: PUB/SUB drops what is sent before it joined
}

LiveRobot::LiveRobot(net::Context& context, const GridMap& map, const engine::model::Model& plans,
                     Clock& clock, dialogue::Identity self, dialogue::Directory peers,
                     LiveRobotOptions options)
    : options_(std::move(options)),
      client_(context, options_.simulator, options_.commands, options_.robot.robotId),
      dialogue_(context, std::move(self), std::move(peers), options_.dialogue) {
  if (!options_.monitor.empty()) {
    net::NetworkTeamChannelOptions o;
    o.name = "robot" + std::to_string(options_.robot.robotId);
    o.bind = {options_.monitor};
    monitor_ = std::make_unique<net::NetworkTeamChannel>(context, o);
    monitorEndpoint_ = monitor_->bound().empty() ? std::string() : monitor_->bound().front();
    options_.robot.teamChannel = monitor_.get();
  }
  if (!options_.robot.selfId)
    options_.robot.selfId = dialogue_.identity().id;
  robot_ = std::make_unique<RobotAgent>(map, plans, clock, options_.robot);
}

LiveRobot::~LiveRobot() = default;

void LiveRobot::poll(std::chrono::milliseconds wait) {
  client_.poll(wait);
  dialogue_.poll(std::chrono::milliseconds(0),
                 [this](const dialogue::SpeechAct& act, const dialogue::Peer& from) {
                   if (auto reply = robot_->receive(act, from)) {
                     try {
                       dialogue_.send(*reply);
                     } catch (const InputError&) {
                       // a peer known by key but not by id cannot be answered
                     }
                   }
                 });
  if (!client_.perception()) {
    if (rounds_++ % kSpawnEvery == 0)
      client_.spawn(options_.spawnAt);
    return;
  }
  for (auto& r : client_.takeResults()) {
    if (r.commandId == inFlight_)
      inFlight_ = 0;
    robot_->onEvent({client_.perceptionTick(), r});
  }
  for (auto& e : client_.takeEvents()) {
    if (const auto* done = std::get_if<TaskCompleted>(&e.body);
        done && done->agentId == options_.robot.robotId)
      ++completed_;
    robot_->onEvent(e);
  }
  // One command in flight: the next action is decided on a perception that shows the last.
  if ((!stepped_ || client_.perceptionTick() != lastTick_) && inFlight_ == 0) {
    stepped_ = true;
    lastTick_ = client_.perceptionTick();
    if (const auto action = robot_->step(lastTick_, *client_.perception())) {
      inFlight_ = client_.act(*action);
      ++actions_;
    }
  }
  for (const auto& act : robot_->takeOutbox()) {
    try {
      dialogue_.send(act);
    } catch (const InputError&) {
      // a teammate without a known key hears nothing
    }
  }
}

}  // namespace knowteam::servicerobots::agent
