#include <gtest/gtest.h>

#include "knowteam/core/Error.hpp"
#include "knowteam/wumpus/Solvability.hpp"
#include "knowteam/wumpus/WorldGenerator.hpp"

namespace knowteam::wumpus {
namespace {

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
