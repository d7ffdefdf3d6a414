#include "knowteam/servicerobots/agent/LocationKnowledge.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "knowteam/commonsense/ConceptUri.hpp"
#include "knowteam/commonsense/TypicalLocationSearch.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"

namespace knowteam::servicerobots::agent {

namespace {

constexpr RoomType kAllTypes[] = {RoomType::Floor,       RoomType::Office,     RoomType::Bathroom,
                                  RoomType::UtilityRoom, RoomType::Kitchen,    RoomType::Reception,
                                  RoomType::Conference,  RoomType::ServerRoom, RoomType::Storeroom,
                                  RoomType::Workshop};

// The ConceptNet concepts that name each room type of the department map.
const std::vector<std::pair<const char*, RoomType>>& conceptNames() {
  static const std::vector<std::pair<const char*, RoomType>> names = {
      {"kitchen", RoomType::Kitchen},
      {"office", RoomType::Office},
      {"workroom", RoomType::Office},
      {"study", RoomType::Office},
      {"bathroom", RoomType::Bathroom},
      {"restroom", RoomType::Bathroom},
      {"toilet", RoomType::Bathroom},
      {"utility_room", RoomType::UtilityRoom},
      {"reception", RoomType::Reception},
      {"lobby", RoomType::Reception},
      {"conference_room", RoomType::Conference},
      {"meeting_room", RoomType::Conference},
      {"server_room", RoomType::ServerRoom},
      {"storeroom", RoomType::Storeroom},
      {"storage_room", RoomType::Storeroom},
      {"workshop", RoomType::Workshop},
      {"hall", RoomType::Floor},
      {"hallway", RoomType::Floor},
      {"corridor", RoomType::Floor}};
  return names;
}

std::string baseProgram(const GridMap& map) {
  std::set<RoomType> present;
  for (const auto& r : map.rooms())
    present.insert(r.type);
  std::ostringstream p;
  for (auto t : present)
    p << "mapRoom(" << tileTypeName(t) << ").\n";
  for (const auto& [word, type] : conceptNames())
    p << "names(" << tileTypeName(type) << ",\"" << word << "\").\n";
  return p.str();
}

}  // namespace

std::vector<CommonsenseLocation> typicalCupLocations(commonsense::ConceptStore& store) {
  commonsense::TypicalLocationSearch search(store);
  std::vector<CommonsenseLocation> out;
  for (const auto& f : search.run("cup", "room"))
    out.push_back({commonsense::displayText(f.uri), f.score()});
  return out;
}

LocationKnowledge::LocationKnowledge(const GridMap& map)
    : kb_(std::make_unique<kb::KnowledgeBase>()) {
  kb_->add("base", {}, baseProgram(map), "<map>");
  kb_->ground("base");
  update();
}

LocationKnowledge::~LocationKnowledge() = default;

void LocationKnowledge::addCommonsense(const std::vector<CommonsenseLocation>& locations) {
  if (commonsenseAdded_ || locations.empty())
    return;
  std::ostringstream p;
  for (const auto& l : locations) {
    std::string name = l.name;
    for (auto& ch : name)
      if (ch == ' ')
        ch = '_';
    // Weights as integers (clingo has no reals): the path score in hundredths, at least 1.
    const long w = std::max(1L, std::lround(l.weight * 100.0));
    p << "cs_atLocation(cup,\"" << name << "\"," << w << ").\n";
  }
  p << "likely(T,W) :- cs_atLocation(cup,C,W), names(T,C), mapRoom(T).\n";
  kb_->add("commonsense", {}, p.str(), "<conceptnet>");
  kb_->ground("commonsense");
  commonsenseAdded_ = true;
  update();
}

void LocationKnowledge::teach(const std::string& asp, const std::string& origin) {
  const std::string section = "taught" + std::to_string(lessons_ + 1);
  kb_->add(section, {}, asp, origin);  // throws InputError and changes nothing on bad text
  kb_->ground(section);
  ++lessons_;
  update();
}

// clingo grounds a rule with the atoms known at that moment, and an atom defined in one step
// cannot be defined again in a later one: each update grounds the priority rule anew, under a
// name of its own, over every likely/1 and -likely/1 known by then.
void LocationKnowledge::update() {
  ++version_;
  const std::string section = "priority" + std::to_string(version_);
  const std::string name = "searchPriority" + std::to_string(version_);
  kb_->add(section, {}, name + "(T,W) :- likely(T,W), mapRoom(T), not -likely(T).\n", "<agent>");
  kb_->ground(section);
  const auto result = kb_->solve(1);
  priorities_.clear();
  if (result.models.empty())
    return;
  for (const auto& s : result.models.front().symbols) {
    if (s.type() != Clingo::SymbolType::Function || s.name() != name || s.arguments().size() != 2 ||
        s.arguments()[1].type() != Clingo::SymbolType::Number)
      continue;
    const std::string type = s.arguments()[0].name();
    for (auto t : kAllTypes)
      if (type == tileTypeName(t)) {
        auto& w = priorities_[t];
        w = std::max<long>(w, s.arguments()[1].number());  // the largest weight of a type
      }
  }
}

}  // namespace knowteam::servicerobots::agent
