#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "knowteam/servicerobots/GridMap.hpp"
#include "knowteam/servicerobots/agent/WorldModel.hpp"

namespace knowteam::servicerobots::agent {

// Where to look next for a cup (thesis §12.2): the cells a cup may lie on, in classes by how
// likely the knowledge base says their room type holds cups (highest weight first; room types it
// says nothing about, and cells outside rooms, last). A sweep looks at every cell once: the next
// target is the nearest cell of the best class not seen since the sweep began; when every cell
// has been seen the sweep starts again.
class SearchFrontier {
 public:
  explicit SearchFrontier(const GridMap& map);

  // Room type -> weight, as LocationKnowledge::priorities(); empty: every cell alike.
  void setPriorities(const std::map<RoomType, long>& priorities);
  void restart(std::uint64_t tick) { sweepStart_ = tick; }

  // `distances` as PathPlanner::distances from the robot (-1: unreachable).
  std::optional<Cell> next(const WorldModel& model, const std::vector<int>& distances,
                           std::uint64_t tick);
  // Whether the cell still needs a look in this sweep.
  bool unexplored(const WorldModel& model, Cell c) const;
  // 0 is the most likely class.
  int classOf(Cell c) const;
  int classes() const { return classes_; }

 private:
  const GridMap* map_;
  std::vector<Cell> candidates_;
  std::vector<int> class_;  // per candidate
  int classes_ = 1;
  std::uint64_t sweepStart_ = 0;
};

}  // namespace knowteam::servicerobots::agent
