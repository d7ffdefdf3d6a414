#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "knowteam/servicerobots/GridMap.hpp"

namespace knowteam::kb {
class KnowledgeBase;
}
namespace knowteam::commonsense {
class ConceptStore;
}

namespace knowteam::servicerobots::agent {

// A room concept where ConceptNet says cups are (thesis Algorithm 2), with its path's score.
struct CommonsenseLocation {
  std::string name;  // the concept's display text: "kitchen", "office", ...
  double weight = 1.0;
};

// Algorithm 2 on the store for object type "cup" and location type "room".
std::vector<CommonsenseLocation> typicalCupLocations(commonsense::ConceptStore& store);

// Where a robot's knowledge base says cups are likely, by room type of the map (thesis §12.2):
// a clingo knowledge base holding the map's room types, ConceptNet's typical locations as
//   cs_atLocation(cup, "kitchen", W).                  (section commonsense)
// and what people teach in the vocabulary
//   likely(workroom, W).   -likely(kitchen).           (sections taught1, taught2, ...)
// with W an integer weight and the room types named as Rooms.tsx names them (tileTypeName).
// A room type's priority is the largest W of likely(T, W) unless -likely(T) holds.
class LocationKnowledge {
 public:
  explicit LocationKnowledge(const GridMap& map);
  ~LocationKnowledge();
  LocationKnowledge(const LocationKnowledge&) = delete;
  LocationKnowledge& operator=(const LocationKnowledge&) = delete;

  void addCommonsense(const std::vector<CommonsenseLocation>& locations);
  // Rules a person teaches. Throws InputError with clingo's message (naming `origin`) for text
  // that does not parse; the knowledge is then as it was.
  void teach(const std::string& asp, const std::string& origin = "<human>");

  // The knowledge base, for the robot's DialogueManager: what people teach reaches it as Informs
  // (sections of the manager's own); refresh() then recomputes the priorities.
  kb::KnowledgeBase& kb() { return *kb_; }
  void refresh() { update(); }

  // Room type -> weight (> 0) of every likely room type; empty: no prior.
  const std::map<RoomType, long>& priorities() const { return priorities_; }
  std::size_t lessons() const { return lessons_; }

 private:
  void update();

  std::unique_ptr<kb::KnowledgeBase> kb_;
  std::map<RoomType, long> priorities_;
  std::size_t lessons_ = 0;
  std::size_t version_ = 0;
  bool commonsenseAdded_ = false;
};

}  // namespace knowteam::servicerobots::agent
