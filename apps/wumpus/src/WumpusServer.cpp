#include "knowteam/wumpus/WumpusServer.hpp"

#include <capnp/message.h>

#include "ProtocolConvert.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/dialogue/SpeechAct.hpp"

namespace knowteam::wumpus {

using namespace protocol;

namespace {
net::PublisherOptions publisherOptions() {
  net::PublisherOptions o;
  o.name = "wumpus-simulator";
  return o;
}
net::SubscriberOptions subscriberOptions(const Logger& log) {
  net::SubscriberOptions o;
  o.name = "wumpus-simulator";
  o.logger = log;
  return o;
}
}  // namespace

WumpusServer::WumpusServer(net::Context& context, World world, ServerOptions options)
    : world_(std::move(world)),
      options_(std::move(options)),
      sim_(world_, options_.maxActionsPerAgent),
      publisher_(context, publisherOptions()),
      subscriber_(context, subscriberOptions(options_.log)) {
  if (options_.expectedAgents == 0)
    options_.expectedAgents = world_.spawns.size();
  if (options_.expectedAgents > world_.spawns.size())
    throw InputError("the world has " + std::to_string(world_.spawns.size()) + " ladders, not " +
                     std::to_string(options_.expectedAgents));
  publishEndpoint_ = publisher_.bind(options_.publishAddress);
  requestEndpoint_ = subscriber_.bind(options_.requestAddress);
  subscriber_.subscribe(kServerTopic);
  subscriber_.on<schema::SpawnRequest>(
      [this](const net::MessageInfo&, schema::SpawnRequest::Reader r) { onSpawn(r.getAgentId()); });
  subscriber_.on<schema::ActionRequest>(
      [this](const net::MessageInfo&, schema::ActionRequest::Reader r) {
        auto action = fromWire(r.getAction());
        if (!action) {
          ++refused_;
          options_.log.warn("agent {} sent an unknown action; ignored", r.getAgentId());
          return;
        }
        onAction(r.getAgentId(), r.getTurn(), *action);
      });
  subscriber_.on<schema::Debrief>([this](const net::MessageInfo&, schema::Debrief::Reader r) {
    std::vector<std::byte> inform;
    if (r.hasInform()) {
      auto d = r.getInform();
      inform.assign(reinterpret_cast<const std::byte*>(d.begin()),
                    reinterpret_cast<const std::byte*>(d.end()));
    }
    onDebrief(r.getAgentId(), r.getTurn(), std::move(inform));
  });
}

WumpusServer::~WumpusServer() = default;

void WumpusServer::sendSpawnResponse(std::uint32_t agentId, bool accepted,
                                     const std::string& error) {
  capnp::MallocMessageBuilder message;
  auto r = message.initRoot<schema::SpawnResponse>();
  r.setAgentId(agentId);
  r.setAccepted(accepted);
  r.setError(error);
  r.setWorldSize(static_cast<std::uint32_t>(world_.size));
  if (const AgentState* a = sim_.agent(static_cast<int>(agentId))) {
    toWire(*a, r.initStatus());
    toWire(sim_.perceive(a->id), r.initPerceptions());
  }
  publisher_.publish<schema::SpawnResponse>(agentTopic(static_cast<int>(agentId)), message);
}

void WumpusServer::onSpawn(std::uint32_t agentId) {
  const int id = static_cast<int>(agentId);
  if (sim_.agent(id)) {
    if (awaitingDebrief_)
      return;
    // A repeated request (the answer may have been lost before the agent's subscription
    // arrived): the same answer again, and the turn if it is the agent's.
    sendSpawnResponse(agentId, true, "");
    if (sim_.whoseTurn() == id)
      notifyTurn();
    return;
  }
  std::string error;
  if (!sim_.spawn(id, &error)) {
    options_.log.warn("spawn refused: {}", error);
    sendSpawnResponse(agentId, false, error);
    return;
  }
  options_.log.info("agent {} spawned", id);
  sendSpawnResponse(agentId, true, "");
  if (sim_.agents().size() == options_.expectedAgents && !sim_.started()) {
    sim_.start();
    notifyTurn();
  }
}

void WumpusServer::notifyTurn() {
  auto who = sim_.whoseTurn();
  if (!who) {
    announceOver();
    return;
  }
  capnp::MallocMessageBuilder message;
  auto t = message.initRoot<schema::YourTurn>();
  t.setAgentId(static_cast<std::uint32_t>(*who));
  t.setTurn(sim_.turn());
  auto& box = mailboxes_[*who];
  auto list = t.initInforms(static_cast<unsigned>(box.size()));
  for (unsigned i = 0; i < box.size(); ++i) {
    list.set(i,
             capnp::Data::Reader(reinterpret_cast<const kj::byte*>(box[i].data()), box[i].size()));
  }
  publisher_.publish<schema::YourTurn>(agentTopic(*who), message);
}

void WumpusServer::onAction(std::uint32_t agentId, std::uint64_t turn, Action action) {
  const int id = static_cast<int>(agentId);
  if (awaitingDebrief_) {
    ++refused_;
    options_.log.warn(
        "agent {} acted while the simulator waits for the debrief of agent {}; ignored", id,
        awaitingDebrief_->first);
    capnp::MallocMessageBuilder refusal;
    auto r = refusal.initRoot<schema::ActionResponse>();
    r.setAgentId(agentId);
    r.setTurn(turn);
    r.setAccepted(false);
    r.setError("not the turn of agent " + std::to_string(id) + "; action ignored");
    r.setAction(toWire(action));
    publisher_.publish<schema::ActionResponse>(agentTopic(id), refusal);
    return;
  }
  const auto outcome = sim_.act(id, turn, action);
  capnp::MallocMessageBuilder message;
  auto r = message.initRoot<schema::ActionResponse>();
  r.setAgentId(agentId);
  r.setTurn(turn);
  r.setAccepted(outcome.accepted);
  r.setError(outcome.error);
  r.setAction(toWire(action));
  toWire(outcome.perceptions, r.initPerceptions());
  toWire(outcome.agent, r.initStatus());
  if (!outcome.accepted) {
    ++refused_;
    options_.log.warn("{}", outcome.error);
    publisher_.publish<schema::ActionResponse>(agentTopic(id), message);
    return;
  }
  mailboxes_[id].clear();  // handed out with this turn
  awaitingDebrief_ = std::make_pair(id, turn);
  publisher_.publish<schema::ActionResponse>(agentTopic(id), message);
}

void WumpusServer::onDebrief(std::uint32_t agentId, std::uint64_t turn,
                             std::vector<std::byte> inform) {
  const int id = static_cast<int>(agentId);
  if (!awaitingDebrief_ || awaitingDebrief_->first != id || awaitingDebrief_->second != turn) {
    ++refused_;
    options_.log.warn("agent {} debriefed turn {} out of turn; ignored", id, turn);
    return;
  }
  awaitingDebrief_.reset();
  if (!inform.empty()) {
    try {
      const auto act = dialogue::decode(inform);
      for (AgentId receiver : act.receivers) {
        mailboxes_[static_cast<int>(receiver.value())].push_back(inform);
      }
      ++informs_;
    } catch (const Error& e) {
      options_.log.warn("agent {} sent an Inform that is no speech act ({}); not relayed", id,
                        e.what());
    }
  }
  notifyTurn();
}

void WumpusServer::announceOver() {
  if (overAnnounced_)
    return;
  overAnnounced_ = true;
  capnp::MallocMessageBuilder message;
  auto o = message.initRoot<schema::GameOver>();
  int gold = 0;
  for (const auto& a : sim_.agents())
    gold += a.leftWithGold();
  o.setSolved(gold > 0);
  o.setTurns(sim_.history().size());
  o.setLeftWithGold(static_cast<std::uint32_t>(gold));
  publisher_.publish<schema::GameOver>(kAllTopic, message);
  options_.log.info("game over after {} turns, {} agents left with gold", sim_.history().size(),
                    gold);
}

bool WumpusServer::poll(std::chrono::milliseconds timeout) {
  subscriber_.poll(timeout);
  return !sim_.finished();
}

bool WumpusServer::runUntilOver(std::chrono::steady_clock::time_point deadline) {
  while (std::chrono::steady_clock::now() < deadline) {
    if (!poll(std::chrono::milliseconds(50)))
      return true;
  }
  return sim_.finished();
}

}  // namespace knowteam::wumpus
