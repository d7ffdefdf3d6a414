#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>

#include "knowteam/servicerobots/Action.hpp"
#include "knowteam/servicerobots/Placement.hpp"
#include "knowteam/servicerobots/World.hpp"

namespace knowteam::servicerobots {

// A human's request: bring a cup of this colour to this cell.
struct TransportTask {
  int id = 0;
  int humanId = 0;  // 0: the department (no human on the map)
  CupColour colour = CupColour::Blue;
  Cell destination;
  Area area = Area::Elsewhere;
  std::uint64_t givenAtTick = 0;
};

// What a command asked for and what came of it.
struct CommandDone {
  int agentId = 0;
  std::uint64_t commandId = 0;
  std::string command;  // "spawn", "move up", ...
  bool accepted = false;
  std::string reason;
};
struct AgentSpawned {
  int agentId = 0;
  AgentKind kind = AgentKind::Robot;
  Cell cell;
};
struct CupBeamed {
  int cupId = 0;
  Cell from;
  Cell to;
  Area area = Area::Elsewhere;
};
struct TaskGiven {
  TransportTask task;
};
// A cup of the task's colour was put down on its destination.
struct TaskCompleted {
  int taskId = 0;
  int agentId = 0;
  int cupId = 0;
  std::uint64_t ticks = 0;  // since the task was given
};
// A human teaches the robots, e.g. "look in offices", as ASP text for their knowledge bases.
struct Taught {
  int humanId = 0;
  std::string asp;
};

using EventBody =
    std::variant<CommandDone, AgentSpawned, CupBeamed, TaskGiven, TaskCompleted, Taught>;

struct Event {
  std::uint64_t tick = 0;
  EventBody body;
};

// One line, stable, for logs and for comparing runs: "t=12 beam cup 1003 (4,5)->(7,2) office".
std::string toString(const Event& event);

}  // namespace knowteam::servicerobots
