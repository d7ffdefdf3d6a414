#pragma once

#include <array>
#include <cstddef>
#include <string_view>

namespace knowteam::net {

// Why a subscriber discarded a message. Each kind is counted and logged the first time it occurs.
enum class DropReason : std::size_t {
  Truncated,           // shorter than topic + header, or the topic has no terminating NUL
  BadMagic,            // not a KnowTeam envelope
  UnsupportedVersion,  // an envelope version this build does not read
  Oversized,           // larger than the subscriber's maxMessageBytes
  Corrupt,             // the Cap'n Proto message fails validation
  UnknownType,         // no handler for its schema id
  HandlerFailed,       // the handler threw
};

inline constexpr std::size_t kDropReasonCount = 7;

std::string_view toString(DropReason reason);

}  // namespace knowteam::net
