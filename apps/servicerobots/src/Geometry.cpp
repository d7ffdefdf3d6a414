#include "knowteam/servicerobots/Geometry.hpp"

namespace knowteam::servicerobots {

std::string toString(Cell cell) {
  return "(" + std::to_string(cell.x) + "," + std::to_string(cell.y) + ")";
}

const char* toString(Direction direction) {
  switch (direction) {
    case Direction::Up:
      return "up";
    case Direction::Down:
      return "down";
    case Direction::Left:
      return "left";
    case Direction::Right:
      return "right";
  }
  return "?";
}

std::optional<Direction> parseDirection(std::string_view text) {
  for (Direction d : {Direction::Up, Direction::Down, Direction::Left, Direction::Right})
    if (text == toString(d))
      return d;
  return std::nullopt;
}

}  // namespace knowteam::servicerobots
