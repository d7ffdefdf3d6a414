#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "knowteam/core/Clock.hpp"
#include "knowteam/dialogue/SpeechAct.hpp"
#include "knowteam/servicerobots/Event.hpp"
#include "knowteam/servicerobots/Perception.hpp"
#include "knowteam/servicerobots/agent/KnowledgeConfig.hpp"
#include "knowteam/servicerobots/agent/LocationKnowledge.hpp"
#include "knowteam/servicerobots/agent/PathPlanner.hpp"
#include "knowteam/servicerobots/agent/SearchFrontier.hpp"
#include "knowteam/servicerobots/agent/WorldModel.hpp"

namespace knowteam::engine {
class Engine;
namespace model {
class Model;
}
}  // namespace knowteam::engine

namespace knowteam::servicerobots::agent {

// The plans shipped with the agent (apps/servicerobots/agent/plans).
std::filesystem::path defaultPlansDir();
// Loads the ALICA program; InputError listing every diagnostic (file, element) when it is broken.
std::unique_ptr<engine::model::Model> loadTransportPlans(
    const std::filesystem::path& dir = defaultPlansDir());

struct RobotAgentOptions {
  int robotId = 1;
  KnowledgeConfig config = KnowledgeConfig::Sensors;
  std::vector<CommonsenseLocation> commonsense;  // taken when the configuration uses commonsense
  std::vector<int> teammates;                    // who hears its Informs (configuration shared)
};

// One service robot (thesis §5.2): a world model of information buffers, a knowledge base saying
// where cups are likely, and an ALICA engine in step mode running ServeMaster -> Serve ->
// Transport, whose behaviours decide the robot's action for the tick. Call step() once per
// simulator tick, after the clock shows the tick's time. Belongs to one thread.
class RobotAgent {
 public:
  RobotAgent(const GridMap& map, const engine::model::Model& plans, Clock& clock,
             RobotAgentOptions options);
  ~RobotAgent();
  RobotAgent(const RobotAgent&) = delete;
  RobotAgent& operator=(const RobotAgent&) = delete;

  int id() const { return options_.robotId; }
  KnowledgeConfig config() const { return options_.config; }

  // Integrates the perception, runs one engine iteration; the action to send, if any.
  std::optional<Action> step(std::uint64_t tick, const Perception& perception);
  // A human's transport task for this robot (the Command of the department's dispatcher).
  void assign(const TransportTask& task);
  // CommandDone of its own commands, TaskCompleted, Taught (taken when the configuration uses
  // teaching); other events are ignored.
  void onEvent(const Event& event);
  // A teammate's speech act (Informs of cup sightings).
  void receive(const dialogue::SpeechAct& act);
  // Informs to send since the last take.
  std::vector<dialogue::SpeechAct> takeOutbox();

  bool idle() const { return !task_ || taskDone_; }
  const std::optional<TransportTask>& task() const { return task_; }
  const WorldModel& worldModel() const { return model_; }
  const LocationKnowledge& knowledge() const { return knowledge_; }
  const SearchFrontier& frontier() const { return frontier_; }
  // Where the current task's first search went, and the search's current target.
  std::optional<Cell> firstSearchTarget() const { return firstSearchTarget_; }
  std::optional<Cell> searchTarget() const { return searchTarget_; }
  std::optional<int> targetCup() const { return targetCup_; }
  // How often Search started (for the current and all earlier tasks).
  std::size_t searchesStarted() const { return searches_; }
  // The behaviour now running: "WaitForTask", "Search", "Move cup", "Manipulate pickup", ...
  const std::string& activity() const { return activity_; }
  // The innermost plan state, from the engine's snapshot (for monitors and tests).
  std::string planState() const;
  std::size_t teachingErrors() const { return teachingErrors_; }

  // --- for the behaviours and conditions (TransportBehaviours.cpp) ---------------------------
  void setActivity(std::string activity) { activity_ = std::move(activity); }
  void beginSearch();
  void searchStep();
  void moveStep(bool toCup);
  void pickUpStep();
  void putDownStep();
  bool hasTask() const { return task_ && !taskDone_; }
  bool taskDone() const { return taskDone_; }
  bool cupFound() const { return targetCup_.has_value(); }
  bool cupLost() const { return !targetCup_ && !model_.carrying(); }
  bool cupInReach() const;
  bool holdingCup() const { return model_.carrying().has_value(); }
  bool atDestination() const;
  bool awayFromDestination() const { return model_.carrying() && !atDestination(); }
  bool cupDropped() const { return !model_.carrying() && !taskDone_; }

 private:
  void goTo(Cell goal, bool withinReachGoal);
  std::optional<int> nearestKnownCup() const;

  RobotAgentOptions options_;
  Clock& clock_;
  const GridMap& map_;
  WorldModel model_;
  LocationKnowledge knowledge_;
  SearchFrontier frontier_;
  PathPlanner planner_;
  std::unique_ptr<engine::Engine> engine_;

  std::uint64_t tick_ = 0;
  std::optional<TransportTask> task_;
  bool taskDone_ = false;
  std::optional<int> targetCup_;
  std::optional<Cell> searchTarget_, firstSearchTarget_;
  std::size_t searches_ = 0;
  std::optional<Cell> goal_;
  std::vector<Cell> path_;
  std::optional<Action> pending_;
  std::uint64_t retryAt_ = 0;
  std::string activity_;
  std::vector<dialogue::SpeechAct> outbox_;
  std::uint64_t nextActId_ = 1;
  std::size_t teachingErrors_ = 0;
};

}  // namespace knowteam::servicerobots::agent
