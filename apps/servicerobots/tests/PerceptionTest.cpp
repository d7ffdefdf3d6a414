// Ray-cast perception (thesis §11.2): 10 cells, not through walls or closed doors, not around
// corners.
#include <gtest/gtest.h>

#include <algorithm>

#include "TestMaps.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/servicerobots/Perception.hpp"

namespace knowteam::servicerobots {
namespace {

bool seesCup(const Perception& p, int id) {
  return std::any_of(p.cups.begin(), p.cups.end(), [&](const SeenCup& c) { return c.id == id; });
}
bool seesCell(const Perception& p, Cell c) {
  return std::find(p.visibleCells.begin(), p.visibleCells.end(), c) != p.visibleCells.end();
}
const SeenDoor* seenDoor(const Perception& p, int id) {
  for (const auto& d : p.doors)
    if (d.id == id)
      return &d;
  return nullptr;
}

TEST(Perception, AClosedDoorIsSeenButNotWhatIsBehindIt) {
  World world = test::smallWorld();
  ASSERT_TRUE(world.addAgent({1, AgentKind::Robot, {7, 5}, {}}).accepted);
  auto p = perceive(world, 1);
  EXPECT_EQ(p.position, (Cell{7, 5}));
  ASSERT_NE(seenDoor(p, 1011), nullptr);
  EXPECT_FALSE(seenDoor(p, 1011)->open);
  EXPECT_TRUE(seesCell(p, {7, 4}));
  EXPECT_FALSE(seesCell(p, {7, 3}));
  EXPECT_FALSE(seesCup(p, 1001));  // the blue cup in the office, (8,2)

  ASSERT_TRUE(world.apply(1, Action::open(1011)).accepted);
  p = perceive(world, 1);
  EXPECT_TRUE(seenDoor(p, 1011)->open);
  EXPECT_TRUE(seesCell(p, {7, 3}));
  EXPECT_TRUE(seesCup(p, 1001));
  EXPECT_FALSE(seesCell(p, {5, 2}));  // the office's wall hides the kitchen
  EXPECT_FALSE(seesCup(p, 1000));
}

TEST(Perception, ThroughAnOpenDoorOnlyAlongTheLineOfSight) {
  World world = test::smallWorld();
  ASSERT_TRUE(world.addAgent({1, AgentKind::Robot, {2, 6}, {}}).accepted);
  EXPECT_TRUE(seesCup(perceive(world, 1), 1000));  // straight up through door 1010
  ASSERT_TRUE(world.addAgent({2, AgentKind::Robot, {4, 6}, {}}).accepted);
  EXPECT_FALSE(seesCup(perceive(world, 2), 1000));  // the wall beside the door is in the way

  ASSERT_TRUE(world.addAgent({3, AgentKind::Robot, {2, 5}, {}}).accepted);
  ASSERT_TRUE(world.apply(3, Action::close(1010)).accepted);
  EXPECT_FALSE(seesCup(perceive(world, 1), 1000));
  EXPECT_TRUE(seesCell(perceive(world, 1), {2, 4}));
}

TEST(Perception, TenCellsFarAndNoFurther) {
  World world = test::smallWorld();
  ASSERT_TRUE(world.addAgent({1, AgentKind::Robot, {1, 5}, {}}).accepted);
  const auto p = perceive(world, 1);
  EXPECT_TRUE(seesCell(p, {11, 5}));
  EXPECT_FALSE(seesCell(p, {12, 5}));
  for (Cell c : p.visibleCells)
    EXPECT_LE((c.x - 1) * (c.x - 1) + (c.y - 5) * (c.y - 5), 100) << toString(c);
  EXPECT_TRUE(seesCup(p, 1002));  // yellow at (10,6), 9.05 cells away
}

TEST(Perception, OtherAgentsAndOwnLoad) {
  World world = test::smallWorld();
  ASSERT_TRUE(world.addAgent({1, AgentKind::Robot, {9, 6}, {}}).accepted);
  ASSERT_TRUE(world.apply(1, Action::pickUp(1002)).accepted);
  const auto p = perceive(world, 1);
  EXPECT_EQ(p.carrying, 1002);
  EXPECT_FALSE(seesCup(p, 1002));  // carried cups are not on the map
  ASSERT_EQ(p.agents.size(), 1u);
  EXPECT_EQ(p.agents[0].id, 2000);
  EXPECT_EQ(p.agents[0].kind, AgentKind::Human);
  EXPECT_THROW(perceive(world, 5), StateError);
}

TEST(Perception, NotAroundCorners) {
  World world = test::smallWorld();
  // From the corridor's corner (1,5) the kitchen is behind the wall at (1,4) and (0,4).
  EXPECT_FALSE(canSee(world, {1, 5}, {1, 3}));
  // Diagonally through the open kitchen door (2,4) into the kitchen, but not from further aside,
  // where the line meets the wall (3,4).
  EXPECT_TRUE(canSee(world, {3, 5}, {1, 3}));
  EXPECT_FALSE(canSee(world, {4, 5}, {1, 3}));
  EXPECT_TRUE(canSee(world, {2, 6}, {2, 1}));

  GridMap corner(3, 3);
  corner.setWall({1, 0}, true);
  corner.setWall({0, 1}, true);
  const World tiny(corner, {});
  EXPECT_FALSE(canSee(tiny, {0, 0}, {1, 1}));
  EXPECT_FALSE(canSee(tiny, {0, 0}, {2, 2}));
  EXPECT_TRUE(canSee(tiny, {2, 2}, {1, 1}));
}

TEST(Perception, OnTheDepartmentMapWallsHideTheRooms) {
  World world = test::departmentWorld();
  // In the kitchen (1405b) between its cups: all eight in sight.
  ASSERT_TRUE(world.addAgent({1, AgentKind::Robot, {73, 20}, {}}).accepted);
  const auto p = perceive(world, 1);
  EXPECT_EQ(p.cups.size(), 8u);
  for (Cell c : p.visibleCells)
    EXPECT_TRUE(canSee(world, {73, 20}, c));
  EXPECT_LT(p.visibleCells.size(), 317u);  // the full disc of radius 10 has 317 cells
}

}  // namespace
}  // namespace knowteam::servicerobots
