#include "knowteam/servicerobots/Perception.hpp"

#include <cstdlib>

#include "knowteam/core/Error.hpp"

namespace knowteam::servicerobots {

bool canSee(const World& world, Cell from, Cell to, int range) {
  const int dx = to.x - from.x, dy = to.y - from.y;
  if (dx * dx + dy * dy > range * range || !world.map().inside(to))
    return false;
  // Bresenham from `from` to `to`; every cell strictly between them must be see-through.
  const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  const int ax = std::abs(dx), ay = std::abs(dy);
  int err = ax - ay;
  Cell c = from;
  while (c != to) {
    const int e2 = 2 * err;
    const bool stepX = e2 > -ay, stepY = e2 < ax;
    if (stepX && stepY && world.blocked({c.x + sx, c.y}) && world.blocked({c.x, c.y + sy}))
      return false;
    if (stepX) {
      err -= ay;
      c.x += sx;
    }
    if (stepY) {
      err += ax;
      c.y += sy;
    }
    if (c != to && world.blocked(c))
      return false;
  }
  return true;
}

Perception perceive(const World& world, int agentId, int range) {
  const Agent* self = world.agent(agentId);
  if (!self)
    throw StateError("no agent " + std::to_string(agentId) + " to perceive for");
  Perception p;
  p.agentId = agentId;
  p.position = self->cell;
  p.carrying = self->carrying;
  const Cell at = self->cell;
  for (int y = at.y - range; y <= at.y + range; ++y)
    for (int x = at.x - range; x <= at.x + range; ++x) {
      const Cell c{x, y};
      if (!canSee(world, at, c, range))
        continue;
      p.visibleCells.push_back(c);
      if (const Cup* cup = world.cupAt(c))
        p.cups.push_back({cup->id, cup->colour, c});
      if (const Door* door = world.doorAt(c))
        p.doors.push_back({door->id, c, door->open});
    }
  for (const auto& a : world.agents())
    if (a.id != agentId && canSee(world, at, a.cell, range))
      p.agents.push_back({a.id, a.kind, a.cell});
  return p;
}

}  // namespace knowteam::servicerobots
