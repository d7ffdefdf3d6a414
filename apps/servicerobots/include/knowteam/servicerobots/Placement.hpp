#pragma once

#include <optional>
#include <vector>

#include "knowteam/servicerobots/Random.hpp"
#include "knowteam/servicerobots/World.hpp"

namespace knowteam::servicerobots {

// Where the simulated humans leave cups and want them (thesis §12.2): a kitchen cell with
// probability `kitchen`, an office cell with `office`, any other cell otherwise.
enum class Area { Kitchen, Office, Elsewhere };

const char* toString(Area area);  // "kitchen", "office", "elsewhere"

struct AreaWeights {
  double kitchen = 0.3;
  double office = 0.5;
};

struct Placement {
  Cell cell;
  Area area = Area::Elsewhere;
};

class PlacementDistribution {
 public:
  PlacementDistribution(const GridMap& map, AreaWeights weights = {});

  // Draws the area, then uniformly a cell of it that can hold a cup now (World::holdsCup, no
  // agent on it). An area without such a cell falls back to elsewhere; nullopt when no cell at all
  // can take a cup.
  std::optional<Placement> draw(const World& world, Random& random) const;

  const std::vector<Cell>& cells(Area area) const;

 private:
  AreaWeights weights_;
  std::vector<Cell> kitchen_, office_, elsewhere_;
};

}  // namespace knowteam::servicerobots
