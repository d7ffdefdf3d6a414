#pragma once

#include <capnp/schema.h>

#include <cstdint>
#include <map>
#include <string>

namespace knowteam::net {

// Names for schema ids, so a monitor can say "PlanTreeInfo" instead of 0x9a3f.... A value: each
// tool makes its own and adds the types it knows.
class SchemaNames {
 public:
  // Knows libs/net's own schemas: NetStats and the engine messages.
  static SchemaNames withKnownSchemas();

  template <typename T>
  void add() {
    add(capnp::Schema::from<T>());
  }
  void add(capnp::Schema schema);
  // The short name, or the id in hex when unknown.
  std::string nameOf(std::uint64_t schemaId) const;

 private:
  std::map<std::uint64_t, std::string> names_;
};

}  // namespace knowteam::net
