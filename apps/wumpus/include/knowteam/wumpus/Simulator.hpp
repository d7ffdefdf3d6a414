#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "knowteam/wumpus/Action.hpp"
#include "knowteam/wumpus/World.hpp"

namespace knowteam::wumpus {

struct AgentState {
  int id = 0;
  Cell cell;
  Heading heading = Heading::Right;
  bool hasArrow = true;
  bool hasGold = false;
  bool alive = true;
  bool exited = false;     // climbed out through its own ladder
  bool exhausted = false;  // used up its actions without leaving
  int actions = 0;
  bool active() const { return alive && !exited && !exhausted; }
  bool leftWithGold() const { return exited && hasGold; }
};

// What one action did (thesis Tables 11.1 and 11.3). An action that is refused (out of turn,
// unknown agent, game over) has accepted == false, an error saying why, and changed nothing.
struct ActionOutcome {
  bool accepted = false;
  std::string error;
  std::uint64_t turn = 0;
  int agentId = 0;
  Action action = Action::Move;
  Perceptions perceptions;
  AgentState agent;          // after the action
  std::vector<Cell> killed;  // wumpi this shot killed
};

// One accepted action, for replaying and viewing a run.
struct TurnRecord {
  std::uint64_t turn = 0;
  int agentId = 0;
  Action action = Action::Move;
  Perceptions perceptions;
  AgentState agent;
  std::vector<Cell> killed;
};

// The extended Wumpus World, strictly turn-based: agents spawn, then act one after another in
// the order of their ids; only the agent whose turn it is may act, with the turn number it was
// told. Everything is deterministic, so the same world and the same actions replay exactly.
class Simulator {
 public:
  // maxActionsPerAgent: an agent that has acted this often without leaving is taken out of the
  // game (exhausted); 0 means 10 * size * size.
  explicit Simulator(World world, int maxActionsPerAgent = 0);

  const World& world() const { return world_; }
  // Enters the agent at its ladder; refused (nullopt and `error`) for an unknown agent, one that
  // already spawned, or after the game started.
  std::optional<AgentState> spawn(int agentId, std::string* error = nullptr);
  // Starts turns with the agents that have spawned. Throws StateError if none did.
  void start();
  bool started() const { return started_; }
  bool finished() const;
  // The agent to act now, and the turn number its action must carry.
  std::optional<int> whoseTurn() const;
  std::uint64_t turn() const { return turn_; }

  ActionOutcome act(int agentId, std::uint64_t turn, Action action);

  // What the agent perceives in its cave now (scream and bump: only right after the action).
  Perceptions perceive(int agentId) const;
  const AgentState* agent(int agentId) const;
  const std::vector<AgentState>& agents() const { return agents_; }
  const std::set<Cell>& livingWumpi() const { return wumpi_; }
  const std::vector<TurnRecord>& history() const { return history_; }
  int maxActionsPerAgent() const { return maxActions_; }
  std::uint64_t refusedActions() const { return refused_; }

 private:
  AgentState* find(int agentId);
  void advanceTurn();
  Perceptions senses(Cell c) const;

  World world_;
  int maxActions_;
  std::set<Cell> wumpi_;
  std::vector<AgentState> agents_;  // in spawn order; turns go by id
  std::vector<int> order_;
  std::size_t current_ = 0;
  bool started_ = false;
  std::uint64_t turn_ = 0;
  std::uint64_t refused_ = 0;
  std::vector<TurnRecord> history_;
};

}  // namespace knowteam::wumpus
