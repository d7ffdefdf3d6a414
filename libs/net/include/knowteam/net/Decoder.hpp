#pragma once

#include <capnp/message.h>
#include <capnp/serialize.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "knowteam/net/DropReason.hpp"
#include "knowteam/net/Envelope.hpp"

namespace knowteam::net {

struct DecodeLimits {
  std::size_t maxMessageBytes = 64u << 20;
  unsigned nestingLimit = 64;
};

struct DecodeFailure {
  DropReason reason;
  std::string detail;  // what exactly was wrong, for the log
};

// One decoded frame. Reads the Cap'n Proto words in place when the frame is 8-aligned (zero
// copy), otherwise from an aligned copy. Views into the frame: the frame must outlive it.
class DecodedMessage {
 public:
  const Envelope& envelope() const { return envelope_; }
  capnp::MessageReader& reader() { return *reader_; }
  bool copied() const { return copied_; }
  std::size_t frameBytes() const { return frameBytes_; }

 private:
  friend class Decoder;
  Envelope envelope_;
  kj::Array<capnp::word> copy_;
  std::optional<capnp::FlatArrayMessageReader> reader_;
  bool copied_ = false;
  std::size_t frameBytes_ = 0;
};

// Checks and opens envelopes (Envelope.hpp). Never throws for bad input: every way a frame can be
// wrong comes back as a DecodeFailure, because frames come from the network.
class Decoder {
 public:
  explicit Decoder(DecodeLimits limits = {}) : limits_(limits) {}

  // On success `out` holds the message and nullopt is returned.
  std::optional<DecodeFailure> decode(std::span<const std::byte> frame, DecodedMessage& out) const;

 private:
  DecodeLimits limits_;
};

}  // namespace knowteam::net
