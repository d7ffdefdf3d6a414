#include "knowteam/wumpus/WorldGenerator.hpp"

#include <optional>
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

// One draw of every cave's content; nullopt when too few caves are left for the ladders.
std::optional<World> drawWorld(const GeneratorOptions& o, std::mt19937_64& rng) {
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
  const bool original = o.placement == Placement::OriginalSimulator;
  // Constraint 6 excludes only traps; the original simulator kept the gold off wumpi as well.
  std::vector<Cell> goldCandidates = free;
  if (!original)
    goldCandidates.insert(goldCandidates.end(), w.wumpi.begin(), w.wumpi.end());
  if (goldCandidates.empty())
    return std::nullopt;
  w.gold = goldCandidates[draw(rng, goldCandidates.size())];
  std::erase(free, w.gold);
  if (original)
    std::erase_if(free, [&](Cell c) { return breezeAt(w, c) || stenchAt(w, c); });
  if (free.size() < std::size_t(o.agents))
    return std::nullopt;
  for (int id = 1; id <= o.agents; ++id) {
    Spawn s;
    s.agentId = id;
    s.cell = takeRandom(free, rng);
    s.heading = kHeadings[draw(rng, 4)];
    w.spawns.push_back(s);
  }
  return w;
}

}  // namespace

const char* toString(Placement placement) {
  return placement == Placement::OriginalSimulator ? "original" : "thesis";
}

std::optional<Placement> placementFromString(std::string_view text) {
  if (text == "thesis")
    return Placement::Thesis;
  if (text == "original")
    return Placement::OriginalSimulator;
  return std::nullopt;
}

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
  // Under the original simulator's rule a draw can leave too few caves without breeze and
  // stench for the ladders; the hazards are then drawn again, a bounded number of times.
  constexpr int kDraws = 1000;
  for (int attempt = 0; attempt < kDraws; ++attempt) {
    if (auto w = drawWorld(o, rng)) {
      checkWorld(*w);
      return std::move(*w);
    }
  }
  throw InputError("in " + std::to_string(kDraws) + " draws of a " + std::to_string(o.size) + "x" +
                   std::to_string(o.size) + " world with " + std::to_string(o.traps) +
                   " traps and " + std::to_string(o.wumpi) +
                   " wumpi, too few caves without breeze and stench were left for " +
                   std::to_string(o.agents) + " ladder(s)");
}

}  // namespace knowteam::wumpus
