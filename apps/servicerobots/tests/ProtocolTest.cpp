// Commands and perceptions over the middleware (loopback TCP and IPC), and the wire forms.
#include <capnp/message.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include "TestMaps.hpp"
#include "knowteam/core/SimulatedClock.hpp"
#include "knowteam/servicerobots/Protocol.hpp"
#include "knowteam/servicerobots/SimulationLoop.hpp"
#include "knowteam/servicerobots/SimulatorClient.hpp"
#include "knowteam/servicerobots/SimulatorServer.hpp"

namespace knowteam::servicerobots {
namespace {

using namespace std::chrono_literals;

Command roundTrip(const Command& c) {
  capnp::MallocMessageBuilder m;
  toWire(c, m.initRoot<schema::Command>());
  return fromWire(m.getRoot<schema::Command>().asReader());
}

TEST(Protocol, EveryCommandSurvivesTheWire) {
  const std::vector<Command> commands{
      {1, 1, SpawnRobot{}},
      {1, 2, SpawnRobot{Cell{3, 4}}},
      {1, 3, Action::move(Direction::Left)},
      {1, 4, Action::open(1026)},
      {1, 5, Action::close(1027)},
      {1, 6, Action::pickUp(1000)},
      {1, 7, Action::putDown({5, 6})},
      {2000, 8, GiveTask{}},
      {2000, 9, Teach{"likely(cup, office)."}},
  };
  for (const auto& c : commands) {
    const Command back = roundTrip(c);
    EXPECT_EQ(back.agentId, c.agentId);
    EXPECT_EQ(back.commandId, c.commandId);
    EXPECT_EQ(back.what.index(), c.what.index()) << c.commandId;
    if (const auto* a = std::get_if<Action>(&c.what)) {
      EXPECT_EQ(std::get<Action>(back.what), *a);
    }
  }
  EXPECT_EQ(std::get<SpawnRobot>(roundTrip(commands[1]).what).at, (Cell{3, 4}));
  EXPECT_EQ(std::get<Teach>(roundTrip(commands[8]).what).asp, "likely(cup, office).");
}

TEST(Protocol, EventsAndPerceptionsSurviveTheWire) {
  World world = test::smallWorld();
  ASSERT_TRUE(world.addAgent({1, AgentKind::Robot, {9, 6}, {}}).accepted);
  const Perception p = perceive(world, 1);
  capnp::MallocMessageBuilder m;
  toWire(p, 42, m.initRoot<schema::Perception>());
  const Perception q = fromWire(m.getRoot<schema::Perception>().asReader());
  EXPECT_EQ(q.position, p.position);
  EXPECT_EQ(q.visibleCells, p.visibleCells);
  ASSERT_EQ(q.cups.size(), p.cups.size());
  EXPECT_EQ(q.doors.size(), p.doors.size());
  EXPECT_EQ(q.agents.size(), p.agents.size());
  EXPECT_FALSE(q.carrying);

  const std::vector<Event> events{
      {1, AgentSpawned{1, AgentKind::Robot, {1, 5}}},
      {2, CupBeamed{1000, {2, 2}, {8, 1}, Area::Office}},
      {3, TaskGiven{{4, 2000, CupColour::Yellow, {3, 6}, Area::Elsewhere, 3}}},
      {4, TaskCompleted{4, 1, 1002, 99}},
      {5, Taught{2000, "a :- b."}},
  };
  for (const auto& e : events) {
    capnp::MallocMessageBuilder w;
    toWire(e, w.initRoot<schema::WorldEvent>());
    EXPECT_EQ(toString(fromWire(w.getRoot<schema::WorldEvent>().asReader())), toString(e));
  }
}

// Steps the server and polls the clients until `done` or `rounds` steps have passed.
template <typename Done>
bool pump(SimulatorServer& server, std::vector<SimulatorClient*> clients, Done done,
          int rounds = 3000) {
  for (int i = 0; i < rounds; ++i) {
    server.step();
    for (auto* c : clients)
      c->poll(1ms);
    if (done())
      return true;
  }
  return false;
}

void roundTripOver(const std::string& publishAddress, const std::string& commandAddress) {
  net::Context context;
  SimulatorOptions o;
  o.meanBeamSeconds = 0;
  Simulator sim(test::smallWorld(), o);
  SimulatorServerOptions so;
  so.publishAddress = publishAddress;
  so.commandAddress = commandAddress;
  SimulatorServer server(context, sim, so);
  SimulatorClient robot(context, server.publishEndpoint(), server.commandEndpoint(), 1);
  SimulatorClient human(context, server.publishEndpoint(), server.commandEndpoint(), 2000);

  // PUB/SUB drops what is sent before the subscriptions arrive: ask again until heard.
  int asked = 0;
  ASSERT_TRUE(pump(server, {&robot, &human}, [&] {
    if (robot.perception())
      return true;
    if (asked++ % 50 == 0)
      robot.spawn(Cell{7, 5});
    return false;
  }));
  EXPECT_EQ(robot.perception()->position, (Cell{7, 5}));
  robot.takeResults();

  const auto refused = robot.act(Action::move(Direction::Up));
  std::vector<CommandDone> results;
  ASSERT_TRUE(pump(server, {&robot}, [&] {
    for (auto& r : robot.takeResults())
      results.push_back(r);
    return !results.empty();
  }));
  EXPECT_EQ(results[0].commandId, refused);
  EXPECT_FALSE(results[0].accepted);
  EXPECT_EQ(results[0].reason, "door 1011 at (7,4) is closed");

  robot.act(Action::open(1011));
  robot.act(Action::move(Direction::Up));
  ASSERT_TRUE(pump(server, {&robot}, [&] { return robot.perception()->position == Cell{7, 4}; }));
  const auto& p = *robot.perception();
  bool seesBlue = false;
  for (const auto& c : p.cups)
    seesBlue = seesBlue || c.id == 1001;
  EXPECT_TRUE(seesBlue);

  // The human teaches; everyone hears it on the event topic.
  human.takeEvents();
  robot.takeEvents();
  int heard = 0;
  bool sent = false;
  ASSERT_TRUE(pump(server, {&robot, &human}, [&] {
    if (!sent) {
      human.teach("lookIn(office).");
      sent = true;
    }
    for (const auto& e : robot.takeEvents())
      if (const auto* t = std::get_if<Taught>(&e.body))
        heard += t->asp == "lookIn(office)." && t->humanId == 2000 ? 1 : 0;
    return heard > 0;
  }));
  EXPECT_EQ(server.commandsMalformed(), 0u);
}

TEST(Protocol, RoundTripOverLoopbackTcp) {
  roundTripOver("tcp://127.0.0.1:*", "tcp://127.0.0.1:*");
}

TEST(Protocol, RoundTripOverIpc) {
  const std::string base = "ipc://" + ::testing::TempDir() + "srsim-" + std::to_string(::getpid());
  roundTripOver(base + "-pub", base + "-cmd");
}

TEST(Protocol, ASnapshotSurvivesTheWire) {
  SimulatorOptions o;
  o.meanBeamSeconds = 0;
  Simulator sim(test::smallWorld(), o);
  sim.submit({1, 0, SpawnRobot{Cell{2, 3}}});
  sim.submit({1, 0, Action::pickUp(1000)});
  sim.submit({0, 0, GiveTask{}});
  sim.tick();
  const WorldState before = worldState(sim);
  capnp::MallocMessageBuilder m;
  toWire(before, m.initRoot<schema::WorldSnapshot>());
  const WorldState after = fromWire(m.getRoot<schema::WorldSnapshot>().asReader());
  EXPECT_EQ(after.tick, 1u);
  ASSERT_EQ(after.agents.size(), before.agents.size());
  ASSERT_EQ(after.cups.size(), 3u);
  ASSERT_EQ(after.doors.size(), before.doors.size());
  ASSERT_EQ(after.tasks.size(), 1u);
  EXPECT_EQ(after.tasks[0].destination, before.tasks[0].destination);
  for (std::size_t i = 0; i < after.cups.size(); ++i) {
    EXPECT_EQ(after.cups[i].id, before.cups[i].id);
    EXPECT_EQ(after.cups[i].cell, before.cups[i].cell);
    EXPECT_EQ(after.cups[i].carrier, before.cups[i].carrier);
  }
  const Cup* red = nullptr;
  for (const auto& c : after.cups)
    red = c.id == 1000 ? &c : red;
  ASSERT_NE(red, nullptr);
  EXPECT_EQ(red->carrier, std::optional<int>(1));
  EXPECT_FALSE(red->cell);
  for (std::size_t i = 0; i < after.doors.size(); ++i)
    EXPECT_EQ(after.doors[i].open, before.doors[i].open);
}

// A client that joins after the world changed learns it from the next snapshot, not from events
// it never heard.
TEST(Protocol, ALateClientHearsASnapshot) {
  net::Context context;
  SimulatorOptions o;
  o.meanBeamSeconds = 0;
  Simulator sim(test::smallWorld(), o);
  SimulatorServer server(context, sim);
  sim.submit({1, 0, SpawnRobot{Cell{7, 5}}});
  sim.submit({1, 0, Action::open(1011)});
  for (int i = 0; i < 40; ++i)
    server.step();
  SimulatorClient late(context, server.publishEndpoint(), server.commandEndpoint(), 9);
  ASSERT_TRUE(pump(server, {&late}, [&] { return late.snapshot().has_value(); }));
  const auto& s = *late.snapshot();
  EXPECT_EQ(s.tick % 30, 0u);
  bool open = false;
  for (const auto& d : s.doors)
    open = open || (d.id == 1011 && d.open);
  EXPECT_TRUE(open);
  ASSERT_EQ(s.agents.size(), 2u);  // the human 2000 and robot 1
  EXPECT_GE(server.snapshotsPublished(), 2u);
}

TEST(Protocol, TheServerOnASimulatedClockLoop) {
  net::Context context;
  SimulatorOptions o;
  o.meanBeamSeconds = 0;
  Simulator sim(test::smallWorld(), o);
  SimulatorServer server(context, sim);
  SimulatedClock clock;
  SimulationLoop loop(clock, sim.tickPeriod(), [&] { server.step(); });
  loop.start();
  clock.advance(2s);
  EXPECT_EQ(sim.ticks(), 60u);
}

}  // namespace
}  // namespace knowteam::servicerobots
