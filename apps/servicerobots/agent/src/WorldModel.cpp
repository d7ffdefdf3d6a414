#include "knowteam/servicerobots/agent/WorldModel.hpp"

#include <cstdio>
#include <iterator>
#include <string>

namespace knowteam::servicerobots::agent {

namespace {
constexpr std::size_t kPerceptionHistory = 30;  // one second at 30 Hz
constexpr std::size_t kSpeechActHistory = 64;
constexpr std::size_t kTaskHistory = 16;
}  // namespace

std::string sightingText(const Sighting& s) {
  if (!s.cell)
    return "gone(" + std::to_string(s.cupId) + ").";
  return "cupAt(" + std::to_string(s.cupId) + "," + toString(s.colour) + "," +
         std::to_string(s.cell->x) + "," + std::to_string(s.cell->y) + ").";
}

std::optional<Sighting> parseSighting(std::string_view text) {
  const std::string t(text);
  int id = 0, x = 0, y = 0, used = 0;
  char colour[16] = {};
  if (std::sscanf(t.c_str(), "cupAt(%d,%15[a-z],%d,%d).%n", &id, colour, &x, &y, &used) == 4 &&
      static_cast<std::size_t>(used) == t.size()) {
    const auto c = parseCupColour(colour);
    if (!c)
      return std::nullopt;
    return Sighting{id, *c, Cell{x, y}};
  }
  if (std::sscanf(t.c_str(), "gone(%d).%n", &id, &used) == 1 &&
      static_cast<std::size_t>(used) == t.size())
    return Sighting{id, CupColour::Blue, std::nullopt};
  return std::nullopt;
}

WorldModel::WorldModel(const GridMap& map)
    : map_(&map),
      perceptions_(kPerceptionHistory),
      speechActs_(kSpeechActHistory),
      tasks_(kTaskHistory),
      seen_(static_cast<std::size_t>(map.width()) * static_cast<std::size_t>(map.height()), 0) {}

const KnownCup* WorldModel::cup(int id) const {
  const auto it = cups_.find(id);
  return it == cups_.end() ? nullptr : &it->second;
}

bool WorldModel::doorClosed(Cell c) const {
  const auto it = doors_.find(c);
  return it != doors_.end() && !it->second.second;
}

std::optional<int> WorldModel::doorAt(Cell c) const {
  const auto it = doors_.find(c);
  if (it == doors_.end())
    return std::nullopt;
  return it->second.first;
}

void WorldModel::setDoor(int id, Cell c, bool open) {
  doors_[c] = {id, open};
}

std::optional<std::uint64_t> WorldModel::lastSeen(Cell c) const {
  if (!map_->inside(c) || seen_[index(c)] == 0)
    return std::nullopt;
  return seen_[index(c)] - 1;
}

std::vector<Sighting> WorldModel::addPerception(TimePoint time, std::uint64_t tick,
                                                Perception perception) {
  perceptions_.add(time, std::move(perception));
  const Perception& p = perceptions_.at(0).value;
  std::vector<Sighting> changes;
  position_ = p.position;
  // A cup this robot picked up is no longer anywhere it could be found.
  if (p.carrying && (!carrying_ || *carrying_ != *p.carrying)) {
    cups_.erase(*p.carrying);
    changes.push_back({*p.carrying, CupColour::Blue, std::nullopt});
  }
  carrying_ = p.carrying;
  for (const Cell c : p.visibleCells)
    if (map_->inside(c))
      seen_[index(c)] = tick + 1;
  for (const auto& d : p.doors)
    doors_[d.cell] = {d.id, d.open};
  // Cups believed on a cell in sight that are not seen there are gone from it.
  for (auto it = cups_.begin(); it != cups_.end();) {
    const KnownCup& k = it->second;
    bool stillThere = false;
    for (const auto& s : p.cups)
      if (s.id == k.id && s.cell == k.cell)
        stillThere = true;
    const bool inSight = map_->inside(k.cell) && seen_[index(k.cell)] == tick + 1;
    if (inSight && !stillThere) {
      changes.push_back({k.id, k.colour, std::nullopt});
      it = cups_.erase(it);
    } else {
      ++it;
    }
  }
  for (const auto& s : p.cups) {
    auto& k = cups_[s.id];
    const bool isNew = k.id == 0 || k.cell != s.cell || k.told;
    k = KnownCup{s.id, s.colour, s.cell, tick, false};
    if (isNew)
      changes.push_back({s.id, s.colour, s.cell});
  }
  // A cup reported gone and then seen again in the same tick is only a move: keep the sighting.
  std::vector<Sighting> out;
  for (const auto& c : changes) {
    bool superseded = false;
    if (!c.cell)
      for (const auto& d : changes)
        if (d.cupId == c.cupId && d.cell)
          superseded = true;
    if (!superseded)
      out.push_back(c);
  }
  return out;
}

void WorldModel::addSpeechAct(TimePoint time, dialogue::SpeechAct act) {
  speechActs_.add(time, std::move(act));
}

void WorldModel::tell(const Sighting& sighting, std::uint64_t tick) {
  if (!sighting.cell) {
    cups_.erase(sighting.cupId);
  } else if (!carrying_ || *carrying_ != sighting.cupId) {
    cups_[sighting.cupId] = KnownCup{sighting.cupId, sighting.colour, *sighting.cell, tick, true};
  }
}

void WorldModel::forgetToldBefore(std::uint64_t tick) {
  for (auto it = cups_.begin(); it != cups_.end();)
    it = it->second.told && it->second.tick < tick ? cups_.erase(it) : std::next(it);
}

void WorldModel::addTask(TimePoint time, TransportTask task) {
  tasks_.add(time, task);
}

}  // namespace knowteam::servicerobots::agent
