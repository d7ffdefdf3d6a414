#include "knowteam/servicerobots/agent/PathPlanner.hpp"

#include <algorithm>
#include <cstdlib>
#include <queue>

namespace knowteam::servicerobots::agent {

namespace {
constexpr Direction kDirections[] = {Direction::Up, Direction::Down, Direction::Left,
                                     Direction::Right};
}

PathPlanner::PathPlanner(const GridMap& map, int closedDoorCost)
    : map_(&map), closedDoorCost_(closedDoorCost) {}

std::optional<std::vector<Cell>> PathPlanner::plan(Cell from, Cell goal, bool withinReachGoal,
                                                   const ClosedFn& closed) const {
  const auto done = [&](Cell c) { return withinReachGoal ? withinReach(c, goal) : c == goal; };
  if (done(from))
    return std::vector<Cell>{};
  if (!map_->inside(from))
    return std::nullopt;
  const int w = map_->width();
  const auto idx = [w](Cell c) { return static_cast<std::size_t>(c.y * w + c.x); };
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(map_->height());
  std::vector<int> cost(n, -1);
  std::vector<int> parent(n, -1);
  const auto h = [&](Cell c) {
    const int d = std::abs(c.x - goal.x) + std::abs(c.y - goal.y);
    return withinReachGoal ? std::max(0, d - 1) : d;
  };
  // (f, tie-break order, cell index): deterministic order among equal estimates.
  using Item = std::tuple<int, int, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  cost[idx(from)] = 0;
  open.emplace(h(from), 0, static_cast<int>(idx(from)));
  int counter = 0;
  while (!open.empty()) {
    const auto [f, order, ci] = open.top();
    open.pop();
    const Cell c{ci % w, ci / w};
    if (f - h(c) > cost[static_cast<std::size_t>(ci)])
      continue;  // a stale entry
    if (done(c)) {
      std::vector<Cell> path;
      for (int i = ci; i != static_cast<int>(idx(from)); i = parent[static_cast<std::size_t>(i)])
        path.push_back({i % w, i / w});
      std::reverse(path.begin(), path.end());
      return path;
    }
    for (auto d : kDirections) {
      const Cell next = neighbour(c, d);
      if (map_->isWall(next))
        continue;
      const int step = (closed && closed(next)) ? closedDoorCost_ : 1;
      const int g = cost[static_cast<std::size_t>(ci)] + step;
      int& known = cost[idx(next)];
      if (known >= 0 && known <= g)
        continue;
      known = g;
      parent[idx(next)] = ci;
      open.emplace(g + h(next), ++counter, static_cast<int>(idx(next)));
    }
  }
  return std::nullopt;
}

std::vector<int> PathPlanner::distances(Cell from) const {
  const int w = map_->width();
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(map_->height());
  std::vector<int> dist(n, -1);
  if (map_->isWall(from))
    return dist;
  std::vector<Cell> frontier{from};
  dist[static_cast<std::size_t>(from.y * w + from.x)] = 0;
  for (std::size_t i = 0; i < frontier.size(); ++i) {
    const Cell c = frontier[i];
    const int dc = dist[static_cast<std::size_t>(c.y * w + c.x)];
    for (auto d : kDirections) {
      const Cell next = neighbour(c, d);
      if (map_->isWall(next))
        continue;
      int& dn = dist[static_cast<std::size_t>(next.y * w + next.x)];
      if (dn >= 0)
        continue;
      dn = dc + 1;
      frontier.push_back(next);
    }
  }
  return dist;
}

}  // namespace knowteam::servicerobots::agent
