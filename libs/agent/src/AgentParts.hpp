#pragma once

#include <atomic>
#include <memory>
#include <thread>

#include "KnowledgeCycle.hpp"
#include "TeamLink.hpp"
#include "knowteam/agent/Agent.hpp"
#include "knowteam/agent/KnowledgeBehaviours.hpp"
#include "knowteam/agent/PluginLoader.hpp"
#include "knowteam/commonsense/ConceptStore.hpp"
#include "knowteam/dialogue/DialogueAgent.hpp"
#include "knowteam/dialogue/DialogueManager.hpp"
#include "knowteam/dialogue/TaskQueue.hpp"
#include "knowteam/engine/model/Model.hpp"
#include "knowteam/engine/runtime/Engine.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"
#include "knowteam/net/Context.hpp"
#include "knowteam/net/NetworkTeamChannel.hpp"
#include "knowteam/worldmodel/NodeRegistry.hpp"
#include "knowteam/worldmodel/WorldModel.hpp"

namespace knowteam::agent {

void makeParentFolder(const std::filesystem::path& file);

// Everything an Agent owns, in the order it is built (and the reverse order it is torn down):
// what a part uses is declared before it. Built in two phases so that plugins, which register
// while the agent is assembled, already reach the knowledge base and the speech-act channel
// through the Agent.
class AgentParts {
 public:
  AgentParts(AgentConfig config, AgentSeams seams);
  ~AgentParts();
  AgentParts(const AgentParts&) = delete;
  AgentParts& operator=(const AgentParts&) = delete;
  // Plugins, plans, engine, team channel, world model: everything that may refer to the Agent.
  void assemble(Agent& agent);

  AgentConfig config;
  AgentSeams seams;
  Logger log;
  std::unique_ptr<Clock> ownClock;
  Clock* clock = nullptr;
  std::unique_ptr<kb::KnowledgeBase> knowledge;
  std::unique_ptr<commonsense::ConceptStore> commonsense;
  std::unique_ptr<net::Context> net;
  std::unique_ptr<dialogue::TaskQueue> tasks;
  std::unique_ptr<dialogue::DialogueManager> manager;
  std::unique_ptr<dialogue::DialogueAgent> speech;
  PendingReplies replies;
  // Loaded plugins outlive everything made from their code (registry, engine, world model).
  std::unique_ptr<PluginLoader> plugins;
  engine::ImplementationRegistry registry;
  std::unique_ptr<worldmodel::NodeRegistry> nodes;
  std::unique_ptr<engine::model::Model> model;
  TeamLink link;  // the engine's channel; the real one is attached when the sockets open
  std::unique_ptr<net::NetworkTeamChannel> ownChannel;
  engine::TeamChannel* channel = nullptr;  // the real one: seams.teamChannel or ownChannel
  std::unique_ptr<engine::Engine> engine;
  engine::Blackboard ownWorld;  // the world blackboard of an agent without plans
  std::unique_ptr<worldmodel::WorldModel> worldModel;
  std::unique_ptr<KnowledgeCycle> knowledgeCycle;

  std::atomic<std::uint64_t> cycles{0};
  std::vector<std::string> bound;
  bool opened = false;  // sockets bound, threads of the channels running
  std::jthread loop;    // declared last: stopped first

  engine::Blackboard& world() { return engine ? engine->world() : ownWorld; }
  // One cycle (Agent::step).
  void cycle();
  // Binds the team and speech-act sockets, once (start() or the first step()).
  void open();
  void runLoop(std::stop_token stop);
  void publishTopic(const std::string& topic, const std::string& payload);
  void receiveTopic(const std::string& topic, AgentId sender, const std::string& payload);

 private:
  void openKnowledge();
  void openSpeech();
  void openSpeechSockets();
  void openTeamChannel();
  // Returns the plugins' problems; buildEngine adds the implementations nobody provides and
  // throws them all as one PluginError.
  std::vector<std::string> registerImplementations(Agent& agent);
  void buildEngine(std::vector<std::string> problems);
  void buildWorldModel();
  void takeCommands();
};

}  // namespace knowteam::agent
