#pragma once

#include <string>
#include <utility>

#include "knowteam/servicerobots/Geometry.hpp"

namespace knowteam::servicerobots {

// The actions of thesis Table 11.4.
enum class ActionType { Move, Open, Close, PickUp, PutDown };

const char* toString(ActionType type);  // "move", "open", "close", "pickup", "putdown"

struct Action {
  ActionType type = ActionType::Move;
  Direction direction = Direction::Up;  // Move
  int objectId = 0;                     // Open, Close: the door; PickUp: the cup
  Cell target;                          // PutDown: the agent's cell or an adjacent one

  static Action move(Direction d) { return {ActionType::Move, d, 0, {}}; }
  static Action open(int doorId) { return {ActionType::Open, Direction::Up, doorId, {}}; }
  static Action close(int doorId) { return {ActionType::Close, Direction::Up, doorId, {}}; }
  static Action pickUp(int cupId) { return {ActionType::PickUp, Direction::Up, cupId, {}}; }
  static Action putDown(Cell at) { return {ActionType::PutDown, Direction::Up, 0, at}; }

  friend bool operator==(const Action&, const Action&) = default;
};

// "move up", "open 1026", "pickup 1000", "putdown (3,4)".
std::string toString(const Action& action);

// An action is either carried out completely or refused with the reason and changes nothing.
struct ActionOutcome {
  bool accepted = false;
  std::string reason;  // empty when accepted

  static ActionOutcome done() { return {true, {}}; }
  static ActionOutcome refused(std::string why) { return {false, std::move(why)}; }
};

}  // namespace knowteam::servicerobots
