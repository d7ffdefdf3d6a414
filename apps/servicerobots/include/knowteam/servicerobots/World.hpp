#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "knowteam/servicerobots/Action.hpp"
#include "knowteam/servicerobots/GridMap.hpp"
#include "knowteam/servicerobots/ObjectsFile.hpp"

namespace knowteam::servicerobots {

enum class AgentKind { Robot, Human };

const char* toString(AgentKind kind);  // "robot", "human"

// Robots and humans act alike (both may move, open, close, pick up and put down); agent ids are
// their own id space, separate from the objects' ids.
struct Agent {
  int id = 0;
  AgentKind kind = AgentKind::Robot;
  Cell cell;
  std::optional<int> carrying;  // a cup id
};

struct Door {
  int id = 0;
  Cell cell;
  bool open = true;
};

// A cup lies on a cell or is carried by an agent, never both.
struct Cup {
  int id = 0;
  CupColour colour = CupColour::Blue;
  std::optional<Cell> cell;
  std::optional<int> carrier;
};

// The department as it is now: the fixed map plus doors, cups, robots and humans. Every change
// goes through apply() (an agent's action) or the simulator's own moves (beam, addAgent), each of
// which checks everything before it changes anything.
class World {
 public:
  // Throws InputError (the object's file line and id) for an object outside the map, on a wall,
  // a cup on a door or on another cup, or a door on a wall. Map doors (dooropen/doorclosed tiles)
  // not named in the objects get ids after the largest object id.
  World(GridMap map, const std::vector<ObjectSpec>& objects, const std::string& objectsFile = {});

  const GridMap& map() const { return map_; }
  const std::vector<Agent>& agents() const { return agents_; }
  const std::vector<Door>& doors() const { return doors_; }
  const std::vector<Cup>& cups() const { return cups_; }

  const Agent* agent(int id) const;
  const Door* door(int id) const;
  const Cup* cup(int id) const;
  const Door* doorAt(Cell c) const;
  const Cup* cupAt(Cell c) const;  // a cup lying there
  const Agent* agentAt(Cell c) const;

  // Walls and closed doors: nothing moves into them, nobody sees through them.
  bool blocked(Cell c) const { return !map_.inside(c) || opaque_[index(c)] != 0; }
  // Where a cup may be put or beamed: inside, no wall, no door, no other cup.
  bool holdsCup(Cell c) const;

  // Adds a robot or human. Refused (nothing changes) for a used id or a blocked or door cell.
  ActionOutcome addAgent(Agent agent);
  // The agent's action, with the preconditions of thesis Table 11.4 and §11.2. A refusal says why.
  ActionOutcome apply(int agentId, const Action& action);
  // Moves a cup that nobody carries to a cell that holds no cup (the simulated humans' beaming).
  ActionOutcome beam(int cupId, Cell to);

 private:
  std::size_t index(Cell c) const {
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(map_.width()) +
           static_cast<std::size_t>(c.x);
  }
  Agent* agentMut(int id);
  Door* doorMut(int id);
  Cup* cupMut(int id);
  ActionOutcome move(Agent& a, Direction d);
  ActionOutcome openClose(Agent& a, int doorId, bool open);
  ActionOutcome pickUp(Agent& a, int cupId);
  ActionOutcome putDown(Agent& a, Cell target);

  GridMap map_;
  std::vector<Agent> agents_;
  std::vector<Door> doors_;
  std::vector<Cup> cups_;
  std::vector<std::uint8_t> opaque_;  // wall or closed door, per cell
  std::vector<int> doorOf_;           // index into doors_, -1: none
  std::vector<int> cupOf_;            // index into cups_ of the cup lying there, -1: none
};

}  // namespace knowteam::servicerobots
