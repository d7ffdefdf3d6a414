// Cup beaming and task destinations (thesis §12.2): on average every 1.5 s, kitchen 30 %,
// office 50 %, elsewhere 20 %. Counted with a fixed seed; nothing here measures time.
#include <gtest/gtest.h>

#include <map>

#include "TestMaps.hpp"
#include "knowteam/servicerobots/Simulator.hpp"

namespace knowteam::servicerobots {
namespace {

Area areaOf(const GridMap& map, Cell c) {
  const Room* r = map.roomAt(c);
  if (r && r->type == RoomType::Kitchen)
    return Area::Kitchen;
  if (r && r->type == RoomType::Office)
    return Area::Office;
  return Area::Elsewhere;
}

TEST(Beaming, OnAverageEveryOneAndAHalfSecondsToKitchenOfficeAndElsewhere) {
  SimulatorOptions o;
  o.seed = 11;
  Simulator sim(test::departmentWorld(), o);
  constexpr int kTicks = 30 * 60 * 30;  // 30 simulated minutes: 1200 beams expected
  std::map<Area, int> byArea;
  int beams = 0;
  for (int i = 0; i < kTicks; ++i) {
    sim.tick();
    for (const auto& e : sim.takeEvents()) {
      const auto* b = std::get_if<CupBeamed>(&e.body);
      ASSERT_NE(b, nullptr);
      ++beams;
      ++byArea[b->area];
      EXPECT_EQ(areaOf(sim.world().map(), b->to), b->area) << toString(e);
      EXPECT_EQ(sim.world().cupAt(b->to)->id, b->cupId);
    }
  }
  EXPECT_NEAR(beams, 1200, 110);  // Poisson sd ~ 35
  EXPECT_NEAR(byArea[Area::Kitchen] / double(beams), 0.3, 0.04);
  EXPECT_NEAR(byArea[Area::Office] / double(beams), 0.5, 0.04);
  EXPECT_NEAR(byArea[Area::Elsewhere] / double(beams), 0.2, 0.04);
}

TEST(Beaming, OnlyFreeCupsAreBeamed) {
  SimulatorOptions o;
  o.seed = 3;
  o.meanBeamSeconds = 1.0 / 30;  // every tick
  World world = test::smallWorld();
  ASSERT_TRUE(world.addAgent({1, AgentKind::Robot, {9, 6}, {}}).accepted);
  ASSERT_TRUE(world.apply(1, Action::pickUp(1002)).accepted);
  Simulator sim(std::move(world), o);
  for (int i = 0; i < 300; ++i)
    sim.tick();
  int beams = 0;
  for (const auto& e : sim.takeEvents())
    if (const auto* b = std::get_if<CupBeamed>(&e.body)) {
      EXPECT_NE(b->cupId, 1002);
      ++beams;
    }
  EXPECT_EQ(beams, 300);
  EXPECT_EQ(sim.world().cup(1002)->carrier, 1);
}

TEST(Beaming, TaskDestinationsAreDrawnTheSameWay) {
  SimulatorOptions o;
  o.seed = 5;
  o.meanBeamSeconds = 0;
  Simulator sim(test::departmentWorld(), o);
  std::map<Area, int> byArea;
  std::map<CupColour, int> byColour;
  constexpr int kTasks = 3000;
  for (int i = 0; i < kTasks; ++i)
    sim.submit({0, static_cast<std::uint64_t>(i), GiveTask{}});
  sim.tick();
  int given = 0;
  for (const auto& e : sim.takeEvents())
    if (const auto* t = std::get_if<TaskGiven>(&e.body)) {
      ++given;
      ++byArea[t->task.area];
      ++byColour[t->task.colour];
      EXPECT_EQ(areaOf(sim.world().map(), t->task.destination), t->task.area);
      EXPECT_TRUE(sim.world().holdsCup(t->task.destination));
    }
  EXPECT_EQ(given, kTasks);
  EXPECT_EQ(sim.openTasks().size(), std::size_t{kTasks});
  EXPECT_NEAR(byArea[Area::Kitchen] / double(kTasks), 0.3, 0.03);
  EXPECT_NEAR(byArea[Area::Office] / double(kTasks), 0.5, 0.03);
  for (CupColour c : {CupColour::Blue, CupColour::Red, CupColour::Yellow})
    EXPECT_NEAR(byColour[c] / double(kTasks), 1.0 / 3, 0.03) << toString(c);
}

TEST(Beaming, AMapWithoutKitchenSendsTheKitchenShareElsewhere) {
  GridMap map(4, 1);
  World world(map, {{1, ObjectType::CupRed, {0, 0}, true, 1}});
  PlacementDistribution d(world.map());
  Random r(1);
  EXPECT_TRUE(d.cells(Area::Kitchen).empty());
  for (int i = 0; i < 50; ++i) {
    const auto p = d.draw(world, r);
    ASSERT_TRUE(p);
    EXPECT_EQ(p->area, Area::Elsewhere);
    EXPECT_NE(p->cell, (Cell{0, 0}));  // the cup is there
  }
}

}  // namespace
}  // namespace knowteam::servicerobots
