#pragma once

#include <clingo.hh>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "knowteam/core/Logger.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"
#include "knowteam/wumpus/Action.hpp"
#include "knowteam/wumpus/Observation.hpp"
#include "knowteam/wumpus/Simulator.hpp"

namespace knowteam::wumpus {

// The agent's program (asp/agent.lp), compiled into the library.
const std::string& agentProgram();

struct AspAgentOptions {
  std::vector<std::string> clingoArgs;  // e.g. {"--configuration=handy"} as in the thesis
  Logger log;
};

// What the knowledge base decided in the last turn, for tests and the view.
struct Decision {
  Action action = Action::Climb;
  std::string mode;     // gold, home, explore, shoot, brave, leave; empty: grab/climb here
  std::set<Cell> safe;  // caves the agent knows to be safe
  std::set<Cell> knownWumpi;
  std::set<Cell> knownTraps;
  std::vector<Action> plan;  // the rest of the way the knowledge base planned, after `action`
  bool solved = false;       // this turn asked the knowledge base (else: followed the plan)
};

// An agent whose knowledge base is the only decision maker (thesis §12.1). Its program is
// grounded once for the world size; each turn only externals change: perceptions, its own
// position, gold and arrow, and what teammates told it. The knowledge base plans the whole way
// to its target; the agent follows it step by step, and asks again as soon as anything it knows
// changes (a new perception, a teammate's news) or the plan is done. One agent can play many games
// of the same size one after another (begin() forgets the last one), which saves grounding.
class AspAgent {
 public:
  AspAgent(int worldSize, AspAgentOptions options = {});
  ~AspAgent();
  AspAgent(const AspAgent&) = delete;
  AspAgent& operator=(const AspAgent&) = delete;

  int worldSize() const { return size_; }
  // A new game: the agent stands on its ladder with what it perceives there.
  void begin(const AgentState& spawned, const Perceptions& perceptions, std::uint64_t turn = 0);
  // Asks the knowledge base for the next action.
  Action decide();
  const Decision& lastDecision() const { return decision_; }
  // The simulator's answer to the agent's action.
  void observe(const ActionOutcome& outcome);
  // What teammates told it (integrated at the next decide()).
  void learn(const std::vector<Observation>& observations);
  // What it has to tell its team since the last call.
  std::vector<Observation> takeNews();

  const AgentState& state() const { return state_; }
  std::uint64_t solves() const { return solves_; }

 private:
  void perceiveHere(const Perceptions& p, std::uint64_t turn, bool own);
  void record(const Observation& o, bool own);
  void set(Clingo::Symbol atom, bool value, bool knowledge = true);
  void solveForPlan();

  int size_;
  AspAgentOptions options_;
  std::unique_ptr<kb::KnowledgeBase> kb_;
  std::map<Clingo::Symbol, bool> current_;  // externals as the knowledge base holds them
  std::map<Clingo::Symbol, bool> pending_;  // to assign before the next solve
  std::map<Cell, std::uint64_t> perceivedAt_;
  std::vector<Observation> news_;
  AgentState state_;
  Decision decision_;
  std::uint64_t solves_ = 0;
  bool knowledgeChanged_ = true;
  std::vector<Action> plan_;
};

}  // namespace knowteam::wumpus
