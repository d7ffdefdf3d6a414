#include "knowteam/wumpus/WumpusClient.hpp"

#include <capnp/message.h>

#include <optional>

#include "ProtocolConvert.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/dialogue/SpeechAct.hpp"
#include "knowteam/net/Publisher.hpp"
#include "knowteam/net/Subscriber.hpp"

namespace knowteam::wumpus {

using namespace protocol;

WumpusClient::WumpusClient(net::Context& context, ClientOptions options)
    : context_(context), options_(std::move(options)) {}

AgentResult WumpusClient::play() {
  const int id = options_.agentId;
  net::PublisherOptions po;
  po.name = "wumpus-agent-" + std::to_string(id);
  net::Publisher publisher(context_, po);
  net::SubscriberOptions so;
  so.name = po.name;
  so.logger = options_.agent.log;
  net::Subscriber subscriber(context_, so);
  publisher.connect(options_.serverRequest);
  subscriber.connect(options_.serverPublish);
  subscriber.subscribe(agentTopic(id));
  subscriber.subscribe(kAllTopic);

  std::unique_ptr<AspAgent> agent;
  std::optional<std::string> refused;
  std::optional<std::uint64_t> myTurn;
  std::vector<std::vector<std::byte>> heard;
  std::optional<ActionOutcome> answer;
  bool over = false;
  std::uint64_t actId = 0;
  std::uint64_t lastActed = 0;

  subscriber.on<schema::SpawnResponse>(
      [&](const net::MessageInfo&, schema::SpawnResponse::Reader r) {
        if (static_cast<int>(r.getAgentId()) != id || agent)
          return;
        if (!r.getAccepted()) {
          refused = r.getError().cStr();
          return;
        }
        agent = std::make_unique<AspAgent>(static_cast<int>(r.getWorldSize()), options_.agent);
        agent->begin(fromWire(id, r.getStatus()), fromWire(r.getPerceptions()), 0);
      });
  subscriber.on<schema::YourTurn>([&](const net::MessageInfo&, schema::YourTurn::Reader t) {
    if (static_cast<int>(t.getAgentId()) != id || t.getTurn() <= lastActed)
      return;  // a repeat
    myTurn = t.getTurn();
    heard.clear();
    for (auto d : t.getInforms()) {
      heard.emplace_back(reinterpret_cast<const std::byte*>(d.begin()),
                         reinterpret_cast<const std::byte*>(d.end()));
    }
  });
  subscriber.on<schema::ActionResponse>(
      [&](const net::MessageInfo&, schema::ActionResponse::Reader r) {
        if (static_cast<int>(r.getAgentId()) != id)
          return;
        ActionOutcome o;
        o.accepted = r.getAccepted();
        o.error = r.getError().cStr();
        o.turn = r.getTurn();
        o.agentId = id;
        o.action = fromWire(r.getAction()).value_or(Action::Move);
        o.perceptions = fromWire(r.getPerceptions());
        o.agent = fromWire(id, r.getStatus());
        answer = o;
      });
  subscriber.on<schema::GameOver>(
      [&](const net::MessageInfo&, schema::GameOver::Reader) { over = true; });

  auto sendSpawn = [&] {
    capnp::MallocMessageBuilder m;
    m.initRoot<schema::SpawnRequest>().setAgentId(static_cast<std::uint32_t>(id));
    publisher.publish<schema::SpawnRequest>(kServerTopic, m);
  };
  auto lastHeard = std::chrono::steady_clock::now();
  auto lastSpawn = std::chrono::steady_clock::time_point{};
  while (true) {
    const auto now = std::chrono::steady_clock::now();
    if (now - lastHeard > options_.timeout)
      throw StateError("agent " + std::to_string(id) + ": the simulator at " +
                       options_.serverRequest + " stayed silent");
    // Until the agent has its turn, ask again now and then: the first requests or answers may be
    // lost while the connections come up; the simulator answers repeats the same way.
    const bool quiet =
        now - lastHeard > std::chrono::seconds(1) && now - lastSpawn > std::chrono::seconds(1);
    if ((!agent && now - lastSpawn > options_.resend) || (agent && !myTurn && quiet)) {
      sendSpawn();
      lastSpawn = now;
    }
    if (subscriber.poll(std::chrono::milliseconds(20)) > 0)
      lastHeard = std::chrono::steady_clock::now();
    if (refused)
      throw StateError("agent " + std::to_string(id) + ": spawn refused: " + *refused);
    if (over && !myTurn)
      break;
    if (!agent || !myTurn)
      continue;
    if (options_.sharing) {
      for (const auto& bytes : heard) {
        try {
          agent->learn(observationsOf(dialogue::decode(bytes)));
        } catch (const Error& e) {
          options_.agent.log.warn("ignored a teammate's act: {}", e.what());
        }
      }
    }
    heard.clear();
    const Action action = agent->decide();
    capnp::MallocMessageBuilder m;
    auto req = m.initRoot<schema::ActionRequest>();
    req.setAgentId(static_cast<std::uint32_t>(id));
    req.setTurn(*myTurn);
    req.setAction(toWire(action));
    answer.reset();
    const std::uint64_t turn = *myTurn;
    lastActed = turn;
    myTurn.reset();
    publisher.publish<schema::ActionRequest>(kServerTopic, m);
    while (!answer) {
      if (std::chrono::steady_clock::now() - lastHeard > options_.timeout)
        throw StateError("agent " + std::to_string(id) + ": no answer to the action of turn " +
                         std::to_string(turn));
      if (subscriber.poll(std::chrono::milliseconds(20)) > 0)
        lastHeard = std::chrono::steady_clock::now();
    }
    agent->observe(*answer);
    if (!answer->accepted)
      continue;
    // Tell the team what this action showed (always debrief: the simulator waits for it).
    auto news = agent->takeNews();
    capnp::MallocMessageBuilder d;
    auto debrief = d.initRoot<schema::Debrief>();
    debrief.setAgentId(static_cast<std::uint32_t>(id));
    debrief.setTurn(turn);
    if (options_.sharing && !news.empty()) {
      std::vector<AgentId> receivers;
      for (int other : options_.teammates) {
        if (other != id)
          receivers.push_back(AgentId(static_cast<std::uint64_t>(other)));
      }
      if (!receivers.empty()) {
        const auto bytes =
            dialogue::encode(makeInform(AgentId(static_cast<std::uint64_t>(id)), receivers, news,
                                        ++actId, static_cast<std::int64_t>(turn)));
        debrief.setInform(
            capnp::Data::Reader(reinterpret_cast<const kj::byte*>(bytes.data()), bytes.size()));
      }
    }
    publisher.publish<schema::Debrief>(kServerTopic, d);
    if (!answer->agent.active())
      break;
  }
  AgentResult result;
  result.id = id;
  if (agent) {
    const auto& s = agent->state();
    result.leftWithGold = s.leftWithGold();
    result.exited = s.exited;
    result.died = !s.alive;
    result.actions = s.actions;
  }
  return result;
}

}  // namespace knowteam::wumpus
