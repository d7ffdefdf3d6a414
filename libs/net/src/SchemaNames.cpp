#include "knowteam/net/SchemaNames.hpp"

#include <fmt/format.h>

#include "knowteam/net/schemas/EngineMessages.capnp.h"
#include "knowteam/net/schemas/NetStats.capnp.h"

namespace knowteam::net {

SchemaNames SchemaNames::withKnownSchemas() {
  namespace s = knowteam::net::schema;
  SchemaNames names;
  names.add<s::NetStats>();
  names.add<s::PlanTreeInfo>();
  names.add<s::AllocationAuthorityInfo>();
  names.add<s::SyncTalk>();
  names.add<s::SyncReady>();
  names.add<s::SolverResult>();
  names.add<s::RoleSwitch>();
  names.add<s::EngineInfo>();
  names.add<s::AgentQuery>();
  names.add<s::AgentAnnouncement>();
  return names;
}

void SchemaNames::add(capnp::Schema schema) {
  const auto proto = schema.getProto();
  const std::string display = proto.getDisplayName().cStr();
  names_[proto.getId()] = display.substr(proto.getDisplayNamePrefixLength());
}

std::string SchemaNames::nameOf(std::uint64_t schemaId) const {
  const auto it = names_.find(schemaId);
  return it != names_.end() ? it->second : fmt::format("{:#018x}", schemaId);
}

}  // namespace knowteam::net
