#include <gtest/gtest.h>

#include "knowteam/core/Error.hpp"
#include "knowteam/core/SystemClock.hpp"
#include "knowteam/dialogue/DialogueAgent.hpp"
#include "knowteam/dialogue/DialogueManager.hpp"
#include "knowteam/dialogue/IdentityFile.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"
#include "knowteam/net/Context.hpp"
#include "knowteam/servicerobots/ObjectsFile.hpp"
#include "knowteam/servicerobots/SimulatorServer.hpp"
#include "knowteam/servicerobots/TmxLoader.hpp"
#include "knowteam/studio/ServiceRobotView.hpp"

namespace knowteam::studio {
namespace {

namespace sr = servicerobots;
using nlohmann::json;

ServiceRobotView smallMap() {
  return ServiceRobotView(ServiceRobotViewOptions{KNOWTEAM_SMALL_MAP, {}, {}, {}, {}, {}});
}

const json* byId(const json& list, int id) {
  for (const auto& e : list)
    if (e["id"] == id)
      return &e;
  return nullptr;
}

TEST(ServiceRobotViewTest, ServesTheMapAndTheObjectsFilesState) {
  auto view = smallMap();
  const json map = view.map();
  EXPECT_EQ(map["width"], 14);
  EXPECT_EQ(map["height"], 8);
  EXPECT_EQ(map["rows"][0], "##############");
  EXPECT_EQ(map["rows"][1], "#....#....#..#");
  EXPECT_FALSE(map["rooms"].empty());
  const json s = view.snapshot();
  EXPECT_EQ(s["cups"].size(), 3u);
  ASSERT_NE(byId(s["cups"], 1000), nullptr);
  EXPECT_EQ((*byId(s["cups"], 1000))["colour"], "red");
  ASSERT_NE(byId(s["doors"], 1011), nullptr);
  EXPECT_EQ((*byId(s["doors"], 1011))["open"], false);
}

// The panel's `say` line: sealed speech acts to a robot agent's dialogue manager over loopback
// TCP (the robot here: a DialogueAgent with a manager, as knowteam srsim agent answers).
TEST(ServiceRobotViewTest, SaySendsSpeechActsToARobotAgent) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "srsim-view-say";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto alice = dialogue::Identity::generate("alice");
  const auto robotSelf = dialogue::Identity::generate("robot1");
  dialogue::saveIdentity(dir / "alice.id", alice);
  dialogue::savePublicPart(dir / "robot1.pub", robotSelf);

  net::Context context;
  SystemClock clock;
  kb::KnowledgeBase kb;
  dialogue::TaskQueue tasks;
  dialogue::AccessPolicy policy;
  policy.teachers = {alice.id};
  dialogue::DialogueManager manager(robotSelf.id, kb, policy, tasks, clock);
  dialogue::Directory robotPeers;
  robotPeers.add({alice.id, alice.name, alice.keys.publicKey, dialogue::PeerRole::Human});
  dialogue::DialogueAgent robot(context, robotSelf, robotPeers, clock, &manager);
  const std::string inbox = robot.bindInbox("tcp://127.0.0.1:*");
  const std::string outbox = robot.bind("tcp://127.0.0.1:*");
  robot.start();

