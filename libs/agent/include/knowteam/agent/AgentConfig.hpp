#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "knowteam/core/ConfigNode.hpp"
#include "knowteam/core/Time.hpp"
#include "knowteam/dialogue/AccessPolicy.hpp"
#include "knowteam/dialogue/AdmissionControl.hpp"
#include "knowteam/dialogue/DialogueManager.hpp"
#include "knowteam/dialogue/Identity.hpp"
#include "knowteam/engine/runtime/EngineOptions.hpp"
#include "knowteam/net/CurveKeyPair.hpp"

namespace knowteam::agent {

// The plans the agent's engine runs (`plans:`). Absent: the agent has no engine.
struct PlansConfig {
  std::vector<std::filesystem::path> folders;  // plan folders or files (PlanLoader)
  std::string master;                          // the top-level plan's name
  double frequency = 30.0;                     // engine iterations per second
  engine::BehaviourThreading threading = engine::BehaviourThreading::Threads;
  std::size_t poolThreads = 4;
  std::string role;                                 // a fixed role; empty: from capabilities
  std::map<std::string, std::string> capabilities;  // what role allocation matches
  std::map<std::string, std::string> placeholders;  // placeholder -> implementing plan/behaviour
  std::map<std::string, std::string> bindings;      // model element -> generic implementation
  std::string defaultBehaviour, defaultCondition;   // fallbacks; empty: missing is an error
};

// The team channel (`network:`): the engine's messages over libs/net. Absent: alone.
struct NetworkConfig {
  std::vector<std::string> bind;    // where this agent's publisher listens (tcp://, ipc://)
  std::vector<std::string> peers;   // teammates' publishers
  std::vector<std::string> groups;  // multicast groups (epgm://, norm://)
  // Topics of teammates' Publish this agent receives, each into the world-model buffer of the
  // same name (which the world model must have).
  std::vector<std::string> topics;
  Duration agentTimeout = std::chrono::seconds(1);  // a silent teammate is dropped
  Duration announcePeriod = std::chrono::milliseconds(250);
};

// The speech-act channel (`inbox:`/`outbox:` with `peers:`, `teachers:`, ...). Absent inbox and
// outbox: the agent takes no speech acts.
struct DialogueConfig {
  std::string inbox, outbox;              // addresses this agent binds (tcp://, ipc://)
  std::vector<std::string> connect;       // teammates' outboxes this agent listens to
  std::vector<std::string> connectInbox;  // teammates' inboxes this agent talks to
  dialogue::Directory peers;
  dialogue::AccessPolicy policy;  // teachers, shared predicates
  dialogue::AdmissionOptions admission;
  dialogue::DialogueManagerOptions budgets;  // requestBudget
  std::filesystem::path taskLog;             // empty: not persistent
};

// The knowledge base (`programs:`, `journal:`, `knowledge:`).
struct KnowledgeConfig {
  std::vector<std::filesystem::path> programs;  // added as section base with the first start
  std::filesystem::path journal;                // empty: in memory only
  std::vector<std::string> clingoArguments;     // knowledge.clingoArguments
  // How often the agent solves its knowledge base when something changed (externals, lessons).
  Duration solvePeriod = Duration::zero();  // 0: in every cycle in which it changed
};

// ConceptNet (`commonsense:`). Absent: no store.
struct CommonsenseConfig {
  std::filesystem::path store;  // a SQLite store made by `knowteam cn import`
};

// One agent = one configuration file (docs/formats/agent-config.md). Paths are absolute here,
// resolved against the file's folder by loadAgentConfig.
struct AgentConfig {
  std::filesystem::path file;   // where it was read from (empty: built in code)
  dialogue::Identity identity;  // `identity:` (secret identity file; id, name and keys)
  std::string name;             // `name:`, default identity.name
  bool simulatedClock = false;  // `clock: simulated` (tests, experiments); default `system`
  std::optional<net::CurveKeyPair> teamKey;  // `team:` a team key's name in the key store
  std::optional<PlansConfig> plans;
  std::optional<NetworkConfig> network;
  std::optional<DialogueConfig> dialogue;
  KnowledgeConfig knowledge;
  std::optional<CommonsenseConfig> commonsense;
  std::optional<ConfigNode> worldModel;  // `worldModel:` read by libs/worldmodel at build time
  std::vector<std::filesystem::path> plugins;  // shared libraries, loaded in this order
  std::string logLevel = "info";               // `log: {level: }`
};

// Reads a YAML (or JSON) agent configuration. Every error is an InputError naming the file, line
// and key; unknown keys are errors naming the nearest known key. Files it names (identity, peers,
// team key) are read here; plans, programs, plugins and the journal when the agent is built.
AgentConfig loadAgentConfig(const std::filesystem::path& file);
// The same from text (tests); relative paths resolve against `base`.
AgentConfig parseAgentConfig(std::string_view text, const std::string& origin,
                             const std::filesystem::path& base);
// The same from a node already read (a configuration inside another file).
AgentConfig agentConfigFromNode(const ConfigNode& root);

}  // namespace knowteam::agent
