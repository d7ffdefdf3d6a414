#pragma once

#include <optional>
#include <vector>

#include "knowteam/servicerobots/World.hpp"

namespace knowteam::servicerobots {

inline constexpr int kSightRange = 10;  // cells (thesis §11.2)

struct SeenCup {
  int id = 0;
  CupColour colour = CupColour::Blue;
  Cell cell;
};
struct SeenDoor {
  int id = 0;
  Cell cell;
  bool open = true;
};
struct SeenAgent {
  int id = 0;
  AgentKind kind = AgentKind::Robot;
  Cell cell;
};

// What one agent senses in one tick: itself, and every cup lying, door and other agent on a cell
// it can see. visibleCells lets it also learn where cups are not.
struct Perception {
  int agentId = 0;
  Cell position;
  std::optional<int> carrying;
  std::vector<Cell> visibleCells;  // row by row
  std::vector<SeenCup> cups;
  std::vector<SeenDoor> doors;
  std::vector<SeenAgent> agents;
};

// True when `to` is within `range` cells (Euclidean) of `from` and the straight line between
// their centres crosses no wall or closed door before `to` (which itself may be one: a wall or a
// closed door is seen, what lies behind it is not). A diagonal step between two blocked cells
// that touch at a corner is blocked too: nobody sees around corners.
bool canSee(const World& world, Cell from, Cell to, int range = kSightRange);

// Throws StateError for an unknown agent.
Perception perceive(const World& world, int agentId, int range = kSightRange);

}  // namespace knowteam::servicerobots
