#pragma once

#include <capnp/message.h>

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "knowteam/engine/team/TeamChannel.hpp"

namespace knowteam::net {

// The engine's team messages (plain C++ values) to and from their wire form
// (schemas/EngineMessages.capnp), each on its own topic.
std::string_view topicOf(const engine::TeamMessage& message);
const std::vector<std::string_view>& engineTopics();
// The schema ids of the engine messages' wire forms.
const std::vector<std::uint64_t>& engineSchemaIds();
// Writes `message` as the root of `builder`; returns the schema id of the root.
std::uint64_t encode(const engine::TeamMessage& message, capnp::MessageBuilder& builder);
// nullopt for a schema that is no engine message.
std::optional<engine::TeamMessage> decode(std::uint64_t schemaId, capnp::MessageReader& reader);

}  // namespace knowteam::net
