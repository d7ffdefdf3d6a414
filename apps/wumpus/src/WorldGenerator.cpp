#include "knowteam/wumpus/WorldGenerator.hpp"

#include <random>
#include <vector>

#include "knowteam/core/Error.hpp"

namespace knowteam::wumpus {

namespace {

// Uniform in [0, n) without modulo bias, from the standard-fixed mt19937_64 sequence.
std::size_t draw(std::mt19937_64& rng, std::size_t n) {
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  std::uint64_t v = 0;
  do {
    v = rng();
  } while (v >= limit);
  return static_cast<std::size_t>(v % n);
}

Cell takeRandom(std::vector<Cell>& free, std::mt19937_64& rng) {
  std::size_t i = draw(rng, free.size());
  Cell c = free[i];
  free.erase(free.begin() + static_cast<std::ptrdiff_t>(i));
  return c;
}

}  // namespace

World generateWorld(const GeneratorOptions& o, std::uint64_t seed) {
  if (o.size < 2 || o.size > 64)
    throw InputError("world size " + std::to_string(o.size) + " is not between 2 and 64");
  if (o.traps < 0 || o.wumpi < 0 || o.agents < 0)
    throw InputError("traps, wumpi and agents must not be negative");
  const int cells = o.size * o.size;
  // Traps and wumpi take a cave each; the gold one that is not a trap; ladders one each that
  // holds nothing else.
  if (o.traps + o.wumpi + 1 + o.agents > cells)
    throw InputError("a " + std::to_string(o.size) + "x" + std::to_string(o.size) +
                     " world cannot hold " + std::to_string(o.traps) + " traps, " +
                     std::to_string(o.wumpi) + " wumpi, the gold and " + std::to_string(o.agents) +
                     " ladders");
  std::mt19937_64 rng(seed);
  std::vector<Cell> free;
  for (int y = 0; y < o.size; ++y)
    for (int x = 0; x < o.size; ++x)
      free.push_back({x, y});

  World w;
  w.size = o.size;
  w.agentHasArrow = o.agentHasArrow;
  for (int i = 0; i < o.traps; ++i)
    w.traps.insert(takeRandom(free, rng));
  for (int i = 0; i < o.wumpi; ++i)
    w.wumpi.insert(takeRandom(free, rng));
  // The gold may lie with a wumpus (only traps are excluded, constraint 6).
  std::vector<Cell> goldCandidates = free;
  goldCandidates.insert(goldCandidates.end(), w.wumpi.begin(), w.wumpi.end());
  w.gold = goldCandidates[draw(rng, goldCandidates.size())];
  std::erase(free, w.gold);
  for (int id = 1; id <= o.agents; ++id) {
    Spawn s;
    s.agentId = id;
    s.cell = takeRandom(free, rng);
    s.heading = kHeadings[draw(rng, 4)];
    w.spawns.push_back(s);
  }
  checkWorld(w);
  return w;
}

}  // namespace knowteam::wumpus
