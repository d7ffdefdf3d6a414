#pragma once

#include <vector>

#include "knowteam/wumpus/World.hpp"

namespace knowteam::wumpus {

// How one agent can solve the world from its ladder, alone (thesis §11.1.1).
enum class SpawnKind {
  Solvable,    // reaches the gold and leaves through caves it can know to be safe
  Brave,       // the gold is reachable, but only by entering caves not known to be safe
  Unsolvable,  // traps cut the ladder off from the gold
};

// The five kinds of extended worlds (thesis §11.1.2).
enum class WorldKind {
  CompletelySolvable,       // every agent can leave with gold without a brave move
  CompletelySolvableBrave,  // every agent can, some only with brave moves
  PartiallySolvable,        // some agents cannot; the others need no brave move
  PartiallySolvableBrave,   // some agents cannot; some of the others need brave moves
  Unsolvable,               // no agent can
};

const char* toString(SpawnKind kind);
const char* toString(WorldKind kind);

// Safe: explore every cave that no-breeze and no-stench perceptions prove safe, from the
// ladder, until nothing new is proven; solvable if the gold was among them (shooting is not
// used, so this is a lower bound). Brave: a path from the ladder to the gold avoiding traps
// exists (wumpi on it can be shot). Unsolvable otherwise.
SpawnKind classifySpawn(const World& world, const Spawn& spawn);

struct Classification {
  WorldKind world = WorldKind::Unsolvable;
  std::vector<SpawnKind> spawns;  // in the order of world.spawns
};
Classification classify(const World& world);

}  // namespace knowteam::wumpus
