// The ASP agent: the knowledge base decides (thesis §12.1).
#include <gtest/gtest.h>

#include <deque>
#include <map>
#include <set>

#include "knowteam/core/Error.hpp"
#include "knowteam/wumpus/Game.hpp"
#include "knowteam/wumpus/WorldGenerator.hpp"

namespace knowteam::wumpus {
namespace {

TEST(AspAgent, SolvesAWorldWithoutDangers) {
  World w;
  w.size = 4;
  w.gold = {3, 2};
  w.spawns = {{1, {0, 0}, Heading::Up}};
  auto r = playGame(w, {});
  ASSERT_EQ(r.agents.size(), 1u);
  EXPECT_TRUE(r.agents[0].leftWithGold);
  EXPECT_LT(r.agents[0].actions, 40);
}

TEST(AspAgent, ShootsAKnownWumpusInItsWay) {
  // A corridor: traps fence x=1 except at the top; a wumpus at (0,2) blocks the way to the gold.
  World w;
  w.size = 4;
  w.traps = {{1, 0}, {1, 1}, {1, 2}};
  w.wumpi = {{0, 2}};
  w.gold = {0, 3};
  w.spawns = {{1, {0, 0}, Heading::Up}};
  auto r = playGame(w, {});
  EXPECT_TRUE(r.agents[0].leftWithGold);
  bool shot = false;
  for (const auto& t : r.history)
    shot = shot || (t.action == Action::Shoot && !t.killed.empty());
  EXPECT_TRUE(shot);
}

TEST(AspAgent, NeverMovesIntoACaveItKnowsToBeUnsafe) {
  AgentPool pool;
  for (std::uint64_t seed = 0; seed < 4; ++seed) {
    World w = generateWorld({5, 2, 2, 2, true}, 100 + seed);
    Simulator sim(w);
    auto agents = pool.agents(5, w.spawns.size());
    for (std::size_t i = 0; i < agents.size(); ++i) {
      auto s = sim.spawn(w.spawns[i].agentId);
      agents[i]->begin(*s, sim.perceive(s->id));
    }
    sim.start();
    std::map<int, std::string> modes;  // the mode of each agent's current plan
    while (auto who = sim.whoseTurn()) {
      AspAgent& a = *agents[static_cast<std::size_t>(*who - 1)];
      const Action act = a.decide();
      const auto& d = a.lastDecision();
      if (d.solved)
        modes[*who] = d.mode;
      const std::string lastMode = modes[*who];
      if (act == Action::Move) {
        const Cell ahead = step(a.state().cell, a.state().heading);
        EXPECT_FALSE(d.knownWumpi.count(ahead) || d.knownTraps.count(ahead)) << "seed " << seed;
        // Into an unsafe cave only as a brave move, which the agent takes only when no safe
        // cave is left to explore (its goals are ranked: explore before shoot before brave).
        if (!d.safe.count(ahead)) {
          EXPECT_EQ(lastMode, "brave") << "seed " << seed;
        }
      }
      a.observe(sim.act(*who, sim.turn(), act));
    }
  }
}

// Plays a one-agent world with the agent driven here, so its decisions can be looked at.
struct OneAgentRun {
  std::vector<Decision> decisions;  // before each action
  std::vector<AgentState> before;   // the agent's state before each action
  std::vector<Action> actions;
};
OneAgentRun playOne(const World& w) {
  Simulator sim(w);
  AspAgent agent(w.size);
  auto s = sim.spawn(w.spawns[0].agentId);
  agent.begin(*s, sim.perceive(s->id));
  sim.start();
  OneAgentRun run;
  while (auto who = sim.whoseTurn()) {
    run.before.push_back(agent.state());
    const Action act = agent.decide();
    run.decisions.push_back(agent.lastDecision());
    run.actions.push_back(act);
    agent.observe(sim.act(*who, sim.turn(), act));
  }
  return run;
}

TEST(AspAgent, TurnsCountAsActionsSoItExploresStraightAheadFirst) {
  // Four unexplored safe caves one step away: the one ahead costs one action, the others two or
  // three (a turn is an action, thesis Table 11.1).
  World w;
  w.size = 4;
  w.gold = {3, 3};
  w.spawns = {{1, {1, 1}, Heading::Right}};
  const auto run = playOne(w);
  ASSERT_FALSE(run.actions.empty());
  EXPECT_EQ(run.actions[0], Action::Move);
  EXPECT_EQ(run.decisions[0].mode, "explore");
}

TEST(AspAgent, TakesTheCheapestKnownSafeWayHomeWithTheGold) {
  // Two traps in the middle column; the agent finds the gold and walks home over the caves it knows
  // to be safe with the fewest actions, turns included.
  for (const Heading spawnHeading : kHeadings) {
    World w;
    w.size = 5;
    w.traps = {{2, 0}, {2, 2}};
    w.gold = {4, 3};
    w.spawns = {{1, {0, 0}, spawnHeading}};
    const auto run = playOne(w);
    std::size_t grab = run.actions.size();
    for (std::size_t i = 0; i < run.actions.size(); ++i) {
      if (run.actions[i] == Action::Grab)
        grab = i;
    }
    ASSERT_LT(grab + 1, run.actions.size()) << toString(spawnHeading);
    EXPECT_EQ(run.actions.back(), Action::Climb);
    // The first decision with the gold saw every cave the agent knew to be safe.
    const auto& home = run.decisions[grab + 1];
    ASSERT_TRUE(home.solved);
    EXPECT_EQ(home.mode, "home");
    const AgentState& at = run.before[grab + 1];
    const int fewest = fewestActions(at.cell, at.heading, {0, 0}, home.safe);
    ASSERT_GT(fewest, 0);
    EXPECT_EQ(int(run.actions.size() - (grab + 1)), fewest + 1)
        << toString(spawnHeading);  // + climb
  }
}

TEST(AspAgent, ShootsOnlyWhenTheArrowCanMakeACaveSafeOrLowerTheLeastRisk) {
  // (0,1) smells the wumpus in (0,2) and feels a breeze, (1,0) feels a breeze: the wumpus is
  // known, but (0,2) may hold a trap as well, so killing it makes nothing safe, and (2,0) and
  // (1,1) are less risky brave moves (a trap at most) than (0,2) would be after the shot. The
  // agent keeps its arrow.
  World w;
  w.size = 4;
  w.traps = {{1, 1}};
  w.wumpi = {{0, 2}};
  w.gold = {3, 3};
  w.spawns = {{1, {0, 0}, Heading::Up}};
  auto run = playOne(w);
  bool brave = false;
  for (std::size_t i = 0; i < run.actions.size() && !brave; ++i) {
    EXPECT_NE(run.actions[i], Action::Shoot) << i;
    brave = run.decisions[i].mode == "brave";
  }
  EXPECT_TRUE(brave);
  // Stench only: the caves next to the ladder have no trap, so a shot that kills no wumpus there
  // proves it safe, and the agent shoots (straight ahead: no turn needed).
  w.traps = {};
  w.wumpi = {{1, 0}};
  w.spawns = {{1, {0, 0}, Heading::Right}};
  run = playOne(w);
  EXPECT_EQ(run.decisions[0].mode, "shoot");
  EXPECT_EQ(run.actions[0], Action::Shoot);
}

TEST(AspAgent, BraveMoveIntoTheCaveLeastLikelyToHoldATrap) {
  // (1,0) and (0,1) are safe and breezy; the suspects are (2,0) and (1,1) for the one breeze,
  // (0,2) and (1,1) for the other. One trap in (1,1) would explain both, so it is the likeliest
  // trap (share 30 + 30 against 30); the brave move goes elsewhere.
  World w;
  w.size = 4;
  w.traps = {{2, 0}, {0, 2}};
  w.gold = {3, 3};
  w.spawns = {{1, {0, 0}, Heading::Right}};
  const auto run = playOne(w);
  bool brave = false;
  for (std::size_t i = 0; i < run.actions.size() && !brave; ++i) {
    const Cell ahead = step(run.before[i].cell, run.before[i].heading);
    if (run.actions[i] != Action::Move || run.decisions[i].safe.count(ahead))
      continue;
    brave = true;
    EXPECT_NE(ahead, (Cell{1, 1}));
  }
  EXPECT_TRUE(brave);
}

TEST(AspAgent, SameWorldSameRun) {
  World w = generateWorld({5, 2, 3, 3, true}, 7);
  GameOptions o;
  o.sharing = true;
  auto a = playGame(w, o);
  AgentPool pool;  // reused agents must not remember the last game
  playGame(generateWorld({5, 3, 2, 3, true}, 8), o, &pool);
  auto b = playGame(w, o, &pool);
  ASSERT_EQ(a.history.size(), b.history.size());
  for (std::size_t i = 0; i < a.history.size(); ++i) {
    EXPECT_EQ(a.history[i].action, b.history[i].action) << i;
    EXPECT_EQ(a.history[i].agent.cell, b.history[i].agent.cell) << i;
  }
}

TEST(AspAgent, SharingHelpsMoreAgentsLeaveWithGold) {
  AgentPool pool;
  int with = 0, without = 0;
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    World w = generateWorld({5, 3, 3, 3, true}, 2000 + seed);
    GameOptions o;
    o.sharing = false;
    without += playGame(w, o, &pool).leftWithGold();
    o.sharing = true;
    with += playGame(w, o, &pool).leftWithGold();
  }
  EXPECT_GT(with, without);
}

}  // namespace
}  // namespace knowteam::wumpus

namespace knowteam::wumpus {
namespace {

TEST(Observation, TravelsAsAnInformAndRefusesBadFacts) {
  std::vector<Observation> news{{Observation::Kind::Perceived, {1, 2}, true, false, true, 7},
                                {Observation::Kind::ArrowPassed, {3, 2}, false, false, false, 0},
                                {Observation::Kind::Died, {0, 4}, false, false, false, 0}};
  auto act = dialogue::decode(dialogue::encode(makeInform(AgentId(1), {AgentId(2)}, news, 1, 0)));
  auto back = observationsOf(act);
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[0], news[0]);
  EXPECT_EQ(back[1].cell, (Cell{3, 2}));
  EXPECT_EQ(back[2].kind, Observation::Kind::Died);
  EXPECT_THROW(parseFacts("perceived(1,2)."), InputError);
  EXPECT_THROW(parseFacts("died(1,2)"), InputError);
  EXPECT_THROW(parseFacts("died(a,2)."), InputError);
  try {
    parseFacts("died(1,1).\nwumpus(3,3).\n");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("<inform>:2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace knowteam::wumpus
