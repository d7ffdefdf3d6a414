#include "DecoderFuzzBody.hpp"

#include <capnp/pretty-print.h>

#include <cstring>
#include <vector>

#include "knowteam/net/Decoder.hpp"
#include "knowteam/net/schemas/EngineMessages.capnp.h"
#include "knowteam/net/schemas/NetStats.capnp.h"

namespace knowteam::net::fuzz {
namespace {

template <typename T>
bool readAs(DecodedMessage& message) {
  if (message.envelope().schemaId != capnp::typeId<T>()) {
    return false;
  }
  // Pretty-printing visits every field through the schema, as a careless handler might.
  (void)capnp::prettyPrint(message.reader().getRoot<T>()).flatten();
  return true;
}

}  // namespace

bool decodeOneFrame(const std::uint8_t* data, std::size_t size) {
  // Copied into a word-aligned buffer, then decoded both aligned and one byte off, so that the
  // in-place and the copying paths both run.
  std::vector<std::uint64_t> words(size / 8 + 2);
  auto* aligned = reinterpret_cast<std::byte*>(words.data());
  if (size > 0) {
    std::memcpy(aligned, data, size);
  }
  const Decoder decoder(DecodeLimits{1u << 20});
  DecodedMessage message;
  if (decoder.decode(std::span<const std::byte>(aligned, size), message)) {
    return false;
  }
  namespace s = knowteam::net::schema;
  try {
    readAs<s::PlanTreeInfo>(message) || readAs<s::AllocationAuthorityInfo>(message) ||
        readAs<s::SyncTalk>(message) || readAs<s::SyncReady>(message) ||
        readAs<s::SolverResult>(message) || readAs<s::RoleSwitch>(message) ||
        readAs<s::EngineInfo>(message) || readAs<s::AgentQuery>(message) ||
        readAs<s::AgentAnnouncement>(message) || readAs<s::NetStats>(message);
  } catch (const kj::Exception&) {
    // A Subscriber counts this as corrupt; what matters here is that it is an exception.
  }
  std::vector<std::byte> shifted(size + 1);
  if (size > 0) {
    std::memcpy(shifted.data() + 1, data, size);
  }
  DecodedMessage unaligned;
  (void)decoder.decode(std::span<const std::byte>(shifted.data() + 1, size), unaligned);
  return true;
}

}  // namespace knowteam::net::fuzz
