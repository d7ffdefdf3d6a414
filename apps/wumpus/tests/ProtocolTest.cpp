// The simulator and its agents over real ZeroMQ sockets (loopback TCP), strictly turn-based.
#include <capnp/message.h>
#include <gtest/gtest.h>

#include <future>
#include <thread>

#include "knowteam/net/Publisher.hpp"
#include "knowteam/net/Subscriber.hpp"
#include "knowteam/wumpus/WorldGenerator.hpp"
#include "knowteam/wumpus/WumpusClient.hpp"
#include "knowteam/wumpus/WumpusServer.hpp"
#include "knowteam/wumpus/schemas/Wumpus.capnp.h"

namespace knowteam::wumpus {
namespace {

using namespace std::chrono_literals;

TEST(Protocol, ARunOverTheMiddlewareIsTheRunInProcess) {
  const World world = generateWorld({5, 2, 2, 3, true}, 7);
  GameOptions local;
  local.sharing = true;
  const auto expected = playGame(world, local);

  net::Context context;
  WumpusServer server(context, world);
  std::vector<std::future<AgentResult>> agents;
  for (const auto& s : world.spawns) {
    ClientOptions o;
    o.serverPublish = server.publishEndpoint();
    o.serverRequest = server.requestEndpoint();
    o.agentId = s.agentId;
    o.sharing = true;
    for (const auto& t : world.spawns)
      o.teammates.push_back(t.agentId);
    o.timeout = 30s;
    agents.push_back(
        std::async(std::launch::async, [&context, o] { return WumpusClient(context, o).play(); }));
  }
  ASSERT_TRUE(server.runUntilOver(std::chrono::steady_clock::now() + 60s));
  for (auto& a : agents)
    a.get();
  const auto& got = server.simulator().history();
  ASSERT_EQ(got.size(), expected.history.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].agentId, expected.history[i].agentId) << i;
    EXPECT_EQ(got[i].action, expected.history[i].action) << i;
    EXPECT_EQ(got[i].agent.cell, expected.history[i].agent.cell) << i;
  }
  EXPECT_EQ(server.informsRelayed(), expected.informs);
}

// A hand-driven agent: sends raw protocol messages and collects the answers.
struct RawAgent {
  RawAgent(net::Context& c, const WumpusServer& server, int agentId) : pub(c), sub(c), id(agentId) {
    pub.connect(server.requestEndpoint());
    sub.connect(server.publishEndpoint());
    sub.subscribe("wumpus/agent/" + std::to_string(id));
    sub.on<schema::SpawnResponse>([this](const net::MessageInfo&, schema::SpawnResponse::Reader r) {
      spawned = r.getAccepted();
      error = r.getError().cStr();
      answered = true;
    });
    sub.on<schema::YourTurn>(
        [this](const net::MessageInfo&, schema::YourTurn::Reader t) { turn = t.getTurn(); });
    sub.on<schema::ActionResponse>(
        [this](const net::MessageInfo&, schema::ActionResponse::Reader r) {
          accepted = r.getAccepted();
          error = r.getError().cStr();
          responses++;
        });
  }
  void spawn() {
    capnp::MallocMessageBuilder m;
    m.initRoot<schema::SpawnRequest>().setAgentId(static_cast<std::uint32_t>(id));
    pub.publish<schema::SpawnRequest>("wumpus/server", m);
  }
  void act(std::uint64_t t, schema::Action a) {
    capnp::MallocMessageBuilder m;
    auto r = m.initRoot<schema::ActionRequest>();
    r.setAgentId(static_cast<std::uint32_t>(id));
    r.setTurn(t);
    r.setAction(a);
    pub.publish<schema::ActionRequest>("wumpus/server", m);
  }
  net::Publisher pub;
  net::Subscriber sub;
  int id;
  bool answered = false, spawned = false, accepted = true;
  std::string error;
  std::uint64_t turn = 0;
  int responses = 0;
};

TEST(Protocol, ActionsOutOfTurnAreAnsweredAndIgnored) {
  World world = generateWorld({4, 1, 1, 2, true}, 3);
  net::Context context;
  WumpusServer server(context, world);
  RawAgent one(context, server, 1), two(context, server, 2), stranger(context, server, 9);
  // Spawn, asking again until answered (bounded): PUB/SUB loses what is sent before it connects.
  for (int i = 0; i < 200 && !(one.answered && two.answered && stranger.answered); ++i) {
    if (!one.answered)
      one.spawn();
    if (!two.answered)
      two.spawn();
    if (!stranger.answered)
      stranger.spawn();
    server.poll(10ms);
    for (RawAgent* a : {&one, &two, &stranger})
      a->sub.poll(10ms);
  }
  ASSERT_TRUE(one.spawned && two.spawned);
  EXPECT_FALSE(stranger.spawned);
  EXPECT_NE(stranger.error.find("no ladder"), std::string::npos);
  for (int i = 0; i < 100 && one.turn == 0; ++i)
    one.sub.poll(10ms);
  ASSERT_EQ(one.turn, 1u);

  two.act(1, schema::Action::MOVE);  // agent 1's turn
  for (int i = 0; i < 100 && two.responses == 0; ++i) {
    server.poll(10ms);
    two.sub.poll(10ms);
  }
  ASSERT_EQ(two.responses, 1);
  EXPECT_FALSE(two.accepted);
  EXPECT_NE(two.error.find("not the turn of agent 2"), std::string::npos);
  EXPECT_TRUE(server.simulator().history().empty());

  one.act(5, schema::Action::TURN_LEFT);  // a wrong turn number
  for (int i = 0; i < 100 && one.responses == 0; ++i) {
    server.poll(10ms);
    one.sub.poll(10ms);
  }
  EXPECT_FALSE(one.accepted);
  EXPECT_NE(one.error.find("sent turn 5 but the turn is 1"), std::string::npos);
  one.act(1, schema::Action::TURN_LEFT);
  for (int i = 0; i < 100 && one.responses == 1; ++i) {
    server.poll(10ms);
    one.sub.poll(10ms);
  }
  EXPECT_TRUE(one.accepted) << one.error;
  EXPECT_EQ(server.simulator().history().size(), 1u);
}

}  // namespace
}  // namespace knowteam::wumpus
