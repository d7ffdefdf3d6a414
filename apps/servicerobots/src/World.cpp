#include "knowteam/servicerobots/World.hpp"

#include <algorithm>

#include "knowteam/core/Error.hpp"

namespace knowteam::servicerobots {

namespace {
// T* or const T*, as the vector is.
template <typename Items>
auto findById(Items& items, int id) -> decltype(&items.front()) {
  for (auto& item : items)
    if (item.id == id)
      return &item;
  return nullptr;
}
}  // namespace

const char* toString(AgentKind kind) {
  return kind == AgentKind::Robot ? "robot" : "human";
}

World::World(GridMap map, const std::vector<ObjectSpec>& objects, const std::string& objectsFile)
    : map_(std::move(map)) {
  const std::size_t cells =
      static_cast<std::size_t>(map_.width()) * static_cast<std::size_t>(map_.height());
  opaque_.assign(cells, 0);
  doorOf_.assign(cells, -1);
  cupOf_.assign(cells, -1);
  for (int y = 0; y < map_.height(); ++y)
    for (int x = 0; x < map_.width(); ++x)
      opaque_[index({x, y})] = map_.isWall({x, y}) ? 1 : 0;

  auto fail = [&](const ObjectSpec& o, const std::string& message) {
    throw InputError(message, Location(objectsFile, o.line, 0, "object " + std::to_string(o.id)));
  };
  int maxId = 0;
  std::vector<Agent> humans;
  for (const auto& o : objects) {
    maxId = std::max(maxId, o.id);
    if (!map_.inside(o.cell))
      fail(o, std::string(toString(o.type)) + " at " + toString(o.cell) + " is outside the " +
                  std::to_string(map_.width()) + " x " + std::to_string(map_.height()) + " map");
    if (map_.isWall(o.cell))
      fail(o, std::string(toString(o.type)) + " at " + toString(o.cell) + " is on a wall");
    const std::size_t i = index(o.cell);
    if (o.type == ObjectType::Door) {
      if (doorOf_[i] >= 0)
        fail(o, "door at " + toString(o.cell) + " is where door " +
                    std::to_string(doors_[static_cast<std::size_t>(doorOf_[i])].id) + " is");
      doorOf_[i] = static_cast<int>(doors_.size());
      doors_.push_back({o.id, o.cell, o.open});
    } else if (o.type == ObjectType::Human) {
      humans.push_back({o.id, AgentKind::Human, o.cell, std::nullopt});
    } else {
      if (cupOf_[i] >= 0)
        fail(o, "cup at " + toString(o.cell) + " is where cup " +
                    std::to_string(cups_[static_cast<std::size_t>(cupOf_[i])].id) + " is");
      cupOf_[i] = static_cast<int>(cups_.size());
      cups_.push_back({o.id, *cupColour(o.type), o.cell, std::nullopt});
    }
  }
  for (const auto& d : map_.doors()) {
    const std::size_t i = index(d.cell);
    if (doorOf_[i] >= 0)
      continue;  // the objects file says how it starts
    doorOf_[i] = static_cast<int>(doors_.size());
    doors_.push_back({++maxId, d.cell, d.open});
  }
  for (const auto& c : cups_)
    if (doorOf_[index(*c.cell)] >= 0)
      for (const auto& o : objects)
        if (o.id == c.id)
          fail(o, "cup on the door at " + toString(*c.cell));
  for (const auto& d : doors_)
    opaque_[index(d.cell)] = d.open ? 0 : 1;
  for (auto& h : humans) {
    const auto outcome = addAgent(h);
    if (!outcome.accepted)
      for (const auto& o : objects)
        if (o.id == h.id && o.type == ObjectType::Human)
          fail(o, outcome.reason);
  }
}

const Agent* World::agent(int id) const {
  return findById(agents_, id);
}
const Door* World::door(int id) const {
  return findById(doors_, id);
}
const Cup* World::cup(int id) const {
  return findById(cups_, id);
}
Agent* World::agentMut(int id) {
  return findById(agents_, id);
}
Door* World::doorMut(int id) {
  return findById(doors_, id);
}
Cup* World::cupMut(int id) {
  return findById(cups_, id);
}

const Door* World::doorAt(Cell c) const {
  if (!map_.inside(c) || doorOf_[index(c)] < 0)
    return nullptr;
  return &doors_[static_cast<std::size_t>(doorOf_[index(c)])];
}

const Cup* World::cupAt(Cell c) const {
  if (!map_.inside(c) || cupOf_[index(c)] < 0)
    return nullptr;
  return &cups_[static_cast<std::size_t>(cupOf_[index(c)])];
}

const Agent* World::agentAt(Cell c) const {
  for (const auto& a : agents_)
    if (a.cell == c)
      return &a;
  return nullptr;
}

bool World::holdsCup(Cell c) const {
  return map_.inside(c) && !map_.isWall(c) && doorOf_[index(c)] < 0 && cupOf_[index(c)] < 0;
}

ActionOutcome World::addAgent(Agent agent) {
  const std::string who = std::string(toString(agent.kind)) + " " + std::to_string(agent.id);
  if (this->agent(agent.id))
    return ActionOutcome::refused("agent id " + std::to_string(agent.id) + " is taken");
  if (blocked(agent.cell))
    return ActionOutcome::refused(who + " cannot start at " + toString(agent.cell) +
                                  ": a wall or closed door");
  if (doorAt(agent.cell))
    return ActionOutcome::refused(who + " cannot start in the door at " + toString(agent.cell));
  agent.carrying.reset();
  agents_.push_back(agent);
  return ActionOutcome::done();
}

ActionOutcome World::apply(int agentId, const Action& action) {
  Agent* a = agentMut(agentId);
  if (!a)
    return ActionOutcome::refused("no agent " + std::to_string(agentId));
  switch (action.type) {
    case ActionType::Move:
      return move(*a, action.direction);
    case ActionType::Open:
      return openClose(*a, action.objectId, true);
    case ActionType::Close:
      return openClose(*a, action.objectId, false);
    case ActionType::PickUp:
      return pickUp(*a, action.objectId);
    case ActionType::PutDown:
      return putDown(*a, action.target);
  }
  return ActionOutcome::refused("unknown action");
}

ActionOutcome World::move(Agent& a, Direction d) {
  const Cell to = neighbour(a.cell, d);
  if (!map_.inside(to))
    return ActionOutcome::refused(toString(to) + " is outside the map");
  if (map_.isWall(to))
    return ActionOutcome::refused("a wall is at " + toString(to));
  if (const Door* door = doorAt(to); door && !door->open)
    return ActionOutcome::refused("door " + std::to_string(door->id) + " at " + toString(to) +
                                  " is closed");
  a.cell = to;
  return ActionOutcome::done();
}

ActionOutcome World::openClose(Agent& a, int doorId, bool open) {
  Door* door = doorMut(doorId);
  if (!door)
    return ActionOutcome::refused("no door " + std::to_string(doorId));
  const std::string name = "door " + std::to_string(doorId) + " at " + toString(door->cell);
  if (!adjacent(a.cell, door->cell))
    return ActionOutcome::refused(name + " is not adjacent to " + toString(a.cell));
  if (door->open == open)
    return ActionOutcome::refused(name + " is already " + (open ? "open" : "closed"));
  if (!open) {
    if (const Agent* in = agentAt(door->cell))
      return ActionOutcome::refused(name + " is blocked by " + toString(in->kind) + " " +
                                    std::to_string(in->id));
  }
  door->open = open;
  opaque_[index(door->cell)] = open ? 0 : 1;
  return ActionOutcome::done();
}

ActionOutcome World::pickUp(Agent& a, int cupId) {
  Cup* cup = cupMut(cupId);
  if (!cup)
    return ActionOutcome::refused("no cup " + std::to_string(cupId));
  if (a.carrying)
    return ActionOutcome::refused("already carrying cup " + std::to_string(*a.carrying));
  if (cup->carrier)
    return ActionOutcome::refused("cup " + std::to_string(cupId) + " is taken by agent " +
                                  std::to_string(*cup->carrier));
  if (!withinReach(a.cell, *cup->cell))
    return ActionOutcome::refused("cup " + std::to_string(cupId) + " at " + toString(*cup->cell) +
                                  " is out of reach of " + toString(a.cell));
  cupOf_[index(*cup->cell)] = -1;
  cup->cell.reset();
  cup->carrier = a.id;
  a.carrying = cupId;
  return ActionOutcome::done();
}

ActionOutcome World::putDown(Agent& a, Cell target) {
  if (!a.carrying)
    return ActionOutcome::refused("carrying nothing");
  if (!withinReach(a.cell, target))
    return ActionOutcome::refused(toString(target) + " is out of reach of " + toString(a.cell));
  if (map_.isWall(target))
    return ActionOutcome::refused("a wall is at " + toString(target));
  if (const Door* door = doorAt(target))
    return ActionOutcome::refused("door " + std::to_string(door->id) + " is at " +
                                  toString(target));
  if (const Cup* other = cupAt(target))
    return ActionOutcome::refused("cup " + std::to_string(other->id) + " is at " +
                                  toString(target));
  Cup* cup = cupMut(*a.carrying);
  const std::size_t slot = static_cast<std::size_t>(cup - cups_.data());
  cup->cell = target;
  cup->carrier.reset();
  cupOf_[index(target)] = static_cast<int>(slot);
  a.carrying.reset();
  return ActionOutcome::done();
}

ActionOutcome World::beam(int cupId, Cell to) {
  Cup* cup = cupMut(cupId);
  if (!cup)
    return ActionOutcome::refused("no cup " + std::to_string(cupId));
  if (cup->carrier)
    return ActionOutcome::refused("cup " + std::to_string(cupId) + " is carried");
  if (!holdsCup(to))
    return ActionOutcome::refused(toString(to) + " cannot hold a cup");
  cupOf_[index(*cup->cell)] = -1;
  cup->cell = to;
  cupOf_[index(to)] = static_cast<int>(cup - cups_.data());
  return ActionOutcome::done();
}

}  // namespace knowteam::servicerobots
