#pragma once

// What a plugin includes (docs/formats/plugins.md). A plugin is a shared library of behaviours,
// conditions, constraints, utility functions and world-model nodes with one registration
// function, named by KNOWTEAM_PLUGIN:
//
//   #include "knowteam/agent/Plugin.hpp"
//
//   void registerPlugin(knowteam::agent::PluginRegistrar& plugin) {
//     plugin.implementations().addBehaviour("Dance", [] { return std::make_unique<Dance>(); });
//   }
//   KNOWTEAM_PLUGIN(registerPlugin)

#include "knowteam/agent/PluginAbi.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/engine/runtime/ImplementationRegistry.hpp"

namespace knowteam::worldmodel {
class NodeRegistry;
}

namespace knowteam::agent {

class Agent;  // knowteam/agent/Agent.hpp: knowledge base, world model, dialogue, clock

// Where a plugin's registration function puts what it brings. The implementations go to a
// scratch registry that the agent takes over only when every plugin loaded; the Agent is being
// assembled while plugins register (its engine is not built yet), so domain code keeps the
// reference for later, when its behaviours run.
class PluginRegistrar {
 public:
  explicit PluginRegistrar(engine::ImplementationRegistry& implementations,
                           worldmodel::NodeRegistry* nodes = nullptr, Agent* agent = nullptr)
      : implementations_(&implementations), nodes_(nodes), agent_(agent) {}
  PluginRegistrar(engine::ImplementationRegistry& implementations, worldmodel::NodeRegistry& nodes,
                  Agent& agent)
      : implementations_(&implementations), nodes_(&nodes), agent_(&agent) {}

  // Behaviours, conditions, utility functions, constraints (engine::ImplementationRegistry).
  engine::ImplementationRegistry& implementations() { return *implementations_; }
  // The world model's node types (NodeRegistry::add(type, factory)). StateError when loaded
  // without a world model (a checker, a test).
  worldmodel::NodeRegistry& nodes() {
    if (nodes_ == nullptr) {
      throw StateError("this plugin is loaded without a world model: no node registry");
    }
    return *nodes_;
  }
  bool hasNodes() const { return nodes_ != nullptr; }
  // The agent the plugin is loaded into. StateError when loaded without one (a checker, a test).
  Agent& agent() {
    if (agent_ == nullptr) {
      throw StateError("this plugin is loaded without an agent");
    }
    return *agent_;
  }
  bool hasAgent() const { return agent_ != nullptr; }

 private:
  engine::ImplementationRegistry* implementations_;
  worldmodel::NodeRegistry* nodes_;
  Agent* agent_;
};

}  // namespace knowteam::agent

// Makes `function` (void(knowteam::agent::PluginRegistrar&)) the plugin's registration function:
// defines the one exported symbol, knowteam_plugin_v1, returning the constant descriptor, and the
// stamp the loader reads from the file before it opens it. Use it once per plugin, at namespace
// scope, after the function's declaration.
#define KNOWTEAM_PLUGIN(function)                                                        \
  [[gnu::used,                                                                           \
    gnu::section(KNOWTEAM_PLUGIN_SECTION)]] static const char knowteam_plugin_stamp_[] = \
      KNOWTEAM_PLUGIN_STAMP;                                                             \
  extern "C" [[gnu::visibility("default")]] const ::knowteam::agent::PluginDescriptor*   \
  knowteam_plugin_v1() {                                                                 \
    static constexpr ::knowteam::agent::PluginDescriptor descriptor{                     \
        KNOWTEAM_PLUGIN_ABI,                                                             \
        sizeof(::knowteam::agent::PluginDescriptor),                                     \
        KNOWTEAM_PLUGIN_BUILT_AGAINST,                                                   \
        KNOWTEAM_PLUGIN_STDLIB,                                                          \
        KNOWTEAM_PLUGIN_COMPILER,                                                        \
        KNOWTEAM_PLUGIN_NAME,                                                            \
        knowteam_plugin_stamp_,                                                          \
        static_cast<void (*)(::knowteam::agent::PluginRegistrar&)>(&function)};          \
    return &descriptor;                                                                  \
  }                                                                                      \
  static_assert(true, "KNOWTEAM_PLUGIN(function) ends with a semicolon")
