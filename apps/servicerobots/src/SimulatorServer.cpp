#include "knowteam/servicerobots/SimulatorServer.hpp"

#include <capnp/message.h>

#include <chrono>

#include "knowteam/core/Error.hpp"
#include "knowteam/servicerobots/Protocol.hpp"

namespace knowteam::servicerobots {

namespace {
net::PublisherOptions publisherOptions() {
  net::PublisherOptions o;
  o.name = "srsim";
  return o;
}
net::SubscriberOptions subscriberOptions(const Logger& log) {
  net::SubscriberOptions o;
  o.name = "srsim";
  o.logger = log;
  return o;
}
}  // namespace

SimulatorServer::SimulatorServer(net::Context& context, Simulator& simulator,
                                 SimulatorServerOptions options)
    : sim_(simulator),
      options_(std::move(options)),
      publisher_(context, publisherOptions()),
      subscriber_(context, subscriberOptions(options_.log)) {
  publishEndpoint_ = publisher_.bind(options_.publishAddress);
  commandEndpoint_ = subscriber_.bind(options_.commandAddress);
  subscriber_.subscribe(kCommandTopic);
  subscriber_.on<schema::Command>([this](const net::MessageInfo&, schema::Command::Reader r) {
    try {
      sim_.submit(fromWire(r));
      ++received_;
    } catch (const InputError& e) {
      ++malformed_;
      options_.log.warn("command from agent {} ignored: {}", r.getAgentId(), e.what());
    }
  });
}

void SimulatorServer::step() {
  subscriber_.poll(std::chrono::milliseconds(0));
  const std::uint64_t tick = sim_.ticks();
  sim_.tick();
  publish(sim_.takeEvents());
  if (options_.snapshotPeriodTicks > 0 && tick % options_.snapshotPeriodTicks == 0) {
    capnp::MallocMessageBuilder message;
    WorldState state = worldState(sim_);
    state.tick = tick;  // the tick this step's perceptions carry
    toWire(state, message.initRoot<schema::WorldSnapshot>());
    publisher_.publish<schema::WorldSnapshot>(kSnapshotTopic, message);
    ++snapshots_;
  }
  if (!options_.publishPerceptions)
    return;
  for (const auto& p : sim_.perceptions()) {
    capnp::MallocMessageBuilder message;
    toWire(p, tick, message.initRoot<schema::Perception>());
    publisher_.publish<schema::Perception>(agentTopic(p.agentId), message);
  }
}

void SimulatorServer::publish(const std::vector<Event>& events) {
  for (const auto& e : events) {
    capnp::MallocMessageBuilder message;
    if (const auto* done = std::get_if<CommandDone>(&e.body)) {
      toWire(*done, e.tick, message.initRoot<schema::CommandResult>());
      publisher_.publish<schema::CommandResult>(agentTopic(done->agentId), message);
    } else {
      toWire(e, message.initRoot<schema::WorldEvent>());
      publisher_.publish<schema::WorldEvent>(kEventTopic, message);
    }
    if (options_.onEvent)
      options_.onEvent(e);
  }
}

}  // namespace knowteam::servicerobots
