// Each action's effects (thesis Tables 11.1, 11.3) and each perception (Table 11.2).
#include <gtest/gtest.h>

#include "knowteam/core/Error.hpp"
#include "knowteam/wumpus/Simulator.hpp"

namespace knowteam::wumpus {
namespace {

// 4x4: a trap at (3,0), wumpi at (0,2) and (0,3), gold at (1,1); agent 1 at (0,0) facing right,
// agent 2 at (1,0) facing up.
World twoAgents() {
  World w;
  w.size = 4;
  w.traps = {{3, 0}};
  w.wumpi = {{0, 2}, {0, 3}};
  w.gold = {1, 1};
  w.spawns = {{1, {0, 0}, Heading::Right}, {2, {1, 0}, Heading::Up}};
  return w;
}

Simulator started(const World& w) {
  Simulator sim(w);
  for (const auto& s : w.spawns)
    EXPECT_TRUE(sim.spawn(s.agentId));
  sim.start();
  return sim;
}

TEST(Simulator, TurnsChangeTheHeadingOnly) {
  auto sim = started(twoAgents());
  auto out = sim.act(1, 1, Action::TurnLeft);
  ASSERT_TRUE(out.accepted) << out.error;
  EXPECT_EQ(out.agent.heading, Heading::Up);
  EXPECT_EQ(out.agent.cell, (Cell{0, 0}));
  out = sim.act(2, 2, Action::TurnRight);
  EXPECT_EQ(out.agent.heading, Heading::Right);
  out = sim.act(1, 3, Action::TurnRight);
  EXPECT_EQ(out.agent.heading, Heading::Right);
  EXPECT_EQ(out.agent.actions, 2);
}

TEST(Simulator, MoveEntersTheCaveAheadAndSeveralAgentsShareOne) {
  auto sim = started(twoAgents());
  auto out = sim.act(1, 1, Action::Move);  // (0,0) -> (1,0), where agent 2 stands
  ASSERT_TRUE(out.accepted);
  EXPECT_EQ(out.agent.cell, (Cell{1, 0}));
  EXPECT_TRUE(out.agent.alive);
  EXPECT_FALSE(out.perceptions.bump);
  EXPECT_EQ(sim.agent(2)->cell, (Cell{1, 0}));
}

TEST(Simulator, MoveIntoAWallBumps) {
  World w = twoAgents();
  w.spawns = {{1, {0, 0}, Heading::Left}};
  auto sim = started(w);
  auto out = sim.act(1, 1, Action::Move);
  EXPECT_TRUE(out.perceptions.bump);
  EXPECT_EQ(out.agent.cell, (Cell{0, 0}));
  out = sim.act(1, 2, Action::TurnRight);  // bump is felt only right after the move
  EXPECT_FALSE(out.perceptions.bump);
}

TEST(Simulator, BreezeNextToATrapAndDeathInIt) {
  World w = twoAgents();
  w.spawns = {{1, {2, 0}, Heading::Right}};
  Simulator sim(w);
  sim.spawn(1);
  EXPECT_TRUE(sim.perceive(1).breeze);
  EXPECT_FALSE(sim.perceive(1).stench);
  sim.start();
  auto out = sim.act(1, 1, Action::Move);
  EXPECT_FALSE(out.agent.alive);
  EXPECT_TRUE(sim.finished());
  EXPECT_FALSE(sim.whoseTurn());
}

TEST(Simulator, StenchNextToAWumpusAndDeathByIt) {
  World w = twoAgents();
  w.spawns = {{1, {0, 1}, Heading::Up}};
  Simulator sim(w);
  sim.spawn(1);
  EXPECT_TRUE(sim.perceive(1).stench);
  sim.start();
  auto out = sim.act(1, 1, Action::Move);
  EXPECT_FALSE(out.agent.alive);
}

TEST(Simulator, GlitterGrabAndClimbOnlyTheOwnLadder) {
  auto sim = started(twoAgents());
  sim.act(1, 1, Action::TurnLeft);
  auto out = sim.act(2, 2, Action::Move);  // (1,0) -> (1,1): the gold
  EXPECT_TRUE(out.perceptions.glitter);
  out = sim.act(1, 3, Action::Grab);  // agent 1 is not at the gold: nothing happens
  EXPECT_FALSE(out.agent.hasGold);
  out = sim.act(2, 4, Action::Grab);
  EXPECT_TRUE(out.agent.hasGold);
  out = sim.act(1, 5, Action::Climb);  // on its ladder, without gold: leaves empty-handed
  EXPECT_TRUE(out.agent.exited);
  EXPECT_FALSE(out.agent.leftWithGold());
  out = sim.act(2, 6, Action::Climb);  // not on a ladder: nothing
  EXPECT_FALSE(out.agent.exited);
  sim.act(2, 7, Action::TurnLeft);
  sim.act(2, 8, Action::TurnLeft);
  sim.act(2, 9, Action::Move);  // back to (1,0)
  out = sim.act(2, 10, Action::Climb);
  EXPECT_TRUE(out.agent.leftWithGold());
  EXPECT_TRUE(sim.finished());
}

TEST(Simulator, TheGoldIsAnInfinitePile) {
  World w = twoAgents();
  w.spawns = {{1, {1, 1}, Heading::Up}, {2, {2, 1}, Heading::Left}};
  w.gold = {1, 1};
  auto sim = started(w);
  EXPECT_TRUE(sim.act(1, 1, Action::Grab).agent.hasGold);
  sim.act(2, 2, Action::Move);
  EXPECT_TRUE(sim.act(1, 3, Action::TurnLeft).accepted);
  EXPECT_TRUE(sim.act(2, 4, Action::Grab).agent.hasGold);
}

TEST(Simulator, AnArrowKillsEveryWumpusInItsLineAndNoAgent) {
  World w = twoAgents();
  w.spawns = {{1, {0, 0}, Heading::Up}, {2, {0, 1}, Heading::Right}};
  auto sim = started(w);
  EXPECT_TRUE(sim.perceive(2).stench);
  auto out = sim.act(1, 1, Action::Shoot);  // through agent 2 at (0,1), then both wumpi
  EXPECT_TRUE(out.perceptions.scream);
  EXPECT_EQ(out.killed, (std::vector<Cell>{{0, 2}, {0, 3}}));
  EXPECT_FALSE(out.agent.hasArrow);
  EXPECT_TRUE(sim.agent(2)->alive);
  EXPECT_TRUE(sim.livingWumpi().empty());
  EXPECT_FALSE(sim.perceive(2).stench);  // dead wumpi do not smell
  sim.act(2, 2, Action::TurnLeft);
  out = sim.act(1, 3, Action::Shoot);  // no arrow left: no effect, no scream
  EXPECT_FALSE(out.perceptions.scream);
  EXPECT_TRUE(out.accepted);
}

TEST(Simulator, ActionsOutOfTurnAreIgnoredWithAReason) {
  Simulator sim(twoAgents());
  EXPECT_FALSE(sim.act(1, 1, Action::Move).accepted);  // before the start
  sim.spawn(1);
  sim.spawn(2);
  std::string error;
  EXPECT_FALSE(sim.spawn(2, &error));
  EXPECT_NE(error.find("already spawned"), std::string::npos);
  EXPECT_FALSE(sim.spawn(7, &error));
  EXPECT_NE(error.find("no ladder"), std::string::npos);
  sim.start();
  auto out = sim.act(2, 1, Action::Move);
  EXPECT_FALSE(out.accepted);
  EXPECT_NE(out.error.find("not the turn of agent 2 but of agent 1"), std::string::npos);
  out = sim.act(1, 5, Action::Move);
  EXPECT_FALSE(out.accepted);
  EXPECT_NE(out.error.find("sent turn 5 but the turn is 1"), std::string::npos);
  EXPECT_TRUE(sim.history().empty());
  EXPECT_EQ(sim.agent(1)->cell, (Cell{0, 0}));
  EXPECT_EQ(sim.refusedActions(), 3u);
  EXPECT_TRUE(sim.act(1, 1, Action::Move).accepted);
}

TEST(Simulator, DeadAndDepartedAgentsLoseTheirTurns) {
  World w = twoAgents();
  w.spawns = {{1, {2, 0}, Heading::Right}, {2, {1, 0}, Heading::Up}, {3, {2, 2}, Heading::Up}};
  auto sim = started(w);
  sim.act(1, 1, Action::Move);  // into the trap
  EXPECT_EQ(*sim.whoseTurn(), 2);
  sim.act(2, 2, Action::Climb);
  EXPECT_EQ(*sim.whoseTurn(), 3);
  sim.act(3, 3, Action::TurnLeft);
  EXPECT_EQ(*sim.whoseTurn(), 3);
}

TEST(Simulator, AgentsRunOutOfActions) {
  World w = twoAgents();
  w.spawns = {{1, {0, 0}, Heading::Up}};
  Simulator sim(w, 3);
  sim.spawn(1);
  sim.start();
  for (std::uint64_t t = 1; t <= 3; ++t)
    EXPECT_TRUE(sim.act(1, t, Action::TurnLeft).accepted);
  EXPECT_TRUE(sim.agent(1)->exhausted);
  EXPECT_TRUE(sim.finished());
}

TEST(Simulator, RefusesWorldsThatBreakTheConstraints) {
  World w = twoAgents();
  w.gold = {3, 0};  // on the trap
  EXPECT_THROW(Simulator{w}, InputError);
}

}  // namespace
}  // namespace knowteam::wumpus
