#include "knowteam/servicerobots/agent/RobotAgent.hpp"

#include <algorithm>
#include <cstdlib>

#include "EmbeddedPlans.hpp"
#include "TransportBehaviours.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/engine/io/PlanLoader.hpp"
#include "knowteam/engine/runtime/Engine.hpp"
#include "knowteam/kb/FilterQuery.hpp"
#include "knowteam/servicerobots/agent/RobotSpeechActs.hpp"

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

// The subject of a sighting belief: the cup (seen/5 and gone/1 about one cup are one subject).
std::string cupSubject(Clingo::Symbol literal) {
  if (literal.type() == Clingo::SymbolType::Function && !literal.arguments().empty())
    return "cup:" + literal.arguments()[0].to_string();
  return literal.to_string();
}

dialogue::AccessPolicy policyOf(const RobotAgentOptions& o) {
  dialogue::AccessPolicy p;
  for (int h : o.teachers)
    p.teachers.insert(humanAgentId(h));
  for (AgentId h : o.teacherIds)
    p.teachers.insert(h);
  for (const auto& s : sharedSightingPredicates())
    p.sharedPredicates.insert(s);
  return p;
}

// A reply of this robot's own (the dialogue manager makes the others).
dialogue::SpeechAct replyTo(const dialogue::SpeechAct& request, AgentId self, std::uint64_t id,
                            dialogue::Content content) {
  dialogue::SpeechAct reply;
  reply.id = id;
  reply.answers = request.id;
  reply.sender = self;
  reply.receivers = {request.sender};
  reply.performative = dialogue::Performative::Inform;
  reply.timeNs = request.timeNs;
  reply.content = std::move(content);
  return reply;
}

std::vector<AgentId> teammatesOf(const RobotAgentOptions& o) {
  std::vector<AgentId> out;
  for (int t : o.teammates)
    out.push_back(robotAgentId(t));
  out.insert(out.end(), o.teammateIds.begin(), o.teammateIds.end());
  return out;
}

}  // namespace

std::unique_ptr<engine::model::Model> loadTransportPlans() {
  return engine::io::PlanLoader()
      .loadTexts(embeddedTransportPlans())
      .takeModel("the transport plans compiled into the agent");
}

std::unique_ptr<engine::model::Model> loadTransportPlans(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw InputError("the transport plans folder " + dir.string() + " does not exist");
  if (engine::io::PlanLoader::findFiles({dir}).empty())
    throw InputError("the transport plans folder " + dir.string() +
                     " holds no plan files (.pml, .beh, .tsk, .cnd, ...)");
  return engine::io::PlanLoader().load({dir}).takeModel("the transport plans in " + dir.string());
}

RobotAgent::RobotAgent(const GridMap& map, const engine::model::Model& plans, Clock& clock,
                       RobotAgentOptions options)
    : options_(std::move(options)),
      clock_(clock),
      map_(map),
      model_(map),
      knowledge_(map),
      manager_(options_.selfId.value_or(robotAgentId(options_.robotId)), knowledge_.kb(),
               policyOf(options_), tasks_, clock),
      policy_(policyOf(options_)),
      beliefs_(options_.sightingMaxAge, cupSubject),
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
  engine::EngineSeams seams;
  seams.teamChannel = options_.teamChannel;
  engine_ = std::make_unique<engine::Engine>(plans, registry, clock_, eo, Logger{}, seams);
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

AgentId RobotAgent::dialogueId() const {
  return options_.selfId.value_or(robotAgentId(options_.robotId));
}

TimePoint RobotAgent::timeOfTick(std::uint64_t tick) const {
  return TimePoint{} + tick * std::chrono::duration_cast<Duration>(std::chrono::seconds(1)) / 30;
}

