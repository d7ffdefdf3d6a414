#pragma once

#include <cstdint>

#include "knowteam/wumpus/World.hpp"

namespace knowteam::wumpus {

struct GeneratorOptions {
  int size = 5;
  int traps = 2;
  int wumpi = 1;
  int agents = 1;
  bool agentHasArrow = true;
};

// A random world that keeps constraints 1-7 of thesis §11.1.2: traps and wumpi on distinct
// caves, the gold not on a trap, each agent's ladder on a cave without trap, wumpus, gold or
// another ladder (the experiment's spawning rule, §12.1), random start headings. The same seed
// gives the same world on every machine (own integer draws on std::mt19937_64, whose sequence
// the standard fixes). Throws InputError when the caves cannot hold everything asked for.
World generateWorld(const GeneratorOptions& options, std::uint64_t seed);

}  // namespace knowteam::wumpus
