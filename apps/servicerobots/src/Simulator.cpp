#include "knowteam/servicerobots/Simulator.hpp"

#include <algorithm>

#include "knowteam/core/Error.hpp"

namespace knowteam::servicerobots {

namespace {
constexpr int kMaxSpawnDraws = 256;
}

Simulator::Simulator(World world, SimulatorOptions options)
    : world_(std::move(world)),
      options_(options),
      placements_(world_.map(), options_.areas),
      random_(options_.seed) {
  if (options_.ticksPerSecond < 1)
    throw InputError("ticks per second must be at least 1, not " +
                     std::to_string(options_.ticksPerSecond));
  if (options_.meanBeamSeconds < 0)
    throw InputError("the mean time between beams must not be negative");
}

Duration Simulator::tickPeriod() const {
  return Duration(std::chrono::seconds(1)) / options_.ticksPerSecond;
}

Duration Simulator::elapsed() const {
  return Duration(std::chrono::seconds(1)) * static_cast<std::int64_t>(tick_) /
         options_.ticksPerSecond;
}

void Simulator::submit(Command command) {
  std::lock_guard lock(queueMutex_);
  queue_.push_back(std::move(command));
}

std::vector<Event> Simulator::takeEvents() {
  std::vector<Event> out;
  out.swap(events_);
  return out;
}

void Simulator::emit(EventBody body) {
  events_.push_back({tick_, std::move(body)});
}

void Simulator::tick() {
  std::vector<Command> commands;
  {
    std::lock_guard lock(queueMutex_);
    commands.swap(queue_);
  }
  for (const auto& c : commands)
    execute(c);
  if (options_.meanBeamSeconds > 0 &&
      random_.unit() < 1.0 / (options_.meanBeamSeconds * options_.ticksPerSecond))
    beamOnce();
  while (options_.openTasks > 0 && openTasks_.size() < options_.openTasks) {
    const std::size_t before = openTasks_.size();
    giveTask(pickHuman());
    if (openTasks_.size() == before)
      break;  // no destination found this tick
  }
  ++tick_;
}

void Simulator::execute(const Command& command) {
  CommandDone done{command.agentId, command.commandId, {}, false, {}};
  if (const auto* action = std::get_if<Action>(&command.what)) {
    done.command = toString(*action);
    const auto outcome = world_.apply(command.agentId, *action);
    done.accepted = outcome.accepted;
    done.reason = outcome.reason;
    emit(done);
    if (outcome.accepted && action->type == ActionType::PutDown)
      if (const Cup* cup = world_.cupAt(action->target))
        completeTasks(command.agentId, cup->id);
  } else if (const auto* spawn = std::get_if<SpawnRobot>(&command.what)) {
    done.command = "spawn";
    const auto at = spawn->at ? spawn->at : freeCell();
    const auto outcome = at ? world_.addAgent({command.agentId, AgentKind::Robot, *at, {}})
                            : ActionOutcome::refused("no free cell to spawn on");
    done.accepted = outcome.accepted;
    done.reason = outcome.reason;
    emit(done);
    if (outcome.accepted)
      emit(AgentSpawned{command.agentId, AgentKind::Robot, *at});
  } else if (std::holds_alternative<GiveTask>(command.what)) {
    done.command = "give task";
    const std::size_t before = openTasks_.size();
    giveTask(command.agentId);
    done.accepted = openTasks_.size() > before;
    if (!done.accepted)
      done.reason = "no destination found";
    emit(done);
  } else {
    done.command = "teach";
    done.accepted = true;
    emit(done);
    emit(Taught{command.agentId, std::get<Teach>(command.what).asp});
  }
}

std::optional<Cell> Simulator::freeCell() {
  const GridMap& map = world_.map();
  for (int i = 0; i < kMaxSpawnDraws; ++i) {
    const Cell c{static_cast<int>(random_.below(static_cast<std::size_t>(map.width()))),
                 static_cast<int>(random_.below(static_cast<std::size_t>(map.height())))};
    if (world_.holdsCup(c) && !world_.agentAt(c))
      return c;
  }
  return std::nullopt;
}

void Simulator::beamOnce() {
  std::vector<const Cup*> free;
  for (const auto& c : world_.cups())
    if (!c.carrier)
      free.push_back(&c);
  if (free.empty())
    return;
  const Cup& cup = *free[random_.below(free.size())];
  const auto to = placements_.draw(world_, random_);
  if (!to)
    return;
  const Cell from = *cup.cell;
  const int id = cup.id;
  if (world_.beam(id, to->cell).accepted)
    emit(CupBeamed{id, from, to->cell, to->area});
}

int Simulator::pickHuman() {
  std::vector<int> humans;
  for (const auto& a : world_.agents())
    if (a.kind == AgentKind::Human)
      humans.push_back(a.id);
  return humans.empty() ? 0 : humans[random_.below(humans.size())];
}

void Simulator::giveTask(int humanId) {
  std::vector<CupColour> colours;
  for (const auto& c : world_.cups())
    if (std::find(colours.begin(), colours.end(), c.colour) == colours.end())
      colours.push_back(c.colour);
  if (colours.empty())
    return;
  std::sort(colours.begin(), colours.end());
  const CupColour colour = colours[random_.below(colours.size())];
  const auto to = placements_.draw(world_, random_);
  if (!to)
    return;
  TransportTask task{nextTaskId_++, humanId, colour, to->cell, to->area, tick_};
  openTasks_.push_back(task);
  emit(TaskGiven{task});
}

void Simulator::completeTasks(int agentId, int cupId) {
  const Cup* cup = world_.cup(cupId);
  for (auto it = openTasks_.begin(); it != openTasks_.end(); ++it) {
    if (it->colour != cup->colour || it->destination != *cup->cell)
      continue;
    emit(TaskCompleted{it->id, agentId, cupId, tick_ - it->givenAtTick});
    openTasks_.erase(it);
    return;
  }
}

std::vector<Perception> Simulator::perceptions() const {
  std::vector<Perception> out;
  for (const auto& a : world_.agents())
    if (a.kind == AgentKind::Robot)
      out.push_back(perceive(world_, a.id, options_.sightRange));
  std::sort(out.begin(), out.end(),
            [](const Perception& a, const Perception& b) { return a.agentId < b.agentId; });
  return out;
}

}  // namespace knowteam::servicerobots
