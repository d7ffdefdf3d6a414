#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "knowteam/wumpus/World.hpp"

namespace knowteam::wumpus {

// Which caves may hold the gold and the ladders. Both keep constraints 1-7 of thesis §11.1.2.
//   Thesis             the thesis's words (§11.1.2, §12.1): the gold on no trap; a ladder on no
//                      trap, wumpus, gold or other ladder.
//   OriginalSimulator  what the thesis's simulator did (its world model and spawn handler): the
//                      gold on no trap and no wumpus; a ladder, besides, on a cave without breeze
//                      and stench, so an agent's first step can always be a safe one.
enum class Placement { Thesis, OriginalSimulator };
// "thesis" and "original", as on the command line.
const char* toString(Placement placement);
std::optional<Placement> placementFromString(std::string_view text);

struct GeneratorOptions {
  int size = 5;
  int traps = 2;
  int wumpi = 1;
  int agents = 1;
  bool agentHasArrow = true;
  Placement placement = Placement::Thesis;
};

// A random world that keeps constraints 1-7 of thesis §11.1.2: traps and wumpi on distinct
// caves, the gold not on a trap, each agent's ladder on a cave without trap, wumpus, gold or
// another ladder (the experiment's spawning rule, §12.1), random start headings; stricter under
// Placement::OriginalSimulator, whose hazards are drawn again (at most 1000 times) until the
// ladders find caves without breeze and stench. The same seed gives the same world on every
// machine (own integer draws on std::mt19937_64, whose sequence the standard fixes). Throws
// InputError when the caves cannot hold everything asked for.
World generateWorld(const GeneratorOptions& options, std::uint64_t seed);

}  // namespace knowteam::wumpus
