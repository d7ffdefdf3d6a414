// The actions of thesis Table 11.4 and their preconditions (§11.2) on the small map:
// kitchen door 1010 at (2,4) open, office door 1011 at (7,4) closed, red cup 1000 at (2,2),
// blue cup 1001 at (8,2), yellow cup 1002 at (10,6), human 2000 at (12,6).
#include <gtest/gtest.h>

#include "TestMaps.hpp"

namespace knowteam::servicerobots {
namespace {

using test::snapshot;

class Actions : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(world.addAgent({1, AgentKind::Robot, {7, 5}, {}}).accepted);
    ASSERT_TRUE(world.addAgent({2, AgentKind::Robot, {2, 5}, {}}).accepted);
  }
  // Expects a refusal whose reason contains `why`, and no change at all.
  void expectRefused(int agent, const Action& action, const std::string& why) {
    const auto before = snapshot(world);
    const auto outcome = world.apply(agent, action);
    EXPECT_FALSE(outcome.accepted) << toString(action);
    EXPECT_NE(outcome.reason.find(why), std::string::npos)
        << toString(action) << ": " << outcome.reason;
    EXPECT_EQ(snapshot(world), before) << toString(action);
  }
  void expectDone(int agent, const Action& action) {
    const auto outcome = world.apply(agent, action);
    EXPECT_TRUE(outcome.accepted) << toString(action) << ": " << outcome.reason;
  }
  Cell at(int agent) const { return world.agent(agent)->cell; }

  World world = test::smallWorld();
};

TEST_F(Actions, MoveGoesToTheAdjacentCellInAnyDirectionWithoutTurning) {
  expectDone(1, Action::move(Direction::Down));
  EXPECT_EQ(at(1), (Cell{7, 6}));
  expectDone(1, Action::move(Direction::Left));
  EXPECT_EQ(at(1), (Cell{6, 6}));
  expectDone(1, Action::move(Direction::Right));
  expectDone(1, Action::move(Direction::Up));
  EXPECT_EQ(at(1), (Cell{7, 5}));
}

TEST_F(Actions, MoveIsRefusedIntoAWallOrAClosedDoorAndChangesNothing) {
  expectDone(1, Action::move(Direction::Down));
  expectRefused(1, Action::move(Direction::Down), "a wall is at (7,7)");
  expectDone(1, Action::move(Direction::Up));
  expectRefused(1, Action::move(Direction::Up), "door 1011 at (7,4) is closed");
  expectRefused(7, Action::move(Direction::Up), "no agent 7");
}

TEST_F(Actions, MoveThroughAnOpenDoor) {
  expectDone(2, Action::move(Direction::Up));
  EXPECT_EQ(at(2), (Cell{2, 4}));
  expectDone(2, Action::move(Direction::Up));
  EXPECT_EQ(at(2), (Cell{2, 3}));
}

TEST_F(Actions, AgentsMayShareACell) {
  ASSERT_TRUE(world.addAgent({3, AgentKind::Robot, {7, 6}, {}}).accepted);
  expectDone(1, Action::move(Direction::Down));
  EXPECT_EQ(at(1), at(3));
}

TEST_F(Actions, OpenNeedsAnAdjacentClosedDoor) {
  expectRefused(2, Action::open(1011), "door 1011 at (7,4) is not adjacent to (2,5)");
  expectRefused(1, Action::open(1010), "is not adjacent");
  expectRefused(1, Action::open(4242), "no door 4242");
  expectRefused(2, Action::open(1010), "door 1010 at (2,4) is already open");
  expectDone(1, Action::open(1011));
  EXPECT_TRUE(world.door(1011)->open);
  EXPECT_FALSE(world.blocked({7, 4}));
  expectDone(1, Action::move(Direction::Up));
  EXPECT_EQ(at(1), (Cell{7, 4}));
}

TEST_F(Actions, CloseNeedsAnAdjacentOpenDoorWithNobodyInIt) {
  expectRefused(1, Action::close(1011), "door 1011 at (7,4) is already closed");
  expectRefused(1, Action::close(1010), "is not adjacent to (7,5)");
  expectDone(2, Action::move(Direction::Up));  // robot 2 stands in the door
  ASSERT_TRUE(world.addAgent({3, AgentKind::Robot, {2, 5}, {}}).accepted);
  expectRefused(3, Action::close(1010), "door 1010 at (2,4) is blocked by robot 2");
  expectDone(2, Action::move(Direction::Up));
  expectDone(3, Action::close(1010));
  EXPECT_FALSE(world.door(1010)->open);
  EXPECT_TRUE(world.blocked({2, 4}));
  expectRefused(3, Action::move(Direction::Up), "door 1010 at (2,4) is closed");
  expectRefused(2, Action::move(Direction::Down), "door 1010 at (2,4) is closed");
  expectDone(2, Action::open(1010));  // from inside the kitchen
}

