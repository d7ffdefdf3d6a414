// The mappings as configuration knows them (docs/formats/world-model.md).
#include <cctype>

#include "knowteam/core/Error.hpp"
#include "knowteam/worldmodel/Mappings.hpp"
#include "knowteam/worldmodel/NodeRegistry.hpp"

namespace knowteam::worldmodel {

namespace {

bool isFieldPath(const std::string& s) {
  bool start = true;
  for (const char c : s) {
    const bool letter = std::isalpha(static_cast<unsigned char>(c)) || c == '_';
    if (c == '.') {
      if (start) {
        return false;
      }
      start = true;
    } else if (letter || (!start && std::isdigit(static_cast<unsigned char>(c)))) {
      start = false;
    } else {
      return false;
    }
  }
  return !s.empty() && !start;
}

// `buffer` becomes the node's one input; the mapping has no outputs.
NodeSpec mappingSpec(const ConfigNode& entry, std::string& buffer) {
  buffer = entry["buffer"].asString();
  NodeSpec spec = readNodeSpec(entry);
  spec.inputs = {buffer};
  if (spec.trigger.kind() == Trigger::Kind::OnDemand) {
    throw entry["trigger"].error("a mapping writes no buffer, so it cannot run on demand");
  }
  return spec;
}

std::string keyField(const ConfigNode& entry) {
  const auto key = entry.find("key");
  if (!key) {
    return {};
  }
  auto field = key->asString();
  if (!isFieldPath(field)) {
    throw key->error("key must name a field such as cup or pose.id, not '" + field + "'");
  }
  return field;
}

AtomTemplate atomOf(const ConfigNode& entry) {
  const auto atom = entry["atom"];
  try {
    return AtomTemplate::parse(atom.asString());
  } catch (const InputError& e) {
    throw atom.error(e.message());
  }
}

NodeRegistry::ConfiguredNodeFactory atomMapping(KnowledgeTarget target) {
  return [target](const ConfigNode& entry, const Sinks& sinks) {
    entry.allowOnly({"name", "type", "buffer", "key", "atom", "trigger"});
    if (!sinks.knowledge) {
      throw entry["type"].error("a mapping of type " + entry["type"].asString() +
                                " needs a knowledge base, and this world model has none");
    }
    std::string buffer;
    ConfiguredNode built{mappingSpec(entry, buffer), nullptr};
    auto key = keyField(entry);
    auto atom = atomOf(entry);
    built.node = target == KnowledgeTarget::External
                     ? externalMapping(std::move(buffer), std::move(key), std::move(atom))
                     : factMapping(std::move(buffer), std::move(key), std::move(atom));
    return built;
  };
}

ConfiguredNode boardMapping(const ConfigNode& entry, const Sinks& sinks) {
  entry.allowOnly({"name", "type", "buffer", "key", "trigger"});
  if (!sinks.blackboard) {
    throw entry["type"].error(
        "a mapping of type blackboard needs a blackboard, and this world model has none");
  }
  std::string buffer;
  ConfiguredNode built{mappingSpec(entry, buffer), nullptr};
  const auto key = entry["key"].asString();
  if (key.empty()) {
    throw entry["key"].error("the blackboard key must not be empty");
  }
  built.node = blackboardMapping(std::move(buffer), key);
  return built;
}

}  // namespace

NodeRegistry NodeRegistry::withStandardNodes() {
  NodeRegistry registry;
  registry.addConfigured("external", atomMapping(KnowledgeTarget::External));
  registry.addConfigured("facts", atomMapping(KnowledgeTarget::Fact));
  registry.addConfigured("blackboard", boardMapping);
  return registry;
}

}  // namespace knowteam::worldmodel