std::optional<Action> RobotAgent::step(std::uint64_t tick, const Perception& perception) {
  tick_ = tick;
  const auto changes = model_.addPerception(clock_.now(), tick, perception);
  const AgentId self = dialogueId();
  if (usesSharing(options_.config)) {
    // What it sees itself now: the freshest belief about these cups.
    for (const auto& c : model_.perceptions().at(0).value.cups)
      beliefs_.perceive(seenLiteral(c.id, c.colour, c.cell, tick), self, timeOfTick(tick));
    for (const auto& c : changes)
      if (!c.cell)
        beliefs_.perceive(goneLiteral(c.cupId), self, timeOfTick(tick));
    const auto maxAgeTicks = static_cast<std::uint64_t>(toSeconds(options_.sightingMaxAge) * 30);
    if (tick > maxAgeTicks)
      model_.forgetToldBefore(tick - maxAgeTicks);
  }
  const auto to = teammatesOf(options_);
  if (usesSharing(options_.config) && !changes.empty() && !to.empty()) {
    std::string text;
    for (const auto& c : changes)
      text += sightingText(c) + "\n";
    outbox_.push_back(newAct(to, dialogue::Performative::Inform, dialogue::Program{text, false}));
  }
  if (targetCup_ && !model_.cup(*targetCup_))
    targetCup_.reset();  // the cup aimed at is not where it was: lost
  takeQueuedTask();
  pending_.reset();
  engine_->step();
  return pending_;
}

void RobotAgent::takeQueuedTask() {
  if (task_ && !taskDone_)
    return;
  while (auto queued = tasks_.tryPop()) {
    try {
      assign(parseTransportCommand(queued->task));
      return;
    } catch (const InputError&) {
      ++teachingErrors_;  // checked when it came; kept for tasks queued otherwise
    }
  }
}

dialogue::SpeechAct RobotAgent::newAct(std::vector<AgentId> to, dialogue::Performative performative,
                                       dialogue::Content content) {
  dialogue::SpeechAct act;
  act.id = nextActId_++;
  act.sender = dialogueId();
  act.receivers = std::move(to);
  act.performative = performative;
  act.timeNs =
      std::chrono::duration_cast<std::chrono::nanoseconds>(clock_.now().time_since_epoch()).count();
  act.content = std::move(content);
  return act;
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
  }
}

std::optional<dialogue::SpeechAct> RobotAgent::receive(const dialogue::SpeechAct& act,
                                                       const dialogue::Peer& from) {
  model_.addSpeechAct(clock_.now(), act);
  const AgentId self = dialogueId();
  if (act.answers != 0) {
    // The answer to one of its Queries: where a teammate saw cups, as of when.
    const auto open = std::find(openQueries_.begin(), openQueries_.end(), act.answers);
    const auto* answer = std::get_if<dialogue::Answer>(&act.content);
    if (open == openQueries_.end() || !answer)
      return std::nullopt;
    openQueries_.erase(open);
    for (const auto& text : answer->inAll) {
      std::optional<SeenCup> seen;
      try {
        seen = parseSeen(Clingo::parse_term(text.c_str()));
      } catch (const std::exception&) {
      }
      if (!seen) {
        ++teachingErrors_;
        continue;
      }
      mergeTold(Sighting{seen->cupId, seen->colour, seen->cell}, seen->tick, from.id);
    }
    return std::nullopt;
  }
  if (act.performative == dialogue::Performative::Command) {
    // A transport task: refused before it reaches the queue when it is none.
    if (const auto* task = std::get_if<dialogue::Task>(&act.content)) {
      try {
        parseTransportCommand(*task);
      } catch (const InputError& e) {
        ++teachingErrors_;
        return replyTo(act, self, nextActId_++, dialogue::Status{false, e.what()});
      }
    }
    return manager_.handle(act, from);
  }
  if (act.performative == dialogue::Performative::Query) {
    const auto* filter = std::get_if<dialogue::FilterRequest>(&act.content);
    if (filter && isSightingQuery(filter->templates))
      return answerSightingQuery(act, from);
    return manager_.handle(act, from);
  }
  if (auto shared = shareSightings(act, from))
    return shared;
  // Rules taught through the dialogue manager (access control, consistency, guards).
  auto reply = manager_.handle(act, from);
  const auto* status = std::get_if<dialogue::Status>(&reply.content);
  if (status && status->accepted) {
    knowledge_.refresh();
    if (usesTeaching(options_.config))
      frontier_.setPriorities(knowledge_.priorities());
  } else {
    ++teachingErrors_;
  }
  return reply;
}

