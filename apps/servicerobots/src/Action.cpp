#include "knowteam/servicerobots/Action.hpp"

namespace knowteam::servicerobots {

const char* toString(ActionType type) {
  switch (type) {
    case ActionType::Move:
      return "move";
    case ActionType::Open:
      return "open";
    case ActionType::Close:
      return "close";
    case ActionType::PickUp:
      return "pickup";
    case ActionType::PutDown:
      return "putdown";
  }
  return "?";
}

std::string toString(const Action& action) {
  std::string s = toString(action.type);
  switch (action.type) {
    case ActionType::Move:
      return s + " " + toString(action.direction);
    case ActionType::Open:
    case ActionType::Close:
    case ActionType::PickUp:
      return s + " " + std::to_string(action.objectId);
    case ActionType::PutDown:
      return s + " " + toString(action.target);
  }
  return s;
}

}  // namespace knowteam::servicerobots
