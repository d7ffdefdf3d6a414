#pragma once

// The simulator's small map (apps/servicerobots/examples/maps/small) with robots stepped tick by
// tick on a SimulatedClock, as the experiment steps them.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <optional>

#include "knowteam/core/SimulatedClock.hpp"
#include "knowteam/engine/model/Model.hpp"
#include "knowteam/servicerobots/ObjectsFile.hpp"
#include "knowteam/servicerobots/Simulator.hpp"
#include "knowteam/servicerobots/TmxLoader.hpp"
#include "knowteam/servicerobots/agent/RobotAgent.hpp"
#include "knowteam/servicerobots/agent/RobotSpeechActs.hpp"

namespace knowteam::servicerobots::agent::test {

inline std::filesystem::path smallMapDir() {
  return std::filesystem::path(KNOWTEAM_SOURCE_DIR) / "apps/servicerobots/examples/maps/small";
}
inline std::filesystem::path departmentMap() {
  return std::filesystem::path(KNOWTEAM_SHARED_DIR) / "maps/department/Department.tmx";
}

inline World smallWorld() {
  const auto objects = smallMapDir() / "Objects.conf";
  return World(loadTmxMap(smallMapDir() / "Small.tmx"), loadObjects(objects), objects.string());
}

// ConceptNet says cups are in kitchens.
inline std::vector<CommonsenseLocation> kitchenCommonsense() {
  return {{"kitchen", 2.0}};
}

class AgentFixture : public ::testing::Test {
 protected:
  void SetUp() override { plans = loadTransportPlans(); }

  // A simulator without beaming (unless asked) and one robot at `at`.
  void start(Cell at, KnowledgeConfig config = KnowledgeConfig::Sensors,
             double meanBeamSeconds = 0.0) {
    SimulatorOptions so;
    so.meanBeamSeconds = meanBeamSeconds;
    sim = std::make_unique<Simulator>(smallWorld(), so);
    RobotAgentOptions ro;
    ro.robotId = 1;
    ro.config = config;
    ro.commonsense = kitchenCommonsense();
    robot = std::make_unique<RobotAgent>(sim->world().map(), *plans, clock, ro);
    sim->submit({1, 0, SpawnRobot{at}});
    sim->tick();
    deliver();
  }
  // The simulator's humans give a task (so that the simulator can complete it); the robot sees
  // the simulator's events of that tick.
  std::optional<TransportTask> taskFromTheHumans() {
    sim->submit({0, 0, GiveTask{}});
    sim->tick();
    std::optional<TransportTask> given;
    for (const auto& e : sim->takeEvents()) {
      if (const auto* g = std::get_if<TaskGiven>(&e.body))
        given = g->task;
      robot->onEvent(e);
    }
    return given;
  }
  void deliver() {
    for (const auto& e : sim->takeEvents()) {
      if (std::holds_alternative<TaskCompleted>(e.body))
        ++completed;
      robot->onEvent(e);
    }
  }
  void tick() {
    for (const auto& p : sim->perceptions())
      if (p.agentId == robot->id())
        if (const auto a = robot->step(sim->ticks(), p))
          sim->submit({robot->id(), next++, *a});
    clock.advance(sim->tickPeriod());
    sim->tick();
    deliver();
  }
  // Ticks until `done` or `limit` ticks; whether `done` held.
  template <typename F>
  bool tickUntil(F done, int limit) {
    for (int i = 0; i < limit; ++i) {
      if (done())
        return true;
      tick();
    }
    return done();
  }
  TransportTask task(CupColour colour, Cell destination, int id = 1) {
    TransportTask t;
    t.id = id;
    t.colour = colour;
    t.destination = destination;
    return t;
  }

  // A speech act from `from` to the robot, as its Cap'n Proto bytes; the robot's reply.
  std::optional<dialogue::SpeechAct> say(const dialogue::Peer& from, dialogue::Performative p,
                                         dialogue::Content content) {
    dialogue::SpeechAct act;
    act.id = nextAct++;
    act.sender = from.id;
    act.receivers = {robotAgentId(robot->id())};
    act.performative = p;
    act.content = std::move(content);
    auto reply = robot->receive(dialogue::decode(dialogue::encode(act)), from);
    if (reply)
      reply = dialogue::decode(dialogue::encode(*reply));
    return reply;
  }
  // The reply's Status (accepted false and the content's kind when it is none).
  static dialogue::Status statusOf(const std::optional<dialogue::SpeechAct>& reply) {
    if (!reply)
      return {false, "no reply"};
    if (const auto* s = std::get_if<dialogue::Status>(&reply->content))
      return *s;
    return {false, "no status"};
  }
  dialogue::Status teach(const std::string& asp, int humanId = 0) {
    return statusOf(
        say(humanPeer(humanId), dialogue::Performative::Inform, dialogue::Program{asp, false}));
  }
  dialogue::Status command(const TransportTask& t, int humanId = 0) {
    return statusOf(say(humanPeer(humanId), dialogue::Performative::Command, transportCommand(t)));
  }

  std::unique_ptr<engine::model::Model> plans;
  std::uint64_t nextAct = 1;
  SimulatedClock clock;
  std::unique_ptr<Simulator> sim;
  std::unique_ptr<RobotAgent> robot;
  std::uint64_t next = 1;
  int completed = 0;
};

}  // namespace knowteam::servicerobots::agent::test
