#include "knowteam/wumpus/Simulator.hpp"

#include <algorithm>

#include "knowteam/core/Error.hpp"

namespace knowteam::wumpus {

Simulator::Simulator(World world, int maxActionsPerAgent)
    : world_(std::move(world)),
      maxActions_(maxActionsPerAgent > 0 ? maxActionsPerAgent : 10 * world_.size * world_.size),
      wumpi_(world_.wumpi) {
  checkWorld(world_);
}

std::optional<AgentState> Simulator::spawn(int agentId, std::string* error) {
  auto refuse = [&](std::string why) -> std::optional<AgentState> {
    if (error)
      *error = std::move(why);
    return std::nullopt;
  };
  const Spawn* s = world_.spawnOf(agentId);
  if (!s)
    return refuse("agent " + std::to_string(agentId) + " has no ladder in this world");
  if (started_)
    return refuse("agent " + std::to_string(agentId) + ": the game has started");
  if (find(agentId))
    return refuse("agent " + std::to_string(agentId) + " has already spawned");
  AgentState a;
  a.id = agentId;
  a.cell = s->cell;
  a.heading = s->heading;
  a.hasArrow = world_.agentHasArrow;
  agents_.push_back(a);
  return a;
}

void Simulator::start() {
  if (started_)
    return;
  if (agents_.empty())
    throw StateError("no agent has spawned, so the game cannot start");
  for (const auto& a : agents_)
    order_.push_back(a.id);
  std::sort(order_.begin(), order_.end());
  started_ = true;
  current_ = 0;
  turn_ = 1;
}

bool Simulator::finished() const {
  if (!started_)
    return false;
  return std::none_of(agents_.begin(), agents_.end(),
                      [](const AgentState& a) { return a.active(); });
}

std::optional<int> Simulator::whoseTurn() const {
  if (!started_ || finished())
    return std::nullopt;
  return order_[current_];
}

AgentState* Simulator::find(int agentId) {
  for (auto& a : agents_) {
    if (a.id == agentId)
      return &a;
  }
  return nullptr;
}

const AgentState* Simulator::agent(int agentId) const {
  for (const auto& a : agents_) {
    if (a.id == agentId)
      return &a;
  }
  return nullptr;
}

Perceptions Simulator::senses(Cell c) const {
  Perceptions p;
  for (Cell n : neighbours(c, world_.size)) {
    if (world_.traps.count(n))
      p.breeze = true;
    if (wumpi_.count(n))
      p.stench = true;
  }
  p.glitter = (c == world_.gold);
  return p;
}

Perceptions Simulator::perceive(int agentId) const {
  const AgentState* a = agent(agentId);
  return a ? senses(a->cell) : Perceptions{};
}

void Simulator::advanceTurn() {
  ++turn_;
  if (finished())
    return;
  for (std::size_t i = 0; i < order_.size(); ++i) {
    current_ = (current_ + 1) % order_.size();
    if (find(order_[current_])->active())
      return;
  }
}

ActionOutcome Simulator::act(int agentId, std::uint64_t turn, Action action) {
  ActionOutcome out;
  out.agentId = agentId;
  out.action = action;
  out.turn = turn;
  auto refuse = [&](std::string why) {
    ++refused_;
    out.error = std::move(why);
    if (const AgentState* a = agent(agentId))
      out.agent = *a;
    return out;
  };
  auto who = whoseTurn();
  if (!started_)
    return refuse("the game has not started; action of agent " + std::to_string(agentId) +
                  " ignored");
  if (!who)
    return refuse("the game is over; action of agent " + std::to_string(agentId) + " ignored");
  if (*who != agentId)
    return refuse("not the turn of agent " + std::to_string(agentId) + " but of agent " +
                  std::to_string(*who) + "; action ignored");
  if (turn != turn_)
    return refuse("agent " + std::to_string(agentId) + " sent turn " + std::to_string(turn) +
                  " but the turn is " + std::to_string(turn_) + "; action ignored");

  AgentState& a = *find(agentId);
  ++a.actions;
  Perceptions extra;
  switch (action) {
    case Action::TurnLeft:
      a.heading = turnedLeft(a.heading);
      break;
    case Action::TurnRight:
      a.heading = turnedRight(a.heading);
      break;
    case Action::Move: {
      Cell next = step(a.cell, a.heading);
      if (!inside(next, world_.size)) {
        extra.bump = true;
      } else {
        a.cell = next;
        if (world_.traps.count(next) || wumpi_.count(next))
          a.alive = false;
      }
      break;
    }
    case Action::Shoot:
      if (a.hasArrow) {
        a.hasArrow = false;
        for (Cell c : lineOfFire(a.cell, a.heading, world_.size)) {
          if (wumpi_.erase(c))
            out.killed.push_back(c);
        }
        extra.scream = !out.killed.empty();
      }
      break;
    case Action::Grab:
      if (a.cell == world_.gold)
        a.hasGold = true;
      break;
    case Action::Climb:
      if (a.cell == world_.spawnOf(a.id)->cell)
        a.exited = true;
      break;
  }
  if (a.alive && !a.exited && a.actions >= maxActions_)
    a.exhausted = true;
  out.accepted = true;
  out.perceptions = a.alive ? senses(a.cell) : Perceptions{};
  out.perceptions.bump = extra.bump;
  out.perceptions.scream = extra.scream;
  out.agent = a;
  history_.push_back({turn_, agentId, action, out.perceptions, a, out.killed});
  advanceTurn();
  return out;
}

}  // namespace knowteam::wumpus
