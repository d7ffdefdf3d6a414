#pragma once

#include <set>
#include <string>
#include <vector>

#include "knowteam/wumpus/Geometry.hpp"

namespace knowteam::wumpus {

// Where an agent enters the caves: its own ladder (thesis §11.1.2, constraint 4).
struct Spawn {
  int agentId = 0;  // 1, 2, ... as in the original simulator's startAgentID
  Cell cell;
  Heading heading = Heading::Right;
  friend bool operator==(const Spawn&, const Spawn&) = default;
};

// The initial state of an extended Wumpus World (thesis §11.1.2).
struct World {
  int size = 4;
  std::set<Cell> traps;
  std::set<Cell> wumpi;
  Cell gold;  // an infinite pile: every agent can grab one piece
  std::vector<Spawn> spawns;
  bool agentHasArrow = true;
  friend bool operator==(const World&, const World&) = default;

  const Spawn* spawnOf(int agentId) const;
};

// What is perceived in a cave before anything has changed (thesis Table 11.2): a breeze next to a
// trap, a stench next to a wumpus.
bool breezeAt(const World& world, Cell c);
bool stenchAt(const World& world, Cell c);

// The constraints 1-7 of thesis §11.1.2 and the experiment's spawning rule (§12.1), as
// sentences a person can act on; empty when the world keeps them all.
//   1 square (size >= 2)           5 one gold cave, inside the world
//   2 any number of wumpi, traps   6 the gold is not on a trap
//   3 one arrow each               7 ladders not on a trap, a wumpus or another ladder
//   4 each agent its own ladder    + wumpi not on traps; agent ids unique and positive
std::vector<std::string> violations(const World& world);
// Throws InputError naming the first violation (with `origin` as the file) if there is one.
void checkWorld(const World& world, const std::string& origin = "<world>");

}  // namespace knowteam::wumpus
