#include "knowteam/servicerobots/Placement.hpp"

namespace knowteam::servicerobots {

namespace {
constexpr int kQuickDraws = 8;
}

const char* toString(Area area) {
  switch (area) {
    case Area::Kitchen:
      return "kitchen";
    case Area::Office:
      return "office";
    case Area::Elsewhere:
      return "elsewhere";
  }
  return "?";
}

PlacementDistribution::PlacementDistribution(const GridMap& map, AreaWeights weights)
    : weights_(weights) {
  for (int y = 0; y < map.height(); ++y)
    for (int x = 0; x < map.width(); ++x) {
      const Cell c{x, y};
      if (map.isWall(c))
        continue;
      const Room* room = map.roomAt(c);
      if (room && room->type == RoomType::Kitchen)
        kitchen_.push_back(c);
      else if (room && room->type == RoomType::Office)
        office_.push_back(c);
      else
        elsewhere_.push_back(c);
    }
}

const std::vector<Cell>& PlacementDistribution::cells(Area area) const {
  switch (area) {
    case Area::Kitchen:
      return kitchen_;
    case Area::Office:
      return office_;
    case Area::Elsewhere:
      break;
  }
  return elsewhere_;
}

std::optional<Placement> PlacementDistribution::draw(const World& world, Random& random) const {
  const double u = random.unit();
  Area area = u < weights_.kitchen                     ? Area::Kitchen
              : u < weights_.kitchen + weights_.office ? Area::Office
                                                       : Area::Elsewhere;
  auto usable = [&](Cell c) { return world.holdsCup(c) && !world.agentAt(c); };
  for (int pass = 0; pass < 2; ++pass, area = Area::Elsewhere) {
    const auto& from = cells(area);
    if (from.empty())
      continue;
    // Mostly the first few draws hit a usable cell; a crowded area is then searched in full so
    // that the area's share stays what the weights say.
    for (int attempt = 0; attempt < kQuickDraws; ++attempt) {
      const Cell c = from[random.below(from.size())];
      if (usable(c))
        return Placement{c, area};
    }
    std::vector<Cell> free;
    for (Cell c : from)
      if (usable(c))
        free.push_back(c);
    if (!free.empty())
      return Placement{free[random.below(free.size())], area};
  }
  return std::nullopt;
}

}  // namespace knowteam::servicerobots
