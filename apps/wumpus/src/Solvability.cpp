#include "knowteam/wumpus/Solvability.hpp"

#include <algorithm>
#include <deque>
#include <functional>
#include <set>

namespace knowteam::wumpus {

const char* toString(SpawnKind kind) {
  switch (kind) {
    case SpawnKind::Solvable:
      return "solvable";
    case SpawnKind::Brave:
      return "brave";
    case SpawnKind::Unsolvable:
      return "unsolvable";
  }
  return "?";
}

const char* toString(WorldKind kind) {
  switch (kind) {
    case WorldKind::CompletelySolvable:
      return "completely solvable";
    case WorldKind::CompletelySolvableBrave:
      return "completely solvable (brave)";
    case WorldKind::PartiallySolvable:
      return "partially solvable";
    case WorldKind::PartiallySolvableBrave:
      return "partially solvable (brave)";
    case WorldKind::Unsolvable:
      return "unsolvable";
  }
  return "?";
}

namespace {

std::set<Cell> reachable(const World& w, Cell from, const std::function<bool(Cell)>& passable) {
  std::set<Cell> seen{from};
  std::deque<Cell> todo{from};
  while (!todo.empty()) {
    Cell c = todo.front();
    todo.pop_front();
    for (Cell n : neighbours(c, w.size)) {
      if (!seen.count(n) && passable(n)) {
        seen.insert(n);
        todo.push_back(n);
      }
    }
  }
  return seen;
}

}  // namespace

SpawnKind classifySpawn(const World& w, const Spawn& spawn) {
  std::set<Cell> visited{spawn.cell};
  std::set<Cell> noTrap{spawn.cell}, noWumpus{spawn.cell};
  for (bool grew = true; grew;) {
    grew = false;
    for (Cell v : visited) {
      const bool breeze = breezeAt(w, v), stench = stenchAt(w, v);
      for (Cell n : neighbours(v, w.size)) {
        if (!breeze)
          noTrap.insert(n);
        if (!stench)
          noWumpus.insert(n);
      }
    }
    auto safe = [&](Cell c) { return noTrap.count(c) && noWumpus.count(c); };
    for (Cell c : reachable(w, spawn.cell, safe))
      grew = visited.insert(c).second || grew;
  }
  if (visited.count(w.gold))
    return SpawnKind::Solvable;
  auto noTrapCell = [&](Cell c) { return w.traps.count(c) == 0; };
  if (reachable(w, spawn.cell, noTrapCell).count(w.gold))
    return SpawnKind::Brave;
  return SpawnKind::Unsolvable;
}

Classification classify(const World& w) {
  Classification out;
  for (const auto& s : w.spawns)
    out.spawns.push_back(classifySpawn(w, s));
  auto count = [&](SpawnKind k) { return std::count(out.spawns.begin(), out.spawns.end(), k); };
  const auto unsolvable = count(SpawnKind::Unsolvable);
  const bool brave = count(SpawnKind::Brave) > 0;
  if (out.spawns.empty() || unsolvable == static_cast<long>(out.spawns.size()))
    out.world = WorldKind::Unsolvable;
  else if (unsolvable == 0)
    out.world = brave ? WorldKind::CompletelySolvableBrave : WorldKind::CompletelySolvable;
  else
    out.world = brave ? WorldKind::PartiallySolvableBrave : WorldKind::PartiallySolvable;
  return out;
}

}  // namespace knowteam::wumpus
