#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "knowteam/agent/AgentConfig.hpp"
#include "knowteam/core/Clock.hpp"
#include "knowteam/core/Logger.hpp"
#include "knowteam/engine/runtime/Blackboard.hpp"

namespace knowteam::kb {
class KnowledgeBase;
}
namespace knowteam::engine {
class Engine;
class TeamChannel;
namespace model {
class Model;
}
}  // namespace knowteam::engine
namespace knowteam::dialogue {
class DialogueAgent;
class DialogueManager;
class TaskQueue;
}  // namespace knowteam::dialogue
namespace knowteam::commonsense {
class ConceptStore;
}
namespace knowteam::worldmodel {
class WorldModel;
}

namespace knowteam::agent {

class PluginRegistrar;
class AgentParts;

// What an agent is built with besides its configuration: seams for tests and for experiments
// that run several agents in one process. Null members: the agent makes its own.
struct AgentSeams {
  Clock* clock = nullptr;                      // e.g. one SimulatedClock shared by a whole team
  engine::TeamChannel* teamChannel = nullptr;  // e.g. an InProcessTeamNetwork's channel
  // Registrations in code, run like plugins after the configured ones (tests, experiments).
  std::vector<std::function<void(PluginRegistrar&)>> registrations;
  // Called on the agent's cycle for every Command taken from the task queue, after it was put
  // into the world model's `commands` buffer (e.g. `knowteam agent` prints it).
  std::function<void(const std::string& sender, std::uint64_t number, const std::string& name,
                     const std::vector<std::pair<std::string, std::string>>& parameters)>
      onCommand;
  std::optional<Logger> log;  // default: the agent's name on standard error, at log.level
};

// One KnowTeam agent (DESIGN.md §6), from one configuration: identity, clock, knowledge base
// (programs, journal), commonsense store, world model, the ALICA engine on its plans with the
// solvers and ASP conditions, the team channel and the speech-act channel with its dialogue
// manager. Construction builds and checks everything and starts nothing: every error (a bad plan
// folder, a plugin refused, implementations nobody provides) is raised here, all at once, before a
// socket is bound or a thread runs. step() runs one cycle on the calling thread; start() runs
// cycles at the plans' frequency on a thread of its own until stop().
//
// One cycle: the commands taken from the task queue go to the world model; the world model's due
// nodes run (perceptions become externals, facts, blackboard entries); the knowledge base is
// solved when it changed; one engine iteration runs.
class Agent {
 public:
  explicit Agent(AgentConfig config, AgentSeams seams = {});
  ~Agent();  // stops
  Agent(const Agent&) = delete;
  Agent& operator=(const Agent&) = delete;

  // Binds the speech-act and team sockets and runs cycles until stop(). Idempotent.
  void start();
  void stop();
  bool running() const;
  // One cycle on this thread (step mode: tests, simulations). Not while running.
  void step();
  std::uint64_t cycles() const;

  // The parts, for domain code (plugins) and tests.
  const AgentConfig& config() const;
  AgentId id() const;
  const std::string& name() const;
  Clock& clock();
  const Logger& log() const;
  kb::KnowledgeBase& knowledge();
  worldmodel::WorldModel& worldModel();
  // The world blackboard (the engine's when the agent has plans).
  engine::Blackboard& world();
  // Null when the configuration has no plans / no speech acts / no commonsense store / no team.
  engine::Engine* engine();
  const engine::model::Model* plans() const;
  dialogue::DialogueManager* dialogue();
  dialogue::DialogueAgent* speech();
  dialogue::TaskQueue* tasks();
  commonsense::ConceptStore* commonsense();
  engine::TeamChannel* team();
  // Addresses the sockets bound (after start(); tcp ports resolved).
  std::vector<std::string> boundAddresses() const;

 private:
  std::unique_ptr<AgentParts> parts_;
};

}  // namespace knowteam::agent
