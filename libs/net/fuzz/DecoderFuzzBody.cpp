#include "DecoderFuzzBody.hpp"

#include <capnp/pretty-print.h>

#include <cstring>
#include <span>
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

void readEveryField(DecodedMessage& message) {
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
}

// The frames of the input, each in a buffer of its own at `shift` bytes past an 8-aligned start
// (ZeroMQ gives aligned buffers for large frames and arbitrary ones inside its receive batch).
struct Frames {
  std::vector<std::vector<std::uint64_t>> storage;
  std::vector<std::span<const std::byte>> views;

  Frames(std::span<const std::byte> input, std::size_t shift) {
    const auto* separator = reinterpret_cast<const std::byte*>(kFrameSeparator.data());
    std::size_t start = 0;
    while (true) {
      std::size_t end = start;
      while (end + kFrameSeparator.size() <= input.size() &&
             std::memcmp(input.data() + end, separator, kFrameSeparator.size()) != 0) {
        ++end;
      }
      const bool last = end + kFrameSeparator.size() > input.size();
      if (last) {
        end = input.size();
      }
      add(input.subspan(start, end - start), views.empty() ? 0 : shift);
      if (last) {
        break;
      }
      start = end + kFrameSeparator.size();
    }
  }

  void add(std::span<const std::byte> bytes, std::size_t shift) {
    auto& buffer = storage.emplace_back((bytes.size() + shift) / 8 + 2);
    std::byte* at = reinterpret_cast<std::byte*>(buffer.data()) + shift;
    if (!bytes.empty()) {
      std::memcpy(at, bytes.data(), bytes.size());
    }
    views.emplace_back(at, bytes.size());
  }
};

}  // namespace

bool decodeMessage(const std::uint8_t* data, std::size_t size) {
  const std::span input(reinterpret_cast<const std::byte*>(data), size);
  const Decoder decoder(DecodeLimits{1u << 20});
  // Decoded with every frame aligned, then once more with the frames one byte off (the first
  // frame too when there is only one), so that the in-place and the copying paths both run.
  Frames aligned(input, 0);
  DecodedMessage message;
  const bool decoded = !decoder.decodeFrames(aligned.views, message).has_value();
  if (decoded) {
    readEveryField(message);
  }
  Frames shifted(input, 1);
  if (shifted.views.size() == 1) {
    shifted.storage.clear();
    shifted.views.clear();
    shifted.add(input, 1);
  }
  DecodedMessage unaligned;
  if (!decoder.decodeFrames(shifted.views, unaligned).has_value()) {
    readEveryField(unaligned);
  }
  return decoded;
}

}  // namespace knowteam::net::fuzz
