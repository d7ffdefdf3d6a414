#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "knowteam/wumpus/AspAgent.hpp"
#include "knowteam/wumpus/Simulator.hpp"

namespace knowteam::wumpus {

struct GameOptions {
  bool sharing = false;        // agents Inform each other of what they perceive and of deaths
  int maxActionsPerAgent = 0;  // 0: the simulator's default (10 * size * size)
  AspAgentOptions agent;
};

struct AgentResult {
  int id = 0;
  bool leftWithGold = false;
  bool exited = false;
  bool died = false;
  int actions = 0;
};

struct GameResult {
  std::vector<AgentResult> agents;  // by id
  bool solved = false;              // at least one agent left with gold (thesis Fig. 12.1)
  std::uint64_t turns = 0;
  std::uint64_t informs = 0;  // Inform speech acts sent
  std::uint64_t solves = 0;   // knowledge base solves, all agents together
  double seconds = 0;         // wall time of the run (metric only, never asserted)
  std::vector<TurnRecord> history;
  int leftWithGold() const;
  int deaths() const;
};

// Agents kept for reuse by world size, so that a run of many games grounds each agent's
// program once. Not thread-safe: one per thread.
class AgentPool {
 public:
  explicit AgentPool(AspAgentOptions options = {}) : options_(std::move(options)) {}
  // `count` agents for worlds of `size`, made on first use.
  std::vector<AspAgent*> agents(int size, std::size_t count);

 private:
  AspAgentOptions options_;
  std::map<int, std::vector<std::unique_ptr<AspAgent>>> bySize_;
};

// Plays one world in this process: the simulator and one ASP agent per ladder, strictly in
// turns. With sharing, each agent's news after its action travels as an Inform speech act
// (encoded and decoded as on the wire) to every teammate before the next turn, so the run is
// deterministic.
GameResult playGame(const World& world, const GameOptions& options, AgentPool* pool = nullptr);

}  // namespace knowteam::wumpus
