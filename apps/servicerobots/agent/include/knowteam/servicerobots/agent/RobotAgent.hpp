#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "knowteam/core/Clock.hpp"
#include "knowteam/dialogue/AccessPolicy.hpp"
#include "knowteam/dialogue/BeliefStore.hpp"
#include "knowteam/dialogue/DialogueManager.hpp"
#include "knowteam/dialogue/SpeechAct.hpp"
#include "knowteam/dialogue/TaskQueue.hpp"
#include "knowteam/servicerobots/Event.hpp"
#include "knowteam/servicerobots/Perception.hpp"
#include "knowteam/servicerobots/agent/KnowledgeConfig.hpp"
#include "knowteam/servicerobots/agent/LocationKnowledge.hpp"
#include "knowteam/servicerobots/agent/PathPlanner.hpp"
#include "knowteam/servicerobots/agent/SearchFrontier.hpp"
#include "knowteam/servicerobots/agent/WorldModel.hpp"

namespace knowteam::engine {
class Engine;
class TeamChannel;
namespace model {
class Model;
}
}  // namespace knowteam::engine

namespace knowteam::servicerobots::agent {

// The ALICA program the agents run (ServeMaster -> Serve -> Transport), compiled into the
// library from apps/servicerobots/agent/plans: no path to find at run time.
std::unique_ptr<engine::model::Model> loadTransportPlans();
// The same from a folder of plan files (e.g. an edited copy). InputError naming the folder when
// it does not exist or holds no plan files, and listing every diagnostic (file, element) when
// the program is broken.
std::unique_ptr<engine::model::Model> loadTransportPlans(const std::filesystem::path& dir);

struct RobotAgentOptions {
  int robotId = 1;
  KnowledgeConfig config = KnowledgeConfig::Sensors;
  std::vector<CommonsenseLocation> commonsense;  // taken when the configuration uses commonsense
  std::vector<int> teammates;                    // who hears its Informs (configuration shared)
  // Humans who may teach it (Inform rules) and give it tasks (Command); 0: the department.
  std::vector<int> teachers = {0};
  // How long a teammate's sighting counts (BeliefStore ageing), on the simulator's clock.
  Duration sightingMaxAge = std::chrono::seconds(60);
  // Where its engine publishes AgentAnnouncement and EngineInfo (role, plan, state, task) for
  // monitors such as the Studio's; null: nowhere (the experiment). Must outlive the robot.
  engine::TeamChannel* teamChannel = nullptr;
  // Live, with identity files: its own speech-act id (default robotAgentId(robotId)), and more
  // teammates and teachers by id (beside robotAgentId(teammates), humanAgentId(teachers)).
  std::optional<AgentId> selfId;
  std::vector<AgentId> teammateIds;
  std::vector<AgentId> teacherIds;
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
  // Who it is in dialogues.
  AgentId dialogueId() const;
  KnowledgeConfig config() const { return options_.config; }

  // Integrates the perception, runs one engine iteration; the action to send, if any.
  std::optional<Action> step(std::uint64_t tick, const Perception& perception);
  // Gives it a transport task directly, bypassing the dialogue (tests, hand driving); the
  // department's tasks arrive as Commands through receive().
  void assign(const TransportTask& task);
  // CommandDone of its own commands and TaskCompleted; other events are ignored (people teach
  // by Inform, through receive()).
  void onEvent(const Event& event);
  // A speech act from `from` (whose identity the transport proved), on the thread that steps:
  //  - Command of a transport task: checked, queued by the DialogueManager, acknowledged; the
  //    robot takes it when idle;
  //  - Inform of cup sightings (cupAt/4, gone/1) from a teammate: checked against the access
  //    policy, merged into the BeliefStore and, when fresher than what it saw itself, into the
  //    world model;
  //  - Inform of other rules: taught through the DialogueManager (teachers only; in the
  //    configurations with teaching it changes where the search starts);
  //  - Query for seen/5: answered through the DialogueManager with its own sightings (as the
  //    temporary rules of an extension query); other Queries on its knowledge base;
  //  - a reply (an Answer to its own Query): merged as sightings told by the teammate.
  // Returns the reply to send back, nullopt for replies.
  std::optional<dialogue::SpeechAct> receive(const dialogue::SpeechAct& act,
                                             const dialogue::Peer& from);
  // Speech acts to send since the last take: Informs of its sightings and Queries to teammates
  // (configuration shared).
  std::vector<dialogue::SpeechAct> takeOutbox();

  bool idle() const { return (!task_ || taskDone_) && tasks_.size() == 0; }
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
  // Informs and Commands its DialogueManager or access policy refused.
  std::size_t teachingErrors() const { return teachingErrors_; }
  std::size_t queuedTasks() const { return tasks_.size(); }
  const dialogue::BeliefStore& beliefs() const { return beliefs_; }
  const dialogue::DialogueManager& dialogueManager() const { return manager_; }
  // On the simulator's clock: tick * period.
  TimePoint timeOfTick(std::uint64_t tick) const;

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
  dialogue::SpeechAct newAct(std::vector<AgentId> to, dialogue::Performative performative,
                             dialogue::Content content);
  std::optional<dialogue::SpeechAct> shareSightings(const dialogue::SpeechAct& act,
                                                    const dialogue::Peer& from);
  dialogue::SpeechAct answerSightingQuery(const dialogue::SpeechAct& act,
                                          const dialogue::Peer& from);
  void mergeTold(const Sighting& sighting, std::uint64_t tick, AgentId source);
  void takeQueuedTask();
  void askTeammates();

  RobotAgentOptions options_;
  Clock& clock_;
  const GridMap& map_;
  WorldModel model_;
  LocationKnowledge knowledge_;
  dialogue::TaskQueue tasks_;
  dialogue::DialogueManager manager_;
  dialogue::AccessPolicy policy_;
  dialogue::BeliefStore beliefs_;
  std::vector<std::uint64_t> openQueries_;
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
