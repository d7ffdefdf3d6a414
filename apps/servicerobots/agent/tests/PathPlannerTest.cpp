#include <gtest/gtest.h>

#include "AgentFixture.hpp"
#include "knowteam/servicerobots/agent/PathPlanner.hpp"
#include "knowteam/servicerobots/agent/SearchFrontier.hpp"

namespace knowteam::servicerobots::agent::test {
namespace {

TEST(PathPlanner, ShortestPathThroughADoor) {
  const World world = smallWorld();
  PathPlanner planner(world.map());
  // From the corridor into the kitchen through its door (2,4).
  const auto path = planner.plan({5, 5}, {2, 2}, false);
  ASSERT_TRUE(path);
  EXPECT_EQ(path->size(), 6u);  // 3 left, 3 up
  EXPECT_EQ(path->back(), (Cell{2, 2}));
  Cell at{5, 5};
  for (const Cell c : *path) {
    EXPECT_TRUE(adjacent(at, c));
    EXPECT_FALSE(world.map().isWall(c));
    at = c;
  }
}

TEST(PathPlanner, WithinReachStopsNextToTheGoal) {
  const World world = smallWorld();
  PathPlanner planner(world.map());
  const auto path = planner.plan({5, 5}, {2, 2}, true);
  ASSERT_TRUE(path);
  EXPECT_EQ(path->size(), 5u);
  EXPECT_TRUE(withinReach(path->back(), {2, 2}));
  EXPECT_TRUE(planner.plan({2, 2}, {2, 3}, true)->empty());
}

TEST(PathPlanner, AClosedDoorCostsMoreAndAWallNeverPasses) {
  const World world = smallWorld();
  PathPlanner planner(world.map(), 50);
  const auto closed = [](Cell c) { return c == Cell{7, 4}; };
  // Into the office: only its door leads there, however costly.
  const auto path = planner.plan({7, 5}, {7, 2}, false, closed);
  ASSERT_TRUE(path);
  EXPECT_EQ(path->front(), (Cell{7, 4}));
  EXPECT_FALSE(planner.plan({7, 5}, {5, 2}, false));  // (5,2) is a wall
  const auto d = planner.distances({7, 5});
  EXPECT_EQ(d[static_cast<std::size_t>(2 * world.map().width() + 7)], 3);
  EXPECT_EQ(d[static_cast<std::size_t>(0 * world.map().width() + 0)], -1);
}

TEST(SearchFrontier, LikelierRoomsFirstThenNearest) {
  const World world = smallWorld();
  SearchFrontier frontier(world.map());
  WorldModel model(world.map());
  PathPlanner planner(world.map());
  const auto d = planner.distances({7, 6});
  const auto nearest = frontier.next(model, d, 0);
  ASSERT_TRUE(nearest);
  EXPECT_EQ(*nearest, (Cell{7, 6}));  // nothing seen yet: its own cell
  frontier.setPriorities({{RoomType::Storeroom, 5}, {RoomType::Kitchen, 2}});
  EXPECT_EQ(frontier.classes(), 3);
  EXPECT_EQ(frontier.classOf({11, 2}), 0);
  EXPECT_EQ(frontier.classOf({2, 2}), 1);
  EXPECT_EQ(frontier.classOf({7, 6}), 2);
  const auto store = frontier.next(model, d, 0);
  ASSERT_TRUE(store);
  EXPECT_EQ(world.map().roomAt(*store)->type, RoomType::Storeroom);
}

}  // namespace
}  // namespace knowteam::servicerobots::agent::test
