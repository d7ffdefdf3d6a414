#pragma once

#include <array>
#include <compare>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace knowteam::wumpus {

// A cave: x grows to the right, y grows upwards, both from 0 to size-1.
struct Cell {
  int x = 0;
  int y = 0;
  friend constexpr auto operator<=>(const Cell&, const Cell&) = default;
};

enum class Heading { Up, Right, Down, Left };

constexpr std::array<Heading, 4> kHeadings{Heading::Up, Heading::Right, Heading::Down,
                                           Heading::Left};

// "UP", "RIGHT", "DOWN", "LEFT": the original simulator's names.
const char* toString(Heading heading);
// Accepts the names above in any case; nullopt otherwise.
std::optional<Heading> parseHeading(std::string_view text);
// The ASP constant: up, right, down, left.
const char* aspName(Heading heading);

constexpr Heading turnedLeft(Heading h) {
  return static_cast<Heading>((static_cast<int>(h) + 3) % 4);
}
constexpr Heading turnedRight(Heading h) {
  return static_cast<Heading>((static_cast<int>(h) + 1) % 4);
}
constexpr Cell step(Cell c, Heading h) {
  switch (h) {
    case Heading::Up:
      return {c.x, c.y + 1};
    case Heading::Right:
      return {c.x + 1, c.y};
    case Heading::Down:
      return {c.x, c.y - 1};
    case Heading::Left:
      return {c.x - 1, c.y};
  }
  return c;
}
constexpr bool inside(Cell c, int size) {
  return c.x >= 0 && c.y >= 0 && c.x < size && c.y < size;
}

// The caves next to `c` (up to four), inside the world.
std::vector<Cell> neighbours(Cell c, int size);
// The caves an arrow flies through from `from` towards `h`, `from` excluded, up to the wall.
std::vector<Cell> lineOfFire(Cell from, Heading h, int size);

std::string toString(Cell c);  // "(x,y)"

// The fewest actions (turns and moves, thesis Fig. 12.3) from `from` facing `heading` until
// standing in `to`, moving only through the caves in `open`; -1 if `to` cannot be reached.
int fewestActions(Cell from, Heading heading, Cell to, const std::set<Cell>& open);

}  // namespace knowteam::wumpus
