#include "knowteam/servicerobots/SimulatorClient.hpp"

#include <capnp/message.h>

#include "knowteam/servicerobots/Protocol.hpp"

namespace knowteam::servicerobots {

SimulatorClient::SimulatorClient(net::Context& context, const std::string& publishEndpoint,
                                 const std::string& commandEndpoint, int agentId)
    : agentId_(agentId), publisher_(context), subscriber_(context) {
  publisher_.connect(commandEndpoint);
  subscriber_.connect(publishEndpoint);
  subscriber_.subscribe(agentTopic(agentId));
  subscriber_.subscribe(kEventTopic);
  subscriber_.subscribe(kSnapshotTopic);
  subscriber_.on<schema::WorldSnapshot>(
      [this](const net::MessageInfo&, schema::WorldSnapshot::Reader r) {
        snapshot_ = fromWire(r);
      });
  subscriber_.on<schema::Perception>([this](const net::MessageInfo&, schema::Perception::Reader r) {
    perception_ = fromWire(r);
    perceptionTick_ = r.getTick();
    ++perceptions_;
  });
  subscriber_.on<schema::CommandResult>(
      [this](const net::MessageInfo&, schema::CommandResult::Reader r) {
        results_.push_back(fromWire(r));
      });
  subscriber_.on<schema::WorldEvent>([this](const net::MessageInfo&, schema::WorldEvent::Reader r) {
    events_.push_back(fromWire(r));
  });
}

std::uint64_t SimulatorClient::send(Command command) {
  command.agentId = agentId_;
  command.commandId = nextCommandId_++;
  capnp::MallocMessageBuilder message;
  toWire(command, message.initRoot<schema::Command>());
  publisher_.publish<schema::Command>(kCommandTopic, message);
  return command.commandId;
}

std::uint64_t SimulatorClient::spawn(std::optional<Cell> at) {
  return send({0, 0, SpawnRobot{at}});
}
std::uint64_t SimulatorClient::act(const Action& action) {
  return send({0, 0, action});
}
std::uint64_t SimulatorClient::giveTask() {
  return send({0, 0, GiveTask{}});
}
std::uint64_t SimulatorClient::teach(std::string asp) {
  return send({0, 0, Teach{std::move(asp)}});
}

std::size_t SimulatorClient::poll(std::chrono::milliseconds timeout) {
  return subscriber_.poll(timeout);
}

std::vector<CommandDone> SimulatorClient::takeResults() {
  std::vector<CommandDone> out;
  out.swap(results_);
  return out;
}

std::vector<Event> SimulatorClient::takeEvents() {
  std::vector<Event> out;
  out.swap(events_);
  return out;
}

}  // namespace knowteam::servicerobots