TEST_F(Actions, PickUpNeedsTheCupWithinReachFreeHandsAndNobodyElseHoldingIt) {
  expectRefused(1, Action::pickUp(1002), "cup 1002 at (10,6) is out of reach of (7,5)");
  expectRefused(1, Action::pickUp(99), "no cup 99");
  expectDone(1, Action::move(Direction::Right));
  expectDone(1, Action::move(Direction::Right));
  expectRefused(1, Action::pickUp(1002), "out of reach of (9,5)");  // diagonal
  expectDone(1, Action::move(Direction::Down));
  expectDone(1, Action::pickUp(1002));
  EXPECT_EQ(world.agent(1)->carrying, 1002);
  EXPECT_EQ(world.cup(1002)->carrier, 1);
  EXPECT_FALSE(world.cup(1002)->cell);
  EXPECT_EQ(world.cupAt({10, 6}), nullptr);
  ASSERT_TRUE(world.addAgent({3, AgentKind::Human, {10, 5}, {}}).accepted);
  expectRefused(3, Action::pickUp(1002), "cup 1002 is taken by agent 1");
}

TEST_F(Actions, PickUpFromTheOwnCellAndOnlyOneCupAtATime) {
  ASSERT_TRUE(world.addAgent({3, AgentKind::Robot, {2, 2}, {}}).accepted);
  expectDone(3, Action::pickUp(1000));
  expectDone(3, Action::putDown({2, 1}));
  expectDone(3, Action::move(Direction::Up));
  expectDone(3, Action::pickUp(1000));  // on the own cell
  ASSERT_TRUE(world.addAgent({4, AgentKind::Robot, {8, 3}, {}}).accepted);
  expectDone(4, Action::pickUp(1001));
  expectRefused(4, Action::pickUp(1001), "already carrying cup 1001");
}

TEST_F(Actions, PutDownNeedsACupAndAFreeCellWithinReach) {
  expectRefused(1, Action::putDown({7, 6}), "carrying nothing");
  ASSERT_TRUE(world.addAgent({3, AgentKind::Robot, {3, 2}, {}}).accepted);
  expectDone(3, Action::pickUp(1000));
  expectRefused(3, Action::putDown({5, 2}), "(5,2) is out of reach of (3,2)");
  expectRefused(3, Action::putDown({2, 3}), "out of reach");  // diagonal
  expectDone(3, Action::move(Direction::Down));               // (3,3)
  expectRefused(3, Action::putDown({3, 4}), "a wall is at (3,4)");
  expectDone(3, Action::move(Direction::Left));  // (2,3), above the kitchen door
  expectRefused(3, Action::putDown({2, 4}), "door 1010 is at (2,4)");
  expectDone(3, Action::putDown({2, 3}));
  EXPECT_EQ(world.cupAt({2, 3})->id, 1000);
  EXPECT_FALSE(world.agent(3)->carrying);
  EXPECT_FALSE(world.cup(1000)->carrier);
  ASSERT_TRUE(world.addAgent({4, AgentKind::Robot, {8, 3}, {}}).accepted);
  expectDone(4, Action::pickUp(1001));
  ASSERT_TRUE(world.beam(1002, {8, 2}).accepted);
  expectRefused(4, Action::putDown({8, 2}), "cup 1002 is at (8,2)");
  expectRefused(4, Action::move(Direction::Down), "a wall is at (8,4)");
}

TEST_F(Actions, ACarriedCupTravelsWithItsAgent) {
  ASSERT_TRUE(world.addAgent({3, AgentKind::Robot, {2, 3}, {}}).accepted);
  expectDone(3, Action::pickUp(1000));
  expectDone(3, Action::move(Direction::Down));
  expectDone(3, Action::move(Direction::Down));
  expectDone(3, Action::putDown({3, 5}));
  EXPECT_EQ(world.cupAt({3, 5})->id, 1000);
}

TEST_F(Actions, HumansActLikeRobots) {
  expectDone(2000, Action::move(Direction::Left));
  expectDone(2000, Action::pickUp(1002));
  EXPECT_EQ(world.cup(1002)->carrier, 2000);
}

TEST(World, AddAgentRefusesTakenIdsWallsAndDoors) {
  World world = test::smallWorld();
  EXPECT_NE(
      world.addAgent({2000, AgentKind::Robot, {1, 5}, {}}).reason.find("agent id 2000 is taken"),
      std::string::npos);
  EXPECT_NE(world.addAgent({1, AgentKind::Robot, {0, 0}, {}}).reason.find("cannot start at (0,0)"),
            std::string::npos);
  EXPECT_NE(world.addAgent({1, AgentKind::Robot, {2, 4}, {}}).reason.find("in the door at (2,4)"),
            std::string::npos);
  EXPECT_EQ(world.agents().size(), 1u);
}

TEST(World, BeamMovesOnlyFreeCupsToCellsThatHoldCups) {
  World world = test::smallWorld();
  EXPECT_TRUE(world.beam(1000, {6, 6}).accepted);
  EXPECT_EQ(world.cupAt({6, 6})->id, 1000);
  EXPECT_EQ(world.cupAt({2, 2}), nullptr);
  EXPECT_FALSE(world.beam(1001, {6, 6}).accepted);  // a cup is there
  EXPECT_FALSE(world.beam(1001, {2, 4}).accepted);  // a door
  EXPECT_FALSE(world.beam(1001, {0, 0}).accepted);  // a wall
  ASSERT_TRUE(world.addAgent({1, AgentKind::Robot, {8, 3}, {}}).accepted);
  ASSERT_TRUE(world.apply(1, Action::pickUp(1001)).accepted);
  EXPECT_NE(world.beam(1001, {1, 1}).reason.find("cup 1001 is carried"), std::string::npos);
}

}  // namespace
}  // namespace knowteam::servicerobots
