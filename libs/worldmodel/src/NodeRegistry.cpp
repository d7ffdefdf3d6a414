#include "knowteam/worldmodel/NodeRegistry.hpp"

#include "knowteam/core/Error.hpp"

namespace knowteam::worldmodel {

namespace {

std::string typeList(const std::vector<std::string>& types) {
  std::string out;
  for (const auto& t : types) {
    out += (out.empty() ? "" : ", ") + t;
  }
  return out.empty() ? "none" : out;
}

// The `params:` map, or an empty one that says where it belongs when the entry has none.
ConfigNode paramsOf(const ConfigNode& entry) {
  if (auto params = entry.find("params")) {
    if (!params->isMap()) {
      throw params->error("params must be a map");
    }
    return *params;
  }
  return ConfigNode::parse("{}", entry.location().toString() + " (no params)", entry.base());
}

}  // namespace

Trigger readTrigger(const ConfigNode& trigger) {
  if (trigger.isScalar()) {
    const auto kind = trigger.asString();
    if (kind == "newInput") {
      return Trigger::newInput();
    }
    if (kind == "onDemand") {
      return Trigger::onDemand();
    }
    throw trigger.error("trigger must be newInput, onDemand or {rate: <hz>}, not '" + kind + "'");
  }
  if (!trigger.isMap()) {
    throw trigger.error("trigger must be newInput, onDemand or {rate: <hz>}");
  }
  trigger.allowOnly({"rate"});
  const auto rate = trigger["rate"];
  const double hz = rate.asNumber();
  if (!(hz > 0.0)) {
    throw rate.error("a rate must be a positive number of hertz");
  }
  return Trigger::rate(hz);
}

NodeSpec readNodeSpec(const ConfigNode& entry, Trigger fallback) {
  NodeSpec spec;
  spec.name = entry["name"].asString();
  if (spec.name.empty()) {
    throw entry["name"].error("a node's name must not be empty");
  }
  if (auto inputs = entry.find("inputs")) {
    spec.inputs = inputs->asStrings();
  }
  if (auto outputs = entry.find("outputs")) {
    spec.outputs = outputs->asStrings();
  }
  const auto trigger = entry.find("trigger");
  spec.trigger = trigger ? readTrigger(*trigger) : fallback;
  return spec;
}

void NodeRegistry::add(std::string type, NodeFactory factory) {
  addConfigured(std::move(type),
                [factory = std::move(factory)](const ConfigNode& entry, const Sinks&) {
                  entry.allowOnly({"name", "type", "inputs", "outputs", "trigger", "params"});
                  ConfiguredNode built{readNodeSpec(entry), nullptr};
                  built.node = factory(paramsOf(entry));
                  if (!built.node) {
                    throw entry["type"].error("the factory of node type '" +
                                              entry["type"].asString() + "' made no node");
                  }
                  return built;
                });
}

void NodeRegistry::addConfigured(std::string type, ConfiguredNodeFactory factory) {
  if (factories_.count(type)) {
    throw StateError("world model node type '" + type + "' is registered already");
  }
  factories_.emplace(std::move(type), std::move(factory));
}

bool NodeRegistry::has(const std::string& type) const {
  return factories_.count(type) > 0;
}

std::vector<std::string> NodeRegistry::types() const {
  std::vector<std::string> out;
  for (const auto& [type, f] : factories_) {
    out.push_back(type);
  }
  return out;
}

ConfiguredNode NodeRegistry::create(const ConfigNode& entry, const Sinks& sinks) const {
  if (!entry.isMap()) {
    throw entry.error("a node must be a map with name and type");
  }
  const auto typeNode = entry["type"];
  const auto type = typeNode.asString();
  const auto it = factories_.find(type);
  if (it == factories_.end()) {
    throw typeNode.error("unknown node type '" + type + "' (known: " + typeList(types()) + ")");
  }
  return it->second(entry, sinks);
}

}  // namespace knowteam::worldmodel
