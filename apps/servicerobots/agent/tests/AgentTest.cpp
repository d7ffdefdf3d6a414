#include "AgentFixture.hpp"
#include "knowteam/servicerobots/agent/Experiment.hpp"

namespace knowteam::servicerobots::agent::test {
namespace {

// Asks the simulator's humans for a task and hands it to the robot, as the experiment does.
class TransportOnSmallMap : public AgentFixture {
 protected:
  std::optional<TransportTask> giveTask() {
    const auto given = taskFromTheHumans();
    if (given)
      robot->assign(*given);
    return given;
  }
};

TEST_F(TransportOnSmallMap, CompletesATransportTask) {
  start({5, 5});
  EXPECT_EQ(robot->planState(), "");  // nothing ran yet
  tick();
  EXPECT_EQ(robot->activity(), "WaitForTask");
  const auto given = giveTask();
  ASSERT_TRUE(given);
  ASSERT_TRUE(tickUntil([&] { return completed > 0; }, 3000))
      << "activity " << robot->activity() << " at " << toString(robot->worldModel().position());
  const Cup* delivered = nullptr;
  for (const auto& c : sim->world().cups())
    if (c.cell == given->destination)
      delivered = &c;
  ASSERT_NE(delivered, nullptr);
  EXPECT_EQ(delivered->colour, given->colour);
  EXPECT_GE(robot->searchesStarted(), 1u);
  tick();
  tick();
  EXPECT_TRUE(robot->idle());
  EXPECT_EQ(robot->activity(), "WaitForTask");
}

TEST_F(TransportOnSmallMap, OpensTheClosedOfficeDoorForTheBlueCup) {
  start({7, 6});
  tick();
  // The blue cup lies in the office behind the closed door (7,4); the destination is the corridor.
  robot->assign(task(CupColour::Blue, {1, 6}));
  ASSERT_TRUE(tickUntil([&] { return robot->worldModel().carrying().has_value(); }, 600));
  EXPECT_TRUE(sim->world().door(1011)->open);
  EXPECT_EQ(*robot->worldModel().carrying(), 1001);
  // Put down on the destination (the simulator knows no such task: nothing completes, and a cup
  // lying on its own destination is not taken up again).
  ASSERT_TRUE(tickUntil(
      [&] {
        return sim->world().cup(1001)->cell == std::optional<Cell>{Cell{1, 6}};
      },
      600));
  for (int i = 0; i < 30; ++i)
    tick();
  EXPECT_EQ(sim->world().cup(1001)->cell, (std::optional<Cell>{Cell{1, 6}}));
  EXPECT_EQ(robot->activity(), "Search");
}

TEST_F(TransportOnSmallMap, ACupBeamedAwaySendsTheRobotBackToSearch) {
  // A beam about every tick: the cup the robot approaches is soon somewhere it cannot see.
  start({12, 6}, KnowledgeConfig::Sensors, 0.05);
  tick();
  robot->assign(task(CupColour::Red, {12, 5}));
  bool approached = false, backToSearch = false;
  for (int i = 0; i < 3000 && !backToSearch; ++i) {
    tick();
    const auto& a = robot->activity();
    if (a == "Move cup" || a == "Manipulate pickup")
      approached = true;
    else if (approached && a == "Search" && !robot->worldModel().carrying())
      backToSearch = true;
  }
  ASSERT_TRUE(approached);
  EXPECT_TRUE(backToSearch);
  EXPECT_GE(robot->searchesStarted(), 2u);
  EXPECT_EQ(robot->planState(), "Search");
}

// Where the first search of a task goes, per knowledge configuration.
class SearchStart : public AgentFixture {
 protected:
  RoomType firstSearchRoom(KnowledgeConfig config) {
    start({7, 6}, config);
    // The department teaches by Inform; only the configurations with human knowledge use it.
    EXPECT_TRUE(teach(kDefaultLesson).accepted) << toString(config);
    tick();
    // Blue: its only cup lies behind the office's closed door, out of sight.
    robot->assign(task(CupColour::Blue, {1, 6}));
    tick();
    tick();
    EXPECT_TRUE(robot->firstSearchTarget()) << toString(config);
    if (!robot->firstSearchTarget())
      return RoomType::Floor;
    const Room* room = sim->world().map().roomAt(*robot->firstSearchTarget());
    return room ? room->type : RoomType::Floor;
  }
};

TEST_F(SearchStart, EachKnowledgeConfigurationChangesWhereTheSearchStarts) {
  const RoomType sensors = firstSearchRoom(KnowledgeConfig::Sensors);
  const RoomType commonsense = firstSearchRoom(KnowledgeConfig::Commonsense);
  const RoomType human = firstSearchRoom(KnowledgeConfig::Human);
  const RoomType shared = firstSearchRoom(KnowledgeConfig::Shared);
  EXPECT_EQ(commonsense, RoomType::Kitchen);  // ConceptNet: cups are in kitchens
  EXPECT_EQ(human, RoomType::Office);         // taught: look in the offices
  EXPECT_EQ(shared, RoomType::Office);        // nothing shared yet: as taught
  EXPECT_NE(sensors, RoomType::Kitchen);      // no prior: the nearest unseen cell
  EXPECT_NE(sensors, commonsense);
}

TEST_F(SearchStart, SharedSightingsLeadStraightToTheCup) {
  start({1, 6}, KnowledgeConfig::Shared);
  tick();
  robot->assign(task(CupColour::Blue, {1, 5}));
  // Teammate 2 saw the blue cup in the office (a shared predicate: no knowledge base changes).
  const auto shared = statusOf(say(robotPeer(2), dialogue::Performative::Inform,
                                   dialogue::Program{"cupAt(1001,blue,8,2).\n", false}));
  EXPECT_TRUE(shared.accepted) << shared.reason;
  ASSERT_TRUE(robot->worldModel().cup(1001));
  EXPECT_TRUE(robot->worldModel().cup(1001)->told);
  tick();
  tick();
  EXPECT_EQ(robot->targetCup(), std::optional<int>(1001));
  EXPECT_FALSE(robot->firstSearchTarget());  // no sweep needed
}

}  // namespace
}  // namespace knowteam::servicerobots::agent::test
