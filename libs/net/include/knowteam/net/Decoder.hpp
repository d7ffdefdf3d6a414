#pragma once

#include <capnp/message.h>
#include <capnp/serialize.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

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

// One decoded message (one frame, or a header frame and a frame per segment). Reads the
// Cap'n Proto words in place where a frame is 8-aligned (zero copy), otherwise from an aligned
// copy. Views into the frames: the frames must outlive it.
class DecodedMessage {
 public:
  const Envelope& envelope() const { return envelope_; }
  capnp::MessageReader& reader() {
    return flat_ ? static_cast<capnp::MessageReader&>(*flat_) : *segmented_;
  }
  bool copied() const { return copiedBytes_ > 0; }  // some words were copied
  std::size_t copiedBytes() const { return copiedBytes_; }
  std::size_t frameBytes() const { return frameBytes_; }  // of all frames
  std::size_t segments() const { return segmentCount_; }
  bool segmented() const { return segmented_.has_value(); }

 private:
  friend class Decoder;
  Envelope envelope_;
  kj::Array<capnp::word> copy_;
  std::vector<kj::ArrayPtr<const capnp::word>> segmentViews_;
  std::optional<capnp::FlatArrayMessageReader> flat_;
  std::optional<capnp::SegmentArrayMessageReader> segmented_;
  std::size_t copiedBytes_ = 0;
  std::size_t frameBytes_ = 0;
  std::size_t segmentCount_ = 0;
};

// Checks and opens envelopes (Envelope.hpp). Never throws for bad input: every way a frame can be
// wrong comes back as a DecodeFailure, because frames come from the network.
class Decoder {
 public:
  explicit Decoder(DecodeLimits limits = {}) : limits_(limits) {}

  // On success `out` holds the message and nullopt is returned. A message of one frame.
  std::optional<DecodeFailure> decode(std::span<const std::byte> frame, DecodedMessage& out) const;
  // The frames of one ZeroMQ message: version 1 is exactly one frame, version 2 (segmented) is
  // the header frame and one frame per segment of its segment table.
  std::optional<DecodeFailure> decodeFrames(std::span<const std::span<const std::byte>> frames,
                                            DecodedMessage& out) const;

 private:
  std::optional<DecodeFailure> decodeFlat(std::span<const std::byte> body,
                                          DecodedMessage& out) const;
  std::optional<DecodeFailure> decodeSegmented(std::span<const std::byte> table,
                                               std::span<const std::span<const std::byte>> frames,
                                               DecodedMessage& out) const;
  capnp::ReaderOptions readerOptions(std::size_t words) const;

  DecodeLimits limits_;
};

}  // namespace knowteam::net
