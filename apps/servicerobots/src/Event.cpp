#include "knowteam/servicerobots/Event.hpp"

namespace knowteam::servicerobots {

namespace {
struct Describe {
  std::string operator()(const CommandDone& e) const {
    return "agent " + std::to_string(e.agentId) + " command " + std::to_string(e.commandId) + " '" +
           e.command + "' " + (e.accepted ? "done" : "refused: " + e.reason);
  }
  std::string operator()(const AgentSpawned& e) const {
    return std::string("spawn ") + toString(e.kind) + " " + std::to_string(e.agentId) + " at " +
           toString(e.cell);
  }
  std::string operator()(const CupBeamed& e) const {
    return "beam cup " + std::to_string(e.cupId) + " " + toString(e.from) + "->" + toString(e.to) +
           " " + toString(e.area);
  }
  std::string operator()(const TaskGiven& e) const {
    return "task " + std::to_string(e.task.id) + " from human " + std::to_string(e.task.humanId) +
           ": " + toString(e.task.colour) + " cup to " + toString(e.task.destination) + " " +
           toString(e.task.area);
  }
  std::string operator()(const TaskCompleted& e) const {
    return "task " + std::to_string(e.taskId) + " completed by agent " + std::to_string(e.agentId) +
           " with cup " + std::to_string(e.cupId) + " after " + std::to_string(e.ticks) + " ticks";
  }
  std::string operator()(const Taught& e) const {
    return "human " + std::to_string(e.humanId) + " teaches: " + e.asp;
  }
};
}  // namespace

std::string toString(const Event& event) {
  return "t=" + std::to_string(event.tick) + " " + std::visit(Describe{}, event.body);
}

}  // namespace knowteam::servicerobots
