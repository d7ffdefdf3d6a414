#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace knowteam::wumpus {

// Thesis Table 11.1.
enum class Action { TurnLeft, TurnRight, Move, Shoot, Grab, Climb };

// "turnLeft", "turnRight", "move", "shoot", "grab", "climb" (also the ASP constants, lower case).
const char* toString(Action action);
const char* aspName(Action action);  // turn_left, turn_right, move, shoot, grab, climb
std::optional<Action> parseAction(std::string_view text);  // either spelling

// Thesis Table 11.2, after one action (or on spawning).
struct Perceptions {
  bool breeze = false;   // a trap in an adjacent cave
  bool stench = false;   // a living wumpus in an adjacent cave
  bool glitter = false;  // the gold is in this cave
  bool scream = false;   // this shot killed at least one wumpus
  bool bump = false;     // this move hit a wall
  friend bool operator==(const Perceptions&, const Perceptions&) = default;
};

std::string toString(const Perceptions& p);  // "breeze stench" or "none"

}  // namespace knowteam::wumpus
