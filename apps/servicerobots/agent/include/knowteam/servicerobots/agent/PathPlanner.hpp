#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "knowteam/servicerobots/GridMap.hpp"

namespace knowteam::servicerobots::agent {

// A* on the grid's four-neighbourhood (thesis §11.2: robots move one cell up, down, left or
// right). Walls never pass; a cell the caller marks closed (a door known to be closed) costs
// `closedDoorCost` steps, since it must be opened first. Value type over a map it does not own.
class PathPlanner {
 public:
  using ClosedFn = std::function<bool(Cell)>;

  explicit PathPlanner(const GridMap& map, int closedDoorCost = 3);

  // The cells after `from` up to and including the first cell that satisfies reaching `goal`
  // (the goal itself, or with `withinReach` a cell from which it can be handled: the goal or a
  // neighbour). Empty when `from` already satisfies it; nullopt when no path exists.
  std::optional<std::vector<Cell>> plan(Cell from, Cell goal, bool withinReach,
                                        const ClosedFn& closed = {}) const;

  // Breadth-first step counts from `from` to every cell (-1: unreachable), walls excluded.
  std::vector<int> distances(Cell from) const;

  const GridMap& map() const { return *map_; }

 private:
  const GridMap* map_;
  int closedDoorCost_;
};

}  // namespace knowteam::servicerobots::agent
