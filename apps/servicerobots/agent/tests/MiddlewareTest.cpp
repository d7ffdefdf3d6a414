#include <gtest/gtest.h>

#include <chrono>

#include "AgentFixture.hpp"
#include "knowteam/net/Context.hpp"
#include "knowteam/servicerobots/SimulatorClient.hpp"
#include "knowteam/servicerobots/SimulatorServer.hpp"

namespace knowteam::servicerobots::agent::test {
namespace {

using namespace std::chrono_literals;

// The real path: the agent hears its perceptions and the world's events over the middleware
// (loopback TCP) and sends its actions as commands, one server step per round.
TEST(AgentOverTheMiddleware, CompletesATransportTask) {
  const auto plans = loadTransportPlans();
  net::Context context;
  SimulatorOptions o;
  o.meanBeamSeconds = 0;
  Simulator sim(smallWorld(), o);
  SimulatorServer server(context, sim);
  SimulatorClient client(context, server.publishEndpoint(), server.commandEndpoint(), 1);
  SimulatorClient human(context, server.publishEndpoint(), server.commandEndpoint(), 0);
  SimulatedClock clock;
  RobotAgentOptions ro;
  ro.robotId = 1;
  RobotAgent robot(sim.world().map(), *plans, clock, ro);

  bool askedTask = false, completed = false;
  std::uint64_t lastTick = 0, inFlight = 0;
  int round = 0;
  for (; round < 6000 && !completed; ++round) {
    server.step();
    clock.advance(sim.tickPeriod());
    client.poll(1ms);
    human.poll(0ms);
    // PUB/SUB drops what is sent before the subscriptions arrive: ask again until heard.
    if (!client.perception()) {
      if (round % 50 == 0)
        client.spawn(Cell{5, 5});
      continue;
    }
    if (!askedTask) {
      human.giveTask();
      askedTask = true;
    }
    for (auto& r : client.takeResults()) {
      if (r.commandId == inFlight)
        inFlight = 0;
      robot.onEvent({client.perceptionTick(), r});
    }
    for (auto& e : client.takeEvents()) {
      if (const auto* given = std::get_if<TaskGiven>(&e.body); given && robot.idle())
        robot.assign(given->task);
      if (std::holds_alternative<TaskCompleted>(e.body))
        completed = true;
      robot.onEvent(e);
    }
    // One command in flight: the next action is decided on a perception that shows the last.
    if (client.perceptionTick() != lastTick && inFlight == 0) {
      lastTick = client.perceptionTick();
      if (const auto action = robot.step(lastTick, *client.perception()))
        inFlight = client.act(*action);
    }
  }
  EXPECT_TRUE(completed) << "after " << round << " rounds, activity " << robot.activity();
  EXPECT_GT(server.commandsReceived(), 2u);
}

}  // namespace
}  // namespace knowteam::servicerobots::agent::test
