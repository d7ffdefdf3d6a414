// The step loop: commands at the next tick in arrival order, spawning, tasks and their
// completion, teaching, the 30 Hz loop on a SimulatedClock, and same seed -> same events.
#include <gtest/gtest.h>

#include <deque>
#include <map>

#include "TestMaps.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/core/SimulatedClock.hpp"
#include "knowteam/servicerobots/SimulationLoop.hpp"
#include "knowteam/servicerobots/Simulator.hpp"

namespace knowteam::servicerobots {
namespace {

using namespace std::chrono_literals;

SimulatorOptions quiet(std::uint64_t seed = 1) {
  SimulatorOptions o;
  o.seed = seed;
  o.meanBeamSeconds = 0;
  return o;
}

std::vector<std::string> lines(const std::vector<Event>& events) {
  std::vector<std::string> out;
  for (const auto& e : events)
    out.push_back(toString(e));
  return out;
}

// Shortest path of moves over cells nothing blocks (breadth first; the test's own little planner).
std::vector<Direction> pathTo(const World& world, Cell from, Cell to) {
  std::map<Cell, std::pair<Cell, Direction>> parent;
  std::deque<Cell> open{from};
  parent[from] = {from, Direction::Up};
  while (!open.empty()) {
    const Cell c = open.front();
    open.pop_front();
    if (c == to)
      break;
    for (Direction d : {Direction::Up, Direction::Down, Direction::Left, Direction::Right}) {
      const Cell n = neighbour(c, d);
      if (world.blocked(n) || parent.count(n))
        continue;
      parent[n] = {c, d};
      open.push_back(n);
    }
  }
  std::vector<Direction> path;
  if (!parent.count(to))
    return path;
  for (Cell c = to; c != from; c = parent[c].first)
    path.insert(path.begin(), parent[c].second);
  return path;
}

TEST(Simulator, CommandsRunAtTheNextTickInArrivalOrder) {
  Simulator sim(test::smallWorld(), quiet());
  sim.submit({1, 1, SpawnRobot{Cell{3, 5}}});
  sim.submit({1, 2, Action::move(Direction::Right)});
  sim.submit({1, 3, Action::move(Direction::Up)});  // a wall
  EXPECT_TRUE(sim.world().agents().size() == 1u);   // nothing before the tick
  sim.tick();
  const auto events = lines(sim.takeEvents());
  const std::vector<std::string> expected{
      "t=0 agent 1 command 1 'spawn' done",
      "t=0 spawn robot 1 at (3,5)",
      "t=0 agent 1 command 2 'move right' done",
      "t=0 agent 1 command 3 'move up' refused: a wall is at (4,4)",
  };
  EXPECT_EQ(events, expected);
  EXPECT_EQ(sim.world().agent(1)->cell, (Cell{4, 5}));
  EXPECT_EQ(sim.ticks(), 1u);
  EXPECT_TRUE(sim.takeEvents().empty());
}

TEST(Simulator, SpawnOnAFreeCellOrWhereAskedIfPossible) {
  Simulator sim(test::smallWorld(), quiet(4));
  sim.submit({1, 1, SpawnRobot{}});
  sim.submit({2, 1, SpawnRobot{Cell{0, 0}}});
  sim.submit({1, 2, SpawnRobot{}});
  sim.tick();
  const auto events = lines(sim.takeEvents());
  ASSERT_EQ(events.size(), 4u);
  EXPECT_EQ(events[0], "t=0 agent 1 command 1 'spawn' done");
  EXPECT_EQ(events[2],
            "t=0 agent 2 command 1 'spawn' refused: robot 2 cannot start at (0,0): a wall or "
            "closed door");
  EXPECT_EQ(events[3], "t=0 agent 1 command 2 'spawn' refused: agent id 1 is taken");
  const Cell at = sim.world().agent(1)->cell;
  EXPECT_TRUE(sim.world().holdsCup(at));
}

TEST(Simulator, TimeIsTicksAtThirtyHertz) {
  Simulator sim(test::smallWorld(), quiet());
  for (int i = 0; i < 45; ++i)
    sim.tick();
  EXPECT_EQ(sim.elapsed(), 1500ms);
}

TEST(Simulator, ARobotCompletesATransportTask) {
  SimulatorOptions o = quiet(9);
  o.openTasks = 1;
  Simulator sim(test::smallWorld(), o);
  sim.submit({1, 1, SpawnRobot{Cell{6, 6}}});
  sim.tick();
  sim.takeEvents();
  ASSERT_EQ(sim.openTasks().size(), 1u);
  const TransportTask task = sim.openTasks()[0];
  const Cup* cup = nullptr;
  for (const auto& c : sim.world().cups())
    if (c.colour == task.colour)
      cup = &c;
  ASSERT_NE(cup, nullptr);
  const int cupId = cup->id;
  std::uint64_t id = 2;
  auto walk = [&](Cell to) {
    const auto path = pathTo(sim.world(), sim.world().agent(1)->cell, to);
    for (Direction d : path) {
      sim.submit({1, id++, Action::move(d)});
      sim.tick();
    }
  };
  // The office door is closed: open it on the way, the cup or the destination may be in there.
  walk({7, 5});
  sim.submit({1, id++, Action::open(1011)});
  sim.tick();
  walk(*cup->cell);
  sim.submit({1, id++, Action::pickUp(cupId)});
  sim.tick();
  ASSERT_EQ(sim.world().agent(1)->carrying, cupId);
  walk(task.destination);
  sim.submit({1, id++, Action::putDown(task.destination)});
  sim.tick();
  bool completed = false;
  for (const auto& e : sim.takeEvents())
    if (const auto* c = std::get_if<TaskCompleted>(&e.body)) {
      EXPECT_EQ(c->taskId, task.id);
      EXPECT_EQ(c->agentId, 1);
      EXPECT_EQ(c->cupId, cupId);
      EXPECT_EQ(c->ticks, sim.ticks() - 1 - task.givenAtTick);
      completed = true;
    }
  EXPECT_TRUE(completed);
  ASSERT_EQ(sim.openTasks().size(), 1u);  // the humans asked for the next one
  EXPECT_EQ(sim.openTasks()[0].id, task.id + 1);
}

TEST(Simulator, HumansGiveTasksAndTeach) {
  Simulator sim(test::smallWorld(), quiet());
  sim.submit({2000, 1, GiveTask{}});
  sim.submit({2000, 2, Teach{"cupLikelyIn(office)."}});
  sim.tick();
  int tasks = 0, taught = 0;
  for (const auto& e : sim.takeEvents()) {
    if (const auto* t = std::get_if<TaskGiven>(&e.body)) {
      EXPECT_EQ(t->task.humanId, 2000);
      ++tasks;
    }
    if (const auto* t = std::get_if<Taught>(&e.body)) {
      EXPECT_EQ(t->humanId, 2000);
      EXPECT_EQ(t->asp, "cupLikelyIn(office).");
      ++taught;
    }
  }
  EXPECT_EQ(tasks, 1);
  EXPECT_EQ(taught, 1);
}

TEST(Simulator, BadOptionsAreRefused) {
  SimulatorOptions o;
  o.ticksPerSecond = 0;
  EXPECT_THROW(Simulator(test::smallWorld(), o), InputError);
}

TEST(SimulationLoop, ThirtyStepsPerSimulatedSecond) {
  SimulatedClock clock;
  Simulator sim(test::smallWorld(), quiet());
  SimulationLoop loop(clock, sim.tickPeriod(), [&] { sim.tick(); });
  loop.start();
  clock.advance(1s);
  EXPECT_EQ(sim.ticks(), 30u);
  clock.advance(10s);
  EXPECT_EQ(loop.steps(), 330u);
  loop.stop();
  EXPECT_FALSE(loop.running());
  clock.advance(1s);
  EXPECT_EQ(sim.ticks(), 330u);
  loop.start();
  clock.advance(1s);
  EXPECT_EQ(sim.ticks(), 360u);
}

// Three robots wandering (their moves from their own seeded draws) with beaming and tasks.
std::vector<std::string> run(std::uint64_t seed) {
  SimulatorOptions o;
  o.seed = seed;
  o.openTasks = 3;
  Simulator sim(test::departmentWorld(), o);
  for (int r = 1; r <= 3; ++r)
    sim.submit({r, 0, SpawnRobot{}});
  Random moves(seed * 31 + 7);
  std::vector<std::string> out;
  for (std::uint64_t t = 1; t <= 3000; ++t) {
    for (int r = 1; r <= 3; ++r) {
      const auto d = static_cast<Direction>(moves.below(4));
      sim.submit({r, t, Action::move(d)});
    }
    sim.tick();
    for (const auto& e : sim.takeEvents())
      out.push_back(toString(e));
  }
  return out;
}

TEST(Simulator, SameSeedSameEvents) {
  const auto a = run(7);
  EXPECT_EQ(a, run(7));
  EXPECT_NE(a, run(8));
  EXPECT_GT(a.size(), 9000u);
}

}  // namespace
}  // namespace knowteam::servicerobots
