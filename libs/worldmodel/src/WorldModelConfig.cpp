// WorldModel::configure: the `worldModel:` section of an agent configuration
// (docs/formats/world-model.md).
#include <nlohmann/json.hpp>

#include "knowteam/core/ConfigNode.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/worldmodel/NodeRegistry.hpp"
#include "knowteam/worldmodel/WorldModel.hpp"

namespace knowteam::worldmodel {

namespace {

// Far beyond any history a node needs; a typo such as 1e9 would otherwise allocate gigabytes.
constexpr std::uint64_t kMaxCapacity = 1'000'000;

void addBufferFrom(WorldModel& model, const ConfigNode& item) {
  item.allowOnly({"name", "capacity", "maxAgeSeconds"});
  const auto nameNode = item["name"];
  const auto name = nameNode.asString();
  if (name.empty()) {
    throw nameNode.error("a buffer's name must not be empty");
  }
  if (model.hasBuffer(name)) {
    throw nameNode.error("there is a buffer named '" + name + "' already");
  }
  const auto capacityNode = item["capacity"];
  const auto capacity = capacityNode.asCount(1);
  if (capacity > kMaxCapacity) {
    throw capacityNode.error("capacity must be at most " + std::to_string(kMaxCapacity));
  }
  const auto age = item.find("maxAgeSeconds");
  const Duration maxAge = age ? age->asSeconds(0) : Duration::zero();
  model.addBuffer<nlohmann::json>(name, static_cast<std::size_t>(capacity), maxAge);
}

void addNodeFrom(WorldModel& model, const ConfigNode& item, const NodeRegistry& registry) {
  auto built = registry.create(item, model.sinks());
  try {
    model.addNode(std::move(built.spec), std::move(built.node));
  } catch (const InputError& e) {
    throw item.error(e.message());  // a missing buffer, a second writer, a cycle: at this node
  }
}

}  // namespace

void WorldModel::configure(const ConfigNode& section, const NodeRegistry& registry) {
  if (section.isNull()) {
    return;
  }
  section.allowOnly({"buffers", "nodes"});
  if (auto buffers = section.find("buffers")) {
    for (const auto& item : buffers->items()) {
      addBufferFrom(*this, item);
    }
  }
  if (auto nodes = section.find("nodes")) {
    for (const auto& item : nodes->items()) {
      addNodeFrom(*this, item, registry);
    }
  }
}

}  // namespace knowteam::worldmodel