  ServiceRobotViewOptions o{KNOWTEAM_SMALL_MAP, {}, {}, {}, {}, {}};
  o.identity = dir / "alice.id";
  o.robots = {(dir / "robot1.pub").string() + "=" + inbox + "," + outbox};
  ServiceRobotView view(o);
  const json command = view.send("say robot1 command transport task=1 colour=red x=3 y=4");
  EXPECT_EQ(command["accepted"], true) << command.dump();
  EXPECT_EQ(command["reason"], "queued as task 1");
  ASSERT_EQ(tasks.size(), 1u);
  EXPECT_EQ(tasks.tryPop()->task.name, "transport");
  EXPECT_EQ(view.send("say robot1 inform p(1).")["accepted"], true);
  const json answer = view.send("say robot1 query p(wildcard)");
  ASSERT_EQ(answer["inAll"].size(), 1u);
  EXPECT_EQ(answer["inAll"][0], "p(1)");
  EXPECT_EQ(view.snapshot()["results"].back()["agent"], "robot1");
  EXPECT_THROW(view.send("say robot9 inform q."), InputError);
  EXPECT_THROW(view.send("say robot1 sing"), InputError);
  // Without an identity the panel says how to get one.
  auto plain = smallMap();
  try {
    plain.send("say robot1 inform q.");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--srsim-identity"), std::string::npos);
  }
  view.close();
  robot.stop();
  std::filesystem::remove_all(dir);
}

// A panel that joined late: the simulator's snapshot replaces the objects file's stale state.
TEST(ServiceRobotViewTest, ASnapshotReplacesWhatThePanelPiecedTogether) {
  auto view = smallMap();
  sr::WorldState w;
  w.tick = 300;
  w.agents = {{1, sr::AgentKind::Robot, {7, 5}, 1000}, {2000, sr::AgentKind::Human, {12, 6}, {}}};
  w.cups = {{1000, sr::CupColour::Red, std::nullopt, 1},
            {1001, sr::CupColour::Blue, sr::Cell{9, 1}, std::nullopt},
            {1002, sr::CupColour::Yellow, sr::Cell{3, 6}, std::nullopt}};
  w.doors = {{1010, {2, 4}, true}, {1011, {7, 4}, true}};
  w.tasks = {{4, 0, sr::CupColour::Yellow, {12, 2}, sr::Area::Elsewhere, 250}};
  view.apply(w);
  json s = view.snapshot();
  EXPECT_EQ(s["tick"], 300);
  EXPECT_EQ((*byId(s["cups"], 1000))["carrier"], 1);
  EXPECT_EQ((*byId(s["cups"], 1001))["x"], 9);
  EXPECT_EQ((*byId(s["doors"], 1011))["open"], true);
  EXPECT_EQ((*byId(s["agents"], 1))["carrying"], 1000);
  ASSERT_EQ(s["tasks"].size(), 1u);
  // An older snapshot (delayed on the way) changes nothing.
  w.tick = 200;
  w.doors = {{1010, {2, 4}, false}, {1011, {7, 4}, false}};
  view.apply(w);
  EXPECT_EQ((*byId(view.snapshot()["doors"], 1011))["open"], true);
}

TEST(ServiceRobotViewTest, FollowsSpawnsPerceptionsBeamsAndTasks) {
  auto view = smallMap();
  const auto v0 = view.snapshot()["version"].get<std::uint64_t>();
  view.apply(sr::Event{3, sr::AgentSpawned{1, sr::AgentKind::Robot, {6, 5}}});
  sr::Perception p;
  p.agentId = 1;
  p.position = {7, 5};
  p.doors = {{1011, {7, 4}, true}};
  p.cups = {{1002, sr::CupColour::Yellow, {9, 6}}};
  view.apply(p, 4);
  view.apply(sr::Event{5, sr::CupBeamed{1000, {2, 2}, {3, 3}, sr::Area::Kitchen}});
  sr::TransportTask task{7, 0, sr::CupColour::Blue, {12, 2}, sr::Area::Elsewhere, 5};
  view.apply(sr::Event{5, sr::TaskGiven{task}});
  json s = view.snapshot();
  EXPECT_GT(s["version"].get<std::uint64_t>(), v0);
  ASSERT_NE(byId(s["agents"], 1), nullptr);
  EXPECT_EQ((*byId(s["agents"], 1))["x"], 7);
  EXPECT_EQ((*byId(s["doors"], 1011))["open"], true);
  EXPECT_EQ((*byId(s["cups"], 1002))["x"], 9);
  EXPECT_EQ((*byId(s["cups"], 1000))["y"], 3);
  ASSERT_EQ(s["tasks"].size(), 1u);
  EXPECT_EQ(s["tasks"][0]["colour"], "blue");

  // Carrying a cup, then putting it down unseen: it lies on the robot's cell.
  p.carrying = 1002;
  p.cups.clear();
  view.apply(p, 6);
  EXPECT_EQ((*byId(view.snapshot()["cups"], 1002))["carrier"], 1);
  p.carrying.reset();
  p.position = {8, 5};
  view.apply(p, 7);
  s = view.snapshot();
  EXPECT_EQ((*byId(s["cups"], 1002))["x"], 8);
  EXPECT_FALSE((*byId(s["cups"], 1002)).contains("carrier"));

  view.apply(sr::Event{9, sr::TaskCompleted{7, 1, 1001, 4}});
  s = view.snapshot();
  EXPECT_TRUE(s["tasks"].empty());
  EXPECT_EQ(s["completed"].size(), 1u);
  // A perception that changes nothing within the same simulated second is no new version.
  const auto v = s["version"].get<std::uint64_t>();
  view.apply(p, 8);
  EXPECT_EQ(view.snapshot()["version"].get<std::uint64_t>(), v);
}

TEST(ServiceRobotViewTest, CommandLinesAreCheckedBeforeAnythingIsSent) {
  auto view = smallMap();
  EXPECT_THROW(view.send(""), InputError);
  EXPECT_THROW(view.send("fly 1"), InputError);
  EXPECT_THROW(view.send("move 1 sideways"), InputError);
  EXPECT_THROW(view.send("open one 1011"), InputError);
  EXPECT_THROW(view.send("teach"), InputError);
  try {
    view.send("task");
    FAIL() << "no command address";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--srsim-commands"), std::string::npos);
  }
}

// Over loopback against the simulator's own server, stepped by the test: commands typed into the
// view reach the simulator and what it publishes reaches the view.
TEST(ServiceRobotViewTest, SendsCommandsToAndFollowsARunningSimulator) {
  const std::filesystem::path map = KNOWTEAM_SMALL_MAP;
  sr::SimulatorOptions so;
  so.meanBeamSeconds = 0;
  sr::Simulator sim(
      sr::World(sr::loadTmxMap(map), sr::loadObjects(map.parent_path() / "Objects.conf")), so);
  net::Context context;
  sr::SimulatorServer server(context, sim);
  ServiceRobotView view(
      ServiceRobotViewOptions{map, {}, server.publishEndpoint(), server.commandEndpoint(), {}, {}});
  view.start();

  // PUB/SUB drops what is sent before the connections stand: the command is repeated every
  // tenth step until its effect shows; at most 500 steps of at most 10 ms.
  auto until = [&](const std::string& line, auto done) {
    for (int step = 0; step < 500; ++step) {
      if (step % 10 == 0)
        view.send(line);
      server.step();
      view.waitNewer(view.snapshot()["version"].get<std::uint64_t>(),
                     std::chrono::milliseconds(10));
      if (done(view.snapshot()))
        return true;
    }
    return false;
  };
  EXPECT_TRUE(until("spawn 1 6 5", [](const json& s) { return byId(s["agents"], 1) != nullptr; }));
  EXPECT_TRUE(until("move 1 right", [](const json& s) {
    const json* robot = byId(s["agents"], 1);
    return robot && (*robot)["x"] == 7;
  }));
  EXPECT_TRUE(until("task", [](const json& s) { return !s["tasks"].empty(); }));
  EXPECT_TRUE(
      until("teach likely(cup, kitchen).", [](const json& s) { return !s["taught"].empty(); }));
  // (A repeated "move 1 right" may have moved it further along the corridor.)
  ASSERT_NE(sim.world().agent(1), nullptr);
  EXPECT_GE(sim.world().agent(1)->cell.x, 7);
  EXPECT_EQ(sim.world().agent(1)->cell.y, 5);
}

TEST(ServiceRobotViewTest, AMissingMapIsAClearError) {
  EXPECT_THROW(
      ServiceRobotView(ServiceRobotViewOptions{"/nonexistent/Map.tmx", {}, {}, {}, {}, {}}),
      InputError);
}

}  // namespace
}  // namespace knowteam::studio
