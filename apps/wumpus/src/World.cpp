#include "knowteam/wumpus/World.hpp"

#include "knowteam/core/Error.hpp"

namespace knowteam::wumpus {

const Spawn* World::spawnOf(int agentId) const {
  for (const auto& s : spawns) {
    if (s.agentId == agentId)
      return &s;
  }
  return nullptr;
}

namespace {

bool nextTo(const World& world, const std::set<Cell>& cells, Cell c) {
  for (Cell n : neighbours(c, world.size)) {
    if (cells.count(n))
      return true;
  }
  return false;
}

}  // namespace

bool breezeAt(const World& world, Cell c) {
  return nextTo(world, world.traps, c);
}

bool stenchAt(const World& world, Cell c) {
  return nextTo(world, world.wumpi, c);
}

std::vector<std::string> violations(const World& world) {
  std::vector<std::string> out;
  if (world.size < 2 || world.size > 64) {
    out.push_back("size " + std::to_string(world.size) + " is not between 2 and 64");
    return out;
  }
  auto check = [&](Cell c, const std::string& what) {
    if (!inside(c, world.size))
      out.push_back(what + " " + toString(c) + " is outside the world");
  };
  for (Cell t : world.traps)
    check(t, "trap");
  for (Cell w : world.wumpi) {
    check(w, "wumpus");
    if (world.traps.count(w))
      out.push_back("wumpus " + toString(w) + " is on a trap");
  }
  check(world.gold, "gold");
  if (world.traps.count(world.gold))
    out.push_back("gold " + toString(world.gold) + " is on a trap");
  std::set<Cell> ladders;
  std::set<int> ids;
  for (const auto& s : world.spawns) {
    const std::string who = "ladder of agent " + std::to_string(s.agentId);
    if (s.agentId <= 0)
      out.push_back("agent id " + std::to_string(s.agentId) + " is not positive");
    if (!ids.insert(s.agentId).second)
      out.push_back("agent id " + std::to_string(s.agentId) + " appears twice");
    check(s.cell, who);
    if (world.traps.count(s.cell))
      out.push_back(who + " " + toString(s.cell) + " is on a trap");
    if (world.wumpi.count(s.cell))
      out.push_back(who + " " + toString(s.cell) + " is on a wumpus");
    if (!ladders.insert(s.cell).second)
      out.push_back(who + " " + toString(s.cell) + " is on another ladder");
  }
  return out;
}

void checkWorld(const World& world, const std::string& origin) {
  auto v = violations(world);
  if (!v.empty())
    throw InputError(v.front(), Location(origin));
}

}  // namespace knowteam::wumpus
