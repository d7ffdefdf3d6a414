#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "knowteam/core/RingBuffer.hpp"
#include "knowteam/dialogue/SpeechAct.hpp"
#include "knowteam/servicerobots/Event.hpp"
#include "knowteam/servicerobots/Perception.hpp"

namespace knowteam::servicerobots::agent {

// A cup the robot believes lies somewhere: seen by itself or told by a teammate.
struct KnownCup {
  int id = 0;
  CupColour colour = CupColour::Blue;
  Cell cell;
  std::uint64_t tick = 0;  // when it was seen there
  bool told = false;       // from a teammate's Inform, not seen by this robot
};

// What one robot sighted that its teammates may want (thesis §12.2: positions of cups seen).
struct Sighting {
  int cupId = 0;
  CupColour colour = CupColour::Blue;
  std::optional<Cell> cell;  // nullopt: the cup is gone (picked up, or not where it was)
};

// "cupAt(1003,blue,12,5)." or "gone(1003)." — the Inform text of a sighting; parse is its inverse
// (nullopt for text that is no sighting).
std::string sightingText(const Sighting& s);
std::optional<Sighting> parseSighting(std::string_view text);

// The robot's world model (thesis §5.2): information buffers for perceptions, speech acts and
// tasks, newest first and bounded, and what the robot concludes from them: where it is, what it
// carries, which cups lie where, which doors are closed and when it last saw each cell.
class WorldModel {
 public:
  explicit WorldModel(const GridMap& map);

  // Each adds to its buffer and integrates the new entry. Returns what changed about cups, for
  // sharing.
  std::vector<Sighting> addPerception(TimePoint time, std::uint64_t tick, Perception perception);
  void addSpeechAct(TimePoint time, dialogue::SpeechAct act);
  // A sighting a teammate told about (the robot's BeliefStore decided it is the freshest), as of
  // `tick`: the cup lies there (unless this robot carries it), or is gone.
  void tell(const Sighting& sighting, std::uint64_t tick);
  // Forgets told cups last told about before `tick` (ageing); the robot's own sightings stay.
  void forgetToldBefore(std::uint64_t tick);
  void addTask(TimePoint time, TransportTask task);

  const RingBuffer<Perception>& perceptions() const { return perceptions_; }
  const RingBuffer<dialogue::SpeechAct>& speechActs() const { return speechActs_; }
  const RingBuffer<TransportTask>& tasks() const { return tasks_; }

  const GridMap& map() const { return *map_; }
  Cell position() const { return position_; }
  std::optional<int> carrying() const { return carrying_; }
  const std::map<int, KnownCup>& cups() const { return cups_; }
  const KnownCup* cup(int id) const;
  // Forgets a cup (e.g. a pick-up was refused: it is not where it was believed).
  void forgetCup(int id) { cups_.erase(id); }
  bool doorClosed(Cell c) const;
  void setDoor(int id, Cell c, bool open);
  std::optional<int> doorAt(Cell c) const;
  // The tick the cell was last in sight, nullopt: never.
  std::optional<std::uint64_t> lastSeen(Cell c) const;

 private:
  std::size_t index(Cell c) const {
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(map_->width()) +
           static_cast<std::size_t>(c.x);
  }

  const GridMap* map_;
  RingBuffer<Perception> perceptions_;
  RingBuffer<dialogue::SpeechAct> speechActs_;
  RingBuffer<TransportTask> tasks_;
  Cell position_;
  std::optional<int> carrying_;
  std::map<int, KnownCup> cups_;
  std::map<Cell, std::pair<int, bool>> doors_;  // cell -> (id, open)
  std::vector<std::uint64_t> seen_;             // tick + 1; 0: never
};

}  // namespace knowteam::servicerobots::agent
