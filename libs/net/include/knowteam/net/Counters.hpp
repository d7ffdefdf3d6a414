#pragma once

#include <array>
#include <cstdint>

#include "knowteam/net/DropReason.hpp"

namespace knowteam::net {

// What a publisher did so far. A snapshot: plain values, taken at one moment.
struct PublisherCounters {
  std::uint64_t sent = 0;     // messages handed to ZeroMQ
  std::uint64_t dropped = 0;  // refused: oversized, or ZeroMQ would not take them
  std::uint64_t bytes = 0;    // bytes handed to ZeroMQ, envelope included
};

// What a subscriber did so far.
struct SubscriberCounters {
  std::uint64_t received = 0;  // messages delivered to a handler
  std::uint64_t dropped = 0;   // discarded; droppedBy says why
  std::uint64_t bytes = 0;     // bytes of every frame that arrived, dropped ones included
  std::uint64_t lost = 0;      // gaps in the senders' sequence numbers
  std::uint64_t zeroCopy = 0;  // delivered straight from ZeroMQ's buffer
  std::uint64_t copied = 0;    // some or all of it from an aligned copy (a frame was not 8-aligned)
  std::uint64_t copiedBytes = 0;  // bytes of Cap'n Proto words copied for that
  std::array<std::uint64_t, kDropReasonCount> droppedBy{};

  std::uint64_t droppedFor(DropReason reason) const {
    return droppedBy[static_cast<std::size_t>(reason)];
  }
};

}  // namespace knowteam::net
