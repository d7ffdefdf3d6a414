#include "knowteam/wumpus/AspAgent.hpp"

#include "knowteam/core/Error.hpp"

namespace knowteam::wumpus {

namespace {

Clingo::Symbol atom(const char* name, Cell c) {
  return Clingo::Function(name, {Clingo::Number(c.x), Clingo::Number(c.y)});
}
Clingo::Symbol atAtom(Cell c, Heading h) {
  return Clingo::Function("at", {Clingo::Number(c.x), Clingo::Number(c.y), Clingo::Id(aspName(h))});
}
Cell cellOf(Clingo::Symbol s) {
  auto a = s.arguments();
  return {a[0].number(), a[1].number()};
}

}  // namespace

AspAgent::AspAgent(int worldSize, AspAgentOptions options)
    : size_(worldSize), options_(std::move(options)) {
  if (size_ < 2 || size_ > 64)
    throw InputError("world size " + std::to_string(size_) + " is not between 2 and 64");
  kb::KnowledgeBaseOptions kbOptions;
  kbOptions.clingoArgs = options_.clingoArgs;
  kbOptions.log = options_.log.child("kb");
  kbOptions.compactionThreshold = 0;
  kb_ = std::make_unique<kb::KnowledgeBase>(std::move(kbOptions));
  kb_->add("world", {"n"}, agentProgram(), "agent.lp");
  kb_->ground("world", {Clingo::Number(size_)});
}

AspAgent::~AspAgent() = default;

void AspAgent::set(Clingo::Symbol a, bool value, bool knowledge) {
  auto it = current_.find(a);
  const bool now = it != current_.end() && it->second;
  const auto pend = pending_.find(a);
  const bool before = pend != pending_.end() ? pend->second : now;
  if (knowledge && before != value)
    knowledgeChanged_ = true;
  if (now == value) {
    pending_.erase(a);
  } else {
    pending_[a] = value;
  }
}

void AspAgent::begin(const AgentState& spawned, const Perceptions& perceptions,
                     std::uint64_t turn) {
  for (const auto& [a, v] : current_) {
    if (v)
      pending_[a] = false;
  }
  for (auto it = pending_.begin(); it != pending_.end();) {
    if (it->second)
      it = pending_.erase(it);
    else
      ++it;
  }
  perceivedAt_.clear();
  news_.clear();
  state_ = spawned;
  decision_ = {};
  plan_.clear();
  knowledgeChanged_ = true;
  set(atom("home", spawned.cell), true);
  set(atAtom(spawned.cell, spawned.heading), true, false);
  set(Clingo::Function("has_arrow", {}), spawned.hasArrow, false);
  set(Clingo::Function("has_gold", {}), false, false);
  perceiveHere(perceptions, turn, true);
}

void AspAgent::record(const Observation& o, bool own) {
  switch (o.kind) {
    case Observation::Kind::Perceived: {
      auto it = perceivedAt_.find(o.cell);
      if (it != perceivedAt_.end() && it->second > o.turn)
        return;  // we know a later one
      perceivedAt_[o.cell] = o.turn;
      set(atom("visited", o.cell), true);
      set(atom("stench", o.cell), o.stench);
      set(atom("breeze", o.cell), o.breeze);
      if (o.glitter)
        set(atom("glitter", o.cell), true);
      break;
    }
    case Observation::Kind::ArrowPassed:
      set(atom("nowumpus", o.cell), true);
      break;
    case Observation::Kind::Died:
      set(atom("deadly", o.cell), true);
      break;
  }
  if (own)
    news_.push_back(o);
}

void AspAgent::perceiveHere(const Perceptions& p, std::uint64_t turn, bool own) {
  Observation o;
  o.kind = Observation::Kind::Perceived;
  o.cell = state_.cell;
  o.stench = p.stench;
  o.breeze = p.breeze;
  o.glitter = p.glitter;
  o.turn = turn;
  record(o, own);
}

void AspAgent::learn(const std::vector<Observation>& observations) {
  for (const auto& o : observations) {
    if (!inside(o.cell, size_)) {
      options_.log.warn("ignored an observation outside the world: {}", toString(o.cell));
      continue;
    }
    record(o, false);
  }
}

std::vector<Observation> AspAgent::takeNews() {
  std::vector<Observation> out;
  out.swap(news_);
  return out;
}

namespace {

// The primitive actions that turn an agent facing `from` towards `to`.
void turnTowards(Heading from, Heading to, std::vector<Action>& out) {
  if (from == to)
    return;
  if (turnedLeft(from) == to) {
    out.push_back(Action::TurnLeft);
  } else if (turnedRight(from) == to) {
    out.push_back(Action::TurnRight);
  } else {
    out.push_back(Action::TurnRight);
    out.push_back(Action::TurnRight);
  }
}

std::optional<Heading> headingBetween(Cell a, Cell b) {
  for (Heading h : kHeadings) {
    if (step(a, h) == b)
      return h;
  }
  return std::nullopt;
}

}  // namespace

Action AspAgent::decide() {
  if (!knowledgeChanged_ && !plan_.empty()) {
    const Action next = plan_.front();
    plan_.erase(plan_.begin());
    decision_.action = next;
    decision_.plan = plan_;
    decision_.solved = false;
    return next;
  }
  solveForPlan();
  return decision_.action;
}

void AspAgent::solveForPlan() {
  if (!pending_.empty()) {
    std::vector<std::pair<Clingo::Symbol, Clingo::TruthValue>> values;
    values.reserve(pending_.size());
    for (const auto& [a, v] : pending_) {
      values.emplace_back(a, v ? Clingo::TruthValue::True : Clingo::TruthValue::False);
    }
    kb_->assignExternals(values);
    for (const auto& [a, v] : pending_)
      current_[a] = v;
    pending_.clear();
  }
  knowledgeChanged_ = false;
  // Every model on the way to the optimum is returned; the last one is optimal, so clingo does
  // not have to find it a second time (optN would).
  kb::SolveOptions solve;
  solve.models = 0;
  solve.optimalOnly = false;
  const auto result = kb_->solve(solve);
  ++solves_;
  if (result.models.empty())
    throw StateError("the agent's knowledge base has no answer set (agent " +
                     std::to_string(state_.id) + ")");
  decision_ = {};
  decision_.solved = true;
  std::optional<Action> action;
  std::map<int, Cell> way;
  std::optional<Cell> targetCell;
  std::string final = "none";
  std::string facing = "any";
  for (auto s : result.models.back().symbols) {
    const std::string name = s.name();
    if (name == "do") {
      auto a = parseAction(s.arguments()[0].name());
      if (!a)
        throw StateError(std::string("the knowledge base chose an unknown action: ") +
                         s.to_string());
      if (action)
        throw StateError("the knowledge base chose two actions (agent " +
                         std::to_string(state_.id) + ")");
      action = a;
    } else if (name == "mode") {
      decision_.mode = s.arguments()[0].name();
    } else if (name == "safe") {
      decision_.safe.insert(cellOf(s));
    } else if (name == "known_wumpus") {
      decision_.knownWumpi.insert(cellOf(s));
    } else if (name == "known_trap") {
      decision_.knownTraps.insert(cellOf(s));
    } else if (name == "way") {
      way[s.arguments()[2].number()] = cellOf(s);
    } else if (name == "target") {
      targetCell = cellOf(s);
      final = s.arguments()[2].name();
      facing = s.arguments()[3].name();
    }
  }
  if (!action)
    throw StateError("the knowledge base chose no action (agent " + std::to_string(state_.id) +
                     ")");
  // The way, expanded into the primitive actions that walk it.
  std::vector<Action> plan;
  Cell at = state_.cell;
  Heading h = state_.heading;
  for (const auto& [k, c] : way) {
    auto dir = headingBetween(at, c);
    if (!dir)
      throw StateError("the planned way is not connected at step " + std::to_string(k));
    turnTowards(h, *dir, plan);
    plan.push_back(Action::Move);
    at = c;
    h = *dir;
  }
  if (targetCell) {
    if (facing != "any") {
      if (auto d = parseHeading(facing))
        turnTowards(h, *d, plan);
    }
    if (final != "none") {
      if (auto f = parseAction(final))
        plan.push_back(*f);
    }
  }
  decision_.action = *action;
  if (!plan.empty() && plan.front() == *action) {
    plan_.assign(plan.begin() + 1, plan.end());
  } else {
    plan_.clear();  // grab or climb here, or a plan that does not start with the action: ask again
  }
  decision_.plan = plan_;
}

void AspAgent::observe(const ActionOutcome& outcome) {
  if (!outcome.accepted) {
    options_.log.warn("action refused: {}", outcome.error);
    return;
  }
  const AgentState before = state_;
  state_ = outcome.agent;
  set(atAtom(before.cell, before.heading), false, false);
  if (!state_.alive) {
    Observation died;
    died.kind = Observation::Kind::Died;
    died.cell = state_.cell;
    died.turn = outcome.turn;
    record(died, true);
    return;
  }
  set(atAtom(state_.cell, state_.heading), true, false);
  set(Clingo::Function("has_gold", {}), state_.hasGold, false);
  set(Clingo::Function("has_arrow", {}), state_.hasArrow, false);
  // The simulator did something else than the plan said (a bump, a refused action): ask again.
  if (outcome.perceptions.bump)
    knowledgeChanged_ = true;
  if (outcome.action == Action::Shoot && before.hasArrow) {
    for (Cell c : lineOfFire(before.cell, before.heading, size_)) {
      Observation o;
      o.kind = Observation::Kind::ArrowPassed;
      o.cell = c;
      o.turn = outcome.turn;
      record(o, true);
    }
  }
  if (outcome.action == Action::Move || outcome.action == Action::Shoot) {
    perceiveHere(outcome.perceptions, outcome.turn, true);
  }
}

}  // namespace knowteam::wumpus
