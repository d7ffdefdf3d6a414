#include <gtest/gtest.h>

#include "knowteam/core/Error.hpp"
#include "knowteam/wumpus/Solvability.hpp"
#include "knowteam/wumpus/WorldGenerator.hpp"

namespace knowteam::wumpus {
namespace {

constexpr const char* kPinnedWorld =
    "trap (0,3) trap (4,3) wumpus (0,2) wumpus (2,0) wumpus (3,4) gold (2,1) "
    "ladder 1 (4,0) DOWN ladder 2 (0,1) UP";

TEST(WorldGenerator, KeepsTheConstraintsOnManySeeds) {
  for (int size : {4, 5, 6, 8}) {
    for (std::uint64_t seed = 0; seed < 400; ++seed) {
      GeneratorOptions o;
      o.size = size;
      o.traps = 1 + static_cast<int>(seed % 5);
      o.wumpi = 2 + static_cast<int>(seed % 6);
      o.agents = 1 + static_cast<int>(seed % 5);
      if (o.traps + o.wumpi + 1 + o.agents > size * size)
        continue;
      World w = generateWorld(o, seed);
      ASSERT_TRUE(violations(w).empty()) << violations(w).front();
      EXPECT_EQ(w.size, size);
      EXPECT_EQ(static_cast<int>(w.traps.size()), o.traps);
      EXPECT_EQ(static_cast<int>(w.wumpi.size()), o.wumpi);
      ASSERT_EQ(static_cast<int>(w.spawns.size()), o.agents);
      EXPECT_FALSE(w.traps.count(w.gold));
      for (const auto& s : w.spawns) {
        EXPECT_NE(s.cell, w.gold);  // the experiment's spawning rule (thesis §12.1)
        EXPECT_FALSE(w.traps.count(s.cell));
        EXPECT_FALSE(w.wumpi.count(s.cell));
      }
    }
  }
}

TEST(WorldGenerator, SameSeedSameWorld) {
  GeneratorOptions o{6, 3, 4, 5, true};
  EXPECT_EQ(generateWorld(o, 42), generateWorld(o, 42));
  EXPECT_NE(generateWorld(o, 42), generateWorld(o, 43));
  // The draws are fixed by the standard's mt19937_64, so this world is the same everywhere.
  World w = generateWorld({4, 1, 1, 1, true}, 1);
  EXPECT_EQ(w, generateWorld({4, 1, 1, 1, true}, 1));
}

// The draws of the thesis's placement are pinned: the recorded experiment (docs/RESULTS.md) replays
// only as long as they stay the same.
TEST(WorldGenerator, ThesisPlacementDrawsArePinned) {
  const World w = generateWorld({5, 2, 3, 2, true}, 7);
  std::string text;
  for (Cell t : w.traps)
    text += "trap " + toString(t) + " ";
  for (Cell c : w.wumpi)
    text += "wumpus " + toString(c) + " ";
  text += "gold " + toString(w.gold);
  for (const auto& s : w.spawns)
    text +=
        " ladder " + std::to_string(s.agentId) + " " + toString(s.cell) + " " + toString(s.heading);
  EXPECT_EQ(text, kPinnedWorld);
}

// breezeAt/stenchAt have a test of their own (World.BreezeNextToATrapStenchNextToAWumpus).
bool quietCave(const World& w, Cell c) {
  return !breezeAt(w, c) && !stenchAt(w, c);
}

TEST(WorldGenerator, OriginalPlacementPutsLaddersWhereNothingIsPerceived) {
  int worlds = 0;
  for (int size : {4, 5, 6}) {
    for (std::uint64_t seed = 0; seed < 300; ++seed) {
      GeneratorOptions o;
      o.size = size;
      o.placement = Placement::OriginalSimulator;
      o.traps = 1 + static_cast<int>(seed % 4);  // the experiment's ranges on 5x5
      o.wumpi = 2 + static_cast<int>((seed / 4) % 4);
      o.agents = 1 + static_cast<int>((seed / 16) % 5);
      World w;
      try {
        w = generateWorld(o, seed);
      } catch (const InputError& e) {  // only when no draw leaves room for every ladder
        EXPECT_NE(std::string(e.what()).find("without breeze and stench"), std::string::npos);
        EXPECT_EQ(size, 4) << e.what();
        continue;
      }
      ++worlds;
      ASSERT_TRUE(violations(w).empty()) << violations(w).front();
      EXPECT_EQ(static_cast<int>(w.traps.size()), o.traps);
      EXPECT_EQ(static_cast<int>(w.wumpi.size()), o.wumpi);
      ASSERT_EQ(static_cast<int>(w.spawns.size()), o.agents);
      EXPECT_FALSE(w.traps.count(w.gold));
      EXPECT_FALSE(w.wumpi.count(w.gold));
      for (const auto& s : w.spawns) {
        EXPECT_NE(s.cell, w.gold);
        // No perception at the ladder: the first step is safe, never a guess.
        EXPECT_TRUE(quietCave(w, s.cell)) << "ladder " << toString(s.cell) << " seed " << seed;
      }
    }
  }
  EXPECT_GT(worlds, 800);
}

TEST(WorldGenerator, OriginalPlacementSaysWhenNoCaveIsQuiet) {
  // Two traps in a 2x2 world leave no cave without a breeze for the ladder, in any draw.
  GeneratorOptions o{2, 2, 0, 1, true, Placement::OriginalSimulator};
  try {
    generateWorld(o, 1);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("caves without breeze and stench"), std::string::npos)
        << e.what();
  }
  o.placement = Placement::Thesis;  // the thesis's placement has room for it
  EXPECT_EQ(generateWorld(o, 1).spawns.size(), 1u);
}

TEST(WorldGenerator, PlacementNames) {
  for (Placement p : {Placement::Thesis, Placement::OriginalSimulator})
    EXPECT_EQ(placementFromString(toString(p)), p);
  EXPECT_EQ(placementFromString("Original"), std::nullopt);
  EXPECT_EQ(placementFromString(""), std::nullopt);
}

TEST(WorldGenerator, RefusesWhatDoesNotFit) {
  EXPECT_THROW(generateWorld({3, 5, 3, 2, true}, 1), InputError);
  EXPECT_THROW(generateWorld({1, 0, 0, 1, true}, 1), InputError);
  EXPECT_THROW(generateWorld({5, -1, 0, 1, true}, 1), InputError);
}

World empty4() {
  World w;
  w.size = 4;
  w.gold = {3, 3};
  w.spawns = {{1, {0, 0}, Heading::Right}};
  return w;
}

TEST(World, BreezeNextToATrapStenchNextToAWumpus) {
  World w = empty4();
  w.traps = {{1, 1}};
  w.wumpi = {{3, 0}};
  EXPECT_TRUE(breezeAt(w, {1, 0}));
  EXPECT_TRUE(breezeAt(w, {0, 1}));
  EXPECT_FALSE(breezeAt(w, {1, 1}));  // the trap's own cave
  EXPECT_FALSE(breezeAt(w, {2, 2}));  // diagonal
  EXPECT_TRUE(stenchAt(w, {2, 0}));
  EXPECT_TRUE(stenchAt(w, {3, 1}));
  EXPECT_FALSE(stenchAt(w, {1, 0}));
  EXPECT_FALSE(breezeAt(w, {0, 3}) || stenchAt(w, {0, 3}));
}

TEST(Solvability, ClassifiesSpawnsAndWorlds) {
  World w = empty4();
  EXPECT_EQ(classifySpawn(w, w.spawns[0]), SpawnKind::Solvable);
  EXPECT_EQ(classify(w).world, WorldKind::CompletelySolvable);

  // A trap next to the ladder: every first step is a guess.
  w.traps = {{1, 0}};
  EXPECT_EQ(classifySpawn(w, w.spawns[0]), SpawnKind::Brave);
  EXPECT_EQ(classify(w).world, WorldKind::CompletelySolvableBrave);

  // Traps wall the gold in.
  w.traps = {{2, 3}, {3, 2}};
  EXPECT_EQ(classifySpawn(w, w.spawns[0]), SpawnKind::Unsolvable);
  EXPECT_EQ(classify(w).world, WorldKind::Unsolvable);

  // A second agent inside the wall: partially solvable.
  w.spawns.push_back({2, {3, 3}, Heading::Up});
  w.gold = {3, 3};
  w.spawns[1].cell = {2, 2};
  w.traps = {{1, 3}, {0, 2}, {1, 1}, {2, 0}, {3, 1}};  // corner (3,3) region reachable from (2,2)
  auto c = classify(w);
  EXPECT_EQ(c.spawns[0], SpawnKind::Unsolvable);
  EXPECT_NE(c.spawns[1], SpawnKind::Unsolvable);
  EXPECT_TRUE(c.world == WorldKind::PartiallySolvable ||
              c.world == WorldKind::PartiallySolvableBrave);
}

}  // namespace
}  // namespace knowteam::wumpus
