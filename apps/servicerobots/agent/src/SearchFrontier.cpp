#include "knowteam/servicerobots/agent/SearchFrontier.hpp"

#include <algorithm>
#include <set>

namespace knowteam::servicerobots::agent {

namespace {
RoomType typeAt(const GridMap& map, Cell c) {
  const Room* room = map.roomAt(c);
  return room ? room->type : RoomType::Floor;
}
}  // namespace

SearchFrontier::SearchFrontier(const GridMap& map) : map_(&map) {
  std::set<Cell> doors;
  for (const auto& d : map.doors())
    doors.insert(d.cell);
  for (int y = 0; y < map.height(); ++y)
    for (int x = 0; x < map.width(); ++x) {
      const Cell c{x, y};
      if (!map.isWall(c) && !doors.count(c))
        candidates_.push_back(c);
    }
  class_.assign(candidates_.size(), 0);
}

void SearchFrontier::setPriorities(const std::map<RoomType, long>& priorities) {
  std::set<long, std::greater<>> weights;
  for (const auto& [type, w] : priorities)
    weights.insert(w);
  const std::vector<long> ordered(weights.begin(), weights.end());
  classes_ = static_cast<int>(ordered.size()) + 1;
  for (std::size_t i = 0; i < candidates_.size(); ++i) {
    const auto it = priorities.find(typeAt(*map_, candidates_[i]));
    class_[i] = it == priorities.end()
                    ? classes_ - 1
                    : static_cast<int>(std::find(ordered.begin(), ordered.end(), it->second) -
                                       ordered.begin());
  }
}

int SearchFrontier::classOf(Cell c) const {
  const auto it = std::lower_bound(candidates_.begin(), candidates_.end(), c, [](Cell a, Cell b) {
    return std::tie(a.y, a.x) < std::tie(b.y, b.x);
  });
  if (it == candidates_.end() || *it != c)
    return classes_ - 1;
  return class_[static_cast<std::size_t>(it - candidates_.begin())];
}

bool SearchFrontier::unexplored(const WorldModel& model, Cell c) const {
  const auto seen = model.lastSeen(c);
  return !seen || *seen < sweepStart_;
}

std::optional<Cell> SearchFrontier::next(const WorldModel& model, const std::vector<int>& distances,
                                         std::uint64_t tick) {
  for (int attempt = 0; attempt < 2; ++attempt) {
    int bestClass = classes_;
    int bestDistance = 0;
    std::optional<Cell> best;
    for (std::size_t i = 0; i < candidates_.size(); ++i) {
      const Cell c = candidates_[i];
      const int d = distances[static_cast<std::size_t>(c.y * map_->width() + c.x)];
      if (d < 0 || class_[i] > bestClass || !unexplored(model, c))
        continue;
      if (class_[i] < bestClass || d < bestDistance) {
        bestClass = class_[i];
        bestDistance = d;
        best = c;
      }
    }
    if (best)
      return best;
    sweepStart_ = tick + 1;  // everything seen: sweep again, looking at cells seen before now
  }
  return std::nullopt;
}

}  // namespace knowteam::servicerobots::agent
