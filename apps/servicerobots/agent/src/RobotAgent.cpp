#include "knowteam/servicerobots/agent/RobotAgent.hpp"

#include <cstdlib>

#include "TransportBehaviours.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/engine/io/PlanLoader.hpp"
#include "knowteam/engine/runtime/Engine.hpp"

namespace knowteam::servicerobots::agent {

namespace {
constexpr std::uint64_t kPutDownRetryTicks = 5;

std::optional<Direction> directionTo(Cell from, Cell to) {
  if (to.x == from.x && to.y == from.y - 1)
    return Direction::Up;
  if (to.x == from.x && to.y == from.y + 1)
    return Direction::Down;
  if (to.y == from.y && to.x == from.x - 1)
    return Direction::Left;
  if (to.y == from.y && to.x == from.x + 1)
    return Direction::Right;
  return std::nullopt;
}
}  // namespace

std::filesystem::path defaultPlansDir() {
  return KNOWTEAM_SRSIM_PLANS_DIR;
}

std::unique_ptr<engine::model::Model> loadTransportPlans(const std::filesystem::path& dir) {
  auto result = engine::io::PlanLoader().load({dir});
  if (!result.ok()) {
    std::string text = "the transport plans in " + dir.string() + " do not load:";
    for (const auto& d : result.diagnostics)
      if (d.isError())
        text += "\n  " + d.toString();
    throw InputError(text);
  }
  return std::move(result.model);
}

RobotAgent::RobotAgent(const GridMap& map, const engine::model::Model& plans, Clock& clock,
                       RobotAgentOptions options)
    : options_(std::move(options)),
      clock_(clock),
      map_(map),
      model_(map),
      knowledge_(map),
      frontier_(map),
      planner_(map) {
  if (usesCommonsense(options_.config))
    knowledge_.addCommonsense(options_.commonsense);
  frontier_.setPriorities(knowledge_.priorities());
  auto registry = engine::ImplementationRegistry::withStandardLibrary();
  addTransportImplementations(registry, *this);
  engine::EngineOptions eo;
  eo.agent = AgentId(static_cast<std::uint64_t>(options_.robotId));
  eo.agentName = "robot" + std::to_string(options_.robotId);
  eo.masterPlan = "ServeMaster";
  eo.threading = engine::BehaviourThreading::Inline;
  engine_ = std::make_unique<engine::Engine>(plans, registry, clock_, eo);
}

RobotAgent::~RobotAgent() = default;

std::string RobotAgent::planState() const {
  const auto snap = engine_->snapshot();
  if (!snap.root)
    return {};
  const engine::NodeSnapshot* node = &*snap.root;
  std::string state = node->stateName;
  for (;;) {
    const engine::NodeSnapshot* child = nullptr;
    for (const auto& c : node->children)
      if (!c.behaviour)
        child = &c;
    if (!child)
      return state;
    node = child;
    if (!node->stateName.empty())
      state = node->stateName;
  }
}

std::optional<Action> RobotAgent::step(std::uint64_t tick, const Perception& perception) {
  tick_ = tick;
  const auto changes = model_.addPerception(clock_.now(), tick, perception);
  if (usesSharing(options_.config) && !changes.empty() && !options_.teammates.empty()) {
    dialogue::SpeechAct act;
    act.id = nextActId_++;
    act.sender = AgentId(static_cast<std::uint64_t>(options_.robotId));
    for (int t : options_.teammates)
      act.receivers.push_back(AgentId(static_cast<std::uint64_t>(t)));
    act.performative = dialogue::Performative::Inform;
    std::string text;
    for (const auto& c : changes)
      text += sightingText(c) + "\n";
    act.content = dialogue::Program{std::move(text), false};
    outbox_.push_back(std::move(act));
  }
  if (targetCup_ && !model_.cup(*targetCup_))
    targetCup_.reset();  // the cup aimed at is not where it was: lost
  pending_.reset();
  engine_->step();
  return pending_;
}

void RobotAgent::assign(const TransportTask& task) {
  model_.addTask(clock_.now(), task);
  task_ = task;
  taskDone_ = false;
  targetCup_.reset();
  searchTarget_.reset();
  firstSearchTarget_.reset();
  goal_.reset();
  path_.clear();
}

void RobotAgent::onEvent(const Event& event) {
  if (const auto* done = std::get_if<CommandDone>(&event.body)) {
    if (done->agentId != options_.robotId || done->accepted)
      return;
    path_.clear();  // replan: the world is not as believed
    goal_.reset();
    if (done->command.rfind("pickup", 0) == 0 && targetCup_) {
      model_.forgetCup(*targetCup_);
      targetCup_.reset();
    }
    if (done->command.rfind("putdown", 0) == 0)
      retryAt_ = tick_ + kPutDownRetryTicks;
  } else if (const auto* completed = std::get_if<TaskCompleted>(&event.body)) {
    if (task_ && completed->taskId == task_->id)
      taskDone_ = true;
  } else if (const auto* taught = std::get_if<Taught>(&event.body)) {
    if (!usesTeaching(options_.config))
      return;
    try {
      knowledge_.teach(taught->asp, "human " + std::to_string(taught->humanId));
      frontier_.setPriorities(knowledge_.priorities());
    } catch (const InputError&) {
      ++teachingErrors_;  // a lesson that does not parse changes nothing
    }
  }
}

void RobotAgent::receive(const dialogue::SpeechAct& act) {
  model_.addSpeechAct(clock_.now(), tick_, act);
  if (targetCup_ && !model_.cup(*targetCup_))
    targetCup_.reset();
}

std::vector<dialogue::SpeechAct> RobotAgent::takeOutbox() {
  std::vector<dialogue::SpeechAct> out;
  out.swap(outbox_);
  return out;
}

bool RobotAgent::cupInReach() const {
  if (!targetCup_)
    return false;
  const KnownCup* cup = model_.cup(*targetCup_);
  return cup && withinReach(model_.position(), cup->cell);
}

bool RobotAgent::atDestination() const {
  return task_ && model_.carrying() && withinReach(model_.position(), task_->destination);
}

std::optional<int> RobotAgent::nearestKnownCup() const {
  if (!task_)
    return std::nullopt;
  std::optional<int> best;
  int bestDistance = 0;
  const Cell at = model_.position();
  for (const auto& [id, cup] : model_.cups()) {
    if (cup.colour != task_->colour || cup.cell == task_->destination)
      continue;
    const int d = std::abs(cup.cell.x - at.x) + std::abs(cup.cell.y - at.y);
    if (!best || d < bestDistance) {
      best = id;
      bestDistance = d;
    }
  }
  return best;
}

void RobotAgent::beginSearch() {
  ++searches_;
  targetCup_.reset();
  searchTarget_.reset();
  goal_.reset();
  path_.clear();
  frontier_.restart(tick_);
}

void RobotAgent::searchStep() {
  if (!task_)
    return;
  if (const auto cup = nearestKnownCup()) {
    targetCup_ = cup;  // CupFound: the engine moves on to MoveClose
    return;
  }
  if (!searchTarget_ || !frontier_.unexplored(model_, *searchTarget_)) {
    searchTarget_ = frontier_.next(model_, planner_.distances(model_.position()), tick_);
    if (!firstSearchTarget_)
      firstSearchTarget_ = searchTarget_;
  }
  if (searchTarget_)
    goTo(*searchTarget_, false);
}

void RobotAgent::moveStep(bool toCup) {
  if (toCup) {
    if (!targetCup_)
      return;
    if (const KnownCup* cup = model_.cup(*targetCup_))
      goTo(cup->cell, true);
  } else if (task_) {
    goTo(task_->destination, true);
  }
}

void RobotAgent::pickUpStep() {
  if (targetCup_ && !model_.carrying())
    pending_ = Action::pickUp(*targetCup_);
}

void RobotAgent::putDownStep() {
  if (task_ && model_.carrying() && tick_ >= retryAt_)
    pending_ = Action::putDown(task_->destination);
}

void RobotAgent::goTo(Cell goal, bool withinReachGoal) {
  const Cell at = model_.position();
  while (!path_.empty() && path_.front() == at)
    path_.erase(path_.begin());
  const bool offPath = !path_.empty() && !directionTo(at, path_.front());
  if (!goal_ || *goal_ != goal || offPath || path_.empty()) {
    goal_ = goal;
    const auto planned =
        planner_.plan(at, goal, withinReachGoal, [this](Cell c) { return model_.doorClosed(c); });
    path_ = planned ? *planned : std::vector<Cell>{};
  }
  if (path_.empty())
    return;
  const Cell next = path_.front();
  if (model_.doorClosed(next)) {
    if (const auto door = model_.doorAt(next)) {
      pending_ = Action::open(*door);
      return;
    }
  }
  if (const auto d = directionTo(at, next))
    pending_ = Action::move(*d);
}

}  // namespace knowteam::servicerobots::agent
