#pragma once

#include <capnp/message.h>
#include <kj/array.h>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace knowteam::net {

// The wire format of one KnowTeam message (docs/formats/net-envelope.md). Version 1, one frame:
//
//   topic bytes | 0x00 | zero padding to a multiple of 8 | 32-byte header | Cap'n Proto message
//
// Version 2, segmented: the first frame ends with the Cap'n Proto segment table instead of the
// message, and each segment follows as a frame of its own (sent from the builder's memory):
//
//   frame 0: topic | 0x00 | padding | 32-byte header | segment table;  frame 1+i: segment i
//
// The topic comes first and ends with a NUL so that ZeroMQ's prefix filter, given "topic\0",
// matches exactly one topic. The header carries the root struct's schema id, so the receiver learns
// the type at runtime. Everything after the topic starts at a multiple of 8, so the Cap'n Proto
// words can be read in place whenever ZeroMQ's buffer itself is 8-aligned.
struct Envelope {
  static constexpr std::uint8_t kMagic[4] = {'K', 'T', 'N', 'M'};
  static constexpr std::uint8_t kVersion = 1;           // one frame
  static constexpr std::uint8_t kSegmentedVersion = 2;  // header frame, then a frame per segment
  static constexpr std::size_t kMaxSegments = 512;      // as capnp's stream reader allows
  static constexpr std::size_t kHeaderBytes = 32;
  static constexpr std::size_t kMaxTopicBytes = 255;

  std::string_view topic;
  std::uint64_t schemaId = 0;  // capnp::typeId<T>() of the root struct
  std::uint64_t senderId = 0;  // random per publisher, so a subscriber can tell senders apart
  std::uint64_t sequence = 0;  // 1, 2, 3, ... per publisher; gaps are lost messages

  // Offset of the header: the topic, its NUL and the padding.
  static std::size_t headerOffset(std::size_t topicBytes) {
    return (topicBytes + 1 + 7) & ~std::size_t{7};
  }
  // Bytes of a segment table for this many segments (as capnp's stream framing writes it).
  static std::size_t segmentTableBytes(std::size_t segments) {
    return (segments / 2 + 1) * sizeof(capnp::word);
  }
};

using Segments = kj::ArrayPtr<const kj::ArrayPtr<const capnp::word>>;

// Throws InputError when the topic is too long or holds a NUL byte.
void checkTopic(std::string_view topic);

// Bytes that encodeEnvelope() writes for this topic and message.
std::size_t encodedSize(std::string_view topic, capnp::MessageBuilder& message);

// Writes the frame into `out`, which must be exactly encodedSize() bytes.
void encodeEnvelope(const Envelope& envelope, capnp::MessageBuilder& message,
                    std::span<std::byte> out);

// Bytes of the first frame of a segmented (version 2) message.
std::size_t segmentedHeadSize(std::string_view topic, std::size_t segments);

// Writes the first frame of a segmented message into `out` (exactly segmentedHeadSize() bytes);
// the segments themselves follow as frames of their own.
void encodeSegmentedHead(const Envelope& envelope, Segments segments, std::span<std::byte> out);

}  // namespace knowteam::net
