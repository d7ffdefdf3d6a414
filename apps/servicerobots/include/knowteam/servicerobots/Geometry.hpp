#pragma once

#include <compare>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>

namespace knowteam::servicerobots {

// A grid cell as in Tiled: x grows to the right, y grows downwards, both from 0.
struct Cell {
  int x = 0;
  int y = 0;
  friend constexpr auto operator<=>(const Cell&, const Cell&) = default;
};

std::string toString(Cell cell);  // "(x,y)"

enum class Direction { Up, Down, Left, Right };

const char* toString(Direction direction);  // "up", "down", "left", "right"
std::optional<Direction> parseDirection(std::string_view text);

constexpr Cell neighbour(Cell c, Direction d) {
  switch (d) {
    case Direction::Up:
      return {c.x, c.y - 1};
    case Direction::Down:
      return {c.x, c.y + 1};
    case Direction::Left:
      return {c.x - 1, c.y};
    case Direction::Right:
      return {c.x + 1, c.y};
  }
  return c;
}

// Sharing an edge (thesis §11.2: doors and objects are handled from an adjacent cell).
constexpr bool adjacent(Cell a, Cell b) {
  return std::abs(a.x - b.x) + std::abs(a.y - b.y) == 1;
}
// The agent's own cell or an adjacent one: where it can pick up or put down.
constexpr bool withinReach(Cell agent, Cell target) {
  return agent == target || adjacent(agent, target);
}

}  // namespace knowteam::servicerobots
