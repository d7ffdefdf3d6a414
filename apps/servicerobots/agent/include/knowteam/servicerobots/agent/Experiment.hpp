#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "knowteam/servicerobots/agent/KnowledgeConfig.hpp"
#include "knowteam/servicerobots/agent/LocationKnowledge.hpp"

namespace knowteam::engine::model {
class Model;
}

namespace knowteam::servicerobots::agent {

// What the department's people teach in the configurations with human knowledge (thesis §12.2:
// "look for cups in the offices" before sweeping the department). Its weight is above any
// ConceptNet path score (those are in hundredths), so offices come before the kitchen.
inline constexpr const char* kDefaultLesson = "likely(workroom, 100000).";

struct ExperimentOptions {
  KnowledgeConfig config = KnowledgeConfig::Sensors;
  std::size_t tasks = 100;  // completed tasks to record
  std::uint64_t seed = 1;
  int robots = 3;
  std::filesystem::path map;      // a Tiled map, e.g. ../shared/maps/department/Department.tmx
  std::filesystem::path objects;  // empty: Objects.conf next to the map
  std::vector<CommonsenseLocation> commonsense;  // used by the configurations with commonsense
  std::string lesson = kDefaultLesson;           // sent once by the department at the start
  std::uint64_t maxTicks = 0;                    // bound on the run; 0: 30 simulated min per task
};

// One completed transport task.
struct TaskRecord {
  int taskId = 0;
  KnowledgeConfig config = KnowledgeConfig::Sensors;
  double seconds = 0.0;  // on the simulated clock, from the task being given to its put-down
  int robot = 0;
};

struct ExperimentResult {
  std::vector<TaskRecord> tasks;
  std::uint64_t ticks = 0;
  std::uint64_t speechActs = 0;  // requests carried: Commands, Informs, Queries
  double wallSeconds = 0.0;
  bool hitTickLimit = false;
};

struct Summary {
  std::size_t count = 0;
  double mean = 0.0;
  double sd = 0.0;  // sample standard deviation
};

// The experiment of thesis §12.2 in one process: the simulator stepped tick by tick on a
// SimulatedClock (as fast as the machine goes), `robots` RobotAgents spawned on random cells,
// the humans keeping one task open per robot. The department (human 0) teaches the lesson by
// Inform and gives each task to an idle robot (in id order) by Command; in configuration shared
// the robots' Informs of sightings and Queries reach their teammates within the tick. Every
// speech act travels as its Cap'n Proto bytes through the robots' dialogue managers, in a fixed
// order, so the run stays deterministic.
// Same options, same records. `progress` is called after each completed task.
ExperimentResult runExperiment(const ExperimentOptions& options, const engine::model::Model& plans,
                               const std::function<void(std::size_t)>& progress = {});

Summary summarise(const std::vector<TaskRecord>& tasks);
// "task,config,seconds,robot" and one line per task.
void writeCsv(std::ostream& out, const std::vector<TaskRecord>& tasks);

}  // namespace knowteam::servicerobots::agent