std::optional<dialogue::SpeechAct> RobotAgent::shareSightings(const dialogue::SpeechAct& act,
                                                              const dialogue::Peer& from) {
  const auto* program = std::get_if<dialogue::Program>(&act.content);
  if (act.performative != dialogue::Performative::Inform || !program || program->exception)
    return std::nullopt;
  std::vector<Sighting> sightings;
  std::vector<kb::Signature> heads;
  std::size_t start = 0;
  const std::string& text = program->text;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos)
      end = text.size();
    const auto line = std::string_view(text).substr(start, end - start);
    start = end + 1;
    if (line.empty())
      continue;
    const auto s = parseSighting(line);
    if (!s)
      return std::nullopt;  // other rules: for the dialogue manager
    sightings.push_back(*s);
    heads.push_back(s->cell ? kb::Signature::of(
                                  Clingo::Function("cupAt", {Clingo::Number(0), Clingo::Number(0),
                                                             Clingo::Number(0), Clingo::Number(0)}))
                            : kb::Signature::of(goneLiteral(0)));
  }
  if (sightings.empty())
    return std::nullopt;
  const AgentId self = dialogueId();
  // Sightings change no knowledge base (clingo keeps every fact it was ever given, and they
  // change every second): the access policy decides, the BeliefStore merges.
  if (auto reason = policy_.checkFacts(from, heads)) {
    ++teachingErrors_;
    return replyTo(act, self, nextActId_++, dialogue::Status{false, *reason});
  }
  for (const auto& s : sightings)
    mergeTold(s, tick_, from.id);
  return replyTo(act, self, nextActId_++, dialogue::Status{true, "shared"});
}

void RobotAgent::mergeTold(const Sighting& sighting, std::uint64_t tick, AgentId source) {
  const Clingo::Symbol literal =
      sighting.cell ? seenLiteral(sighting.cupId, sighting.colour, *sighting.cell, tick)
                    : goneLiteral(sighting.cupId);
  const TimePoint now = timeOfTick(tick_);
  beliefs_.told(literal, source, timeOfTick(tick));
  // Taken when the told belief is now the freshest about the cup (a fresher own perception wins)
  // and not too old.
  for (const auto& b : beliefs_.current(now)) {
    if (cupSubject(b.literal) != cupSubject(literal))
      continue;
    if (!b.perceived && b.source == source && b.literal == literal)
      model_.tell(sighting, tick);
  }
  if (targetCup_ && !model_.cup(*targetCup_))
    targetCup_.reset();
}

dialogue::SpeechAct RobotAgent::answerSightingQuery(const dialogue::SpeechAct& act,
                                                    const dialogue::Peer& from) {
  // Its own sightings as the temporary rules of an extension query: the dialogue manager answers
  // on the knowledge base, which keeps nothing of them afterwards.
  std::string facts;
  for (const auto& [id, cup] : model_.cups())
    if (!cup.told)
      facts += seenLiteral(id, cup.colour, cup.cell, cup.tick).to_string() + ".\n";
  if (facts.empty()) {
    return replyTo(act, dialogueId(), nextActId_++, dialogue::Answer{{}, {}, 1});
  }
  dialogue::SpeechAct extension = act;
  extension.content =
      dialogue::ExtensionRequest{facts, std::get<dialogue::FilterRequest>(act.content).templates};
  return manager_.handle(extension, from);
}

void RobotAgent::askTeammates() {
  if (!usesSharing(options_.config) || !task_)
    return;
  for (const AgentId t : teammatesOf(options_)) {
    auto query = newAct({t}, dialogue::Performative::Query,
                        dialogue::FilterRequest{sightingQuery(task_->colour)});
    openQueries_.push_back(query.id);
    outbox_.push_back(std::move(query));
  }
  if (openQueries_.size() > 64)
    openQueries_.erase(openQueries_.begin(), openQueries_.end() - 64);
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
  if (!nearestKnownCup())
    askTeammates();  // where did the teammates last see a cup of this colour?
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
