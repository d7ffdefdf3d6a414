#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "knowteam/core/ConfigNode.hpp"
#include "knowteam/worldmodel/Node.hpp"
#include "knowteam/worldmodel/Sinks.hpp"

namespace knowteam::worldmodel {

// A node built from one entry of `worldModel.nodes`.
struct ConfiguredNode {
  NodeSpec spec;
  std::unique_ptr<Node> node;
};

// Node types by name, for configuration: plugins register theirs, and the agent builds its world
// model with the registry. An ordinary value: each agent has its own.
class NodeRegistry {
 public:
  // Builds a node from its `params:` map (an empty map when the entry has none). The entry's
  // other keys (name, type, inputs, outputs, trigger) are read by the registry.
  using NodeFactory = std::function<std::unique_ptr<Node>(const ConfigNode& params)>;
  // Builds spec and node from the whole entry (the mappings read `buffer`, `key`, `atom`).
  using ConfiguredNodeFactory =
      std::function<ConfiguredNode(const ConfigNode& entry, const Sinks& sinks)>;

  // With the mappings external, facts and blackboard.
  static NodeRegistry withStandardNodes();

  // StateError when the type is registered already.
  void add(std::string type, NodeFactory factory);
  void addConfigured(std::string type, ConfiguredNodeFactory factory);

  bool has(const std::string& type) const;
  std::vector<std::string> types() const;  // sorted
  // Reads `type` and builds the node; an unknown type is an InputError at that line naming the
  // known types.
  ConfiguredNode create(const ConfigNode& entry, const Sinks& sinks) const;

 private:
  std::map<std::string, ConfiguredNodeFactory> factories_;
};

// The keys every entry has: name (required), inputs, outputs, trigger. `trigger` is `newInput`,
// `onDemand` or `{rate: <hz>}`; absent: `fallback`.
NodeSpec readNodeSpec(const ConfigNode& entry, Trigger fallback = Trigger::newInput());
Trigger readTrigger(const ConfigNode& trigger);

}  // namespace knowteam::worldmodel
