// A robot agent live over the middleware (loopback TCP): the simulator's protocol, sealed speech
// acts from a human, and its engine's messages for a monitor.
#include <gtest/gtest.h>

#include <chrono>
#include <mutex>

#include "AgentFixture.hpp"
#include "knowteam/net/Context.hpp"
#include "knowteam/net/NetworkTeamChannel.hpp"
#include "knowteam/servicerobots/SimulatorServer.hpp"
#include "knowteam/servicerobots/agent/LiveRobot.hpp"

namespace knowteam::servicerobots::agent::test {
namespace {

using namespace std::chrono_literals;

TEST(LiveRobot, AHumansCommandOverTheMiddlewareIsCarriedOutAndTheMonitorSeesTheEngine) {
  const auto plans = loadTransportPlans();
  net::Context context;
  SimulatorOptions so;
  so.meanBeamSeconds = 0;
  Simulator sim(smallWorld(), so);
  std::optional<TransportTask> given;
  int completed = 0;
  SimulatorServerOptions server;
  server.onEvent = [&](const Event& e) {
    if (const auto* g = std::get_if<TaskGiven>(&e.body))
      given = g->task;
    completed += std::holds_alternative<TaskCompleted>(e.body) ? 1 : 0;
  };
  SimulatorServer srv(context, sim, server);

  dialogue::Identity robotId = dialogue::Identity::generate("robot1");
  robotId.id = robotAgentId(1);
  dialogue::Identity human = dialogue::Identity::generate("department");
  human.id = humanAgentId(0);
  dialogue::Directory robotPeers, humanPeers;
  robotPeers.add({human.id, human.name, human.keys.publicKey, dialogue::PeerRole::Human});
  humanPeers.add({robotId.id, robotId.name, robotId.keys.publicKey, dialogue::PeerRole::Teammate});

  SimulatedClock clock;
  LiveRobotOptions o;
  o.robot.robotId = 1;
  o.robot.config = KnowledgeConfig::Human;
  o.simulator = srv.publishEndpoint();
  o.commands = srv.commandEndpoint();
  o.spawnAt = Cell{5, 5};
  o.monitor = "tcp://127.0.0.1:*";
  LiveRobot robot(context, sim.world().map(), *plans, clock, robotId, robotPeers, o);
  ASSERT_FALSE(robot.monitorEndpoint().empty());

  DialogueLinkOptions ho;
  ho.peerInboxes = {robot.dialogue().inboxEndpoint()};
  ho.peerOutboxes = {robot.dialogue().outboxEndpoint()};
  DialogueLink department(context, human, humanPeers, ho);

  // A monitor (as the Studio's) hears the engine's EngineInfo.
  net::NetworkTeamChannelOptions mo;
  mo.name = "monitor";
  mo.peers = {robot.monitorEndpoint()};
  net::NetworkTeamChannel monitor(context, mo);
  std::mutex mutex;
  std::optional<engine::EngineInfo> info;
  monitor.setReceiver([&](const engine::TeamMessage& m) {
    if (const auto* i = std::get_if<engine::EngineInfo>(&m)) {
      std::lock_guard lock(mutex);
      info = *i;
    }
  });

  dialogue::SpeechAct lesson, command;
  lesson.id = 1;
  lesson.sender = human.id;
  lesson.receivers = {robotId.id};
  lesson.performative = dialogue::Performative::Inform;
  lesson.content = dialogue::Program{"likely(workroom, 100000).", false};
  std::optional<dialogue::Status> lessonReply, commandReply;
  bool askedTask = false;
  int round = 0;
  for (; round < 9000 && completed == 0; ++round) {
    srv.step();
    clock.advance(sim.tickPeriod());
    robot.poll(1ms);
    department.poll(0ms, [&](const dialogue::SpeechAct& reply, const dialogue::Peer&) {
      const auto* s = std::get_if<dialogue::Status>(&reply.content);
      if (s && reply.answers == lesson.id)
        lessonReply = *s;
      if (s && given && reply.answers == command.id)
        commandReply = *s;
    });
    if (!robot.spawned())
      continue;
    // PUB/SUB drops what is sent before the subscriptions arrive: resend (the same act, which
    // the robot's dialogue manager carries out once) until the reply comes.
    if (!lessonReply && round % 20 == 0)
      department.send(lesson);
    if (lessonReply && !askedTask) {
      sim.submit({0, 0, GiveTask{}});
      askedTask = true;
    }
    if (given && !commandReply && round % 20 == 0) {
      command = lesson;
      command.id = 2;
      command.performative = dialogue::Performative::Command;
      command.content = transportCommand(*given);
      department.send(command);
    }
  }
  ASSERT_TRUE(lessonReply);
  EXPECT_TRUE(lessonReply->accepted) << lessonReply->reason;
  ASSERT_TRUE(commandReply);
  EXPECT_TRUE(commandReply->accepted) << commandReply->reason;
  EXPECT_EQ(commandReply->reason, "queued as task 1");
  EXPECT_EQ(completed, 1) << "after " << round << " rounds, activity " << robot.robot().activity();
  // The loop ends on the simulator's own event; the robot hears of it over the middleware a
  // little later (bounded wait, no sleeps).
  for (int i = 0; i < 1000 && robot.tasksCompleted() == 0; ++i)
    robot.poll(1ms);
  EXPECT_EQ(robot.tasksCompleted(), 1u);
  EXPECT_EQ(robot.robot().knowledge().priorities().at(RoomType::Office), 100000);
  // The monitor heard who the robot is and where its engine is (bounded wait, no sleeps).
  for (int i = 0; i < 200; ++i) {
    {
      std::lock_guard lock(mutex);
      if (info && !info->currentPlan.empty())
        break;
    }
    srv.step();
    clock.advance(sim.tickPeriod());
    robot.poll(1ms);
  }
  std::lock_guard lock(mutex);
  ASSERT_TRUE(info);
  EXPECT_EQ(info->sender, robotAgentId(1));
  EXPECT_EQ(info->masterPlan, "ServeMaster");
  EXPECT_FALSE(info->currentPlan.empty());
  EXPECT_FALSE(info->currentState.empty());
}

}  // namespace
}  // namespace knowteam::servicerobots::agent::test
