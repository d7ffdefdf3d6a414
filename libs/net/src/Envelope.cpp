#include "knowteam/net/Envelope.hpp"

#include <capnp/serialize.h>

#include <cstring>

#include "knowteam/core/Error.hpp"

namespace knowteam::net {
namespace {

void putU64(std::byte* at, std::uint64_t value) {
  for (int i = 0; i < 8; ++i) {
    at[i] = static_cast<std::byte>(value >> (8 * i));
  }
}

void putU32(std::byte* at, std::uint32_t value) {
  for (int i = 0; i < 4; ++i) {
    at[i] = static_cast<std::byte>(value >> (8 * i));
  }
}

// Writes topic, padding and header; returns where the header ends.
std::byte* writeHeader(const Envelope& envelope, std::uint8_t version, std::span<std::byte> out) {
  const std::size_t offset = Envelope::headerOffset(envelope.topic.size());
  std::memset(out.data(), 0, offset + Envelope::kHeaderBytes);
  std::memcpy(out.data(), envelope.topic.data(), envelope.topic.size());
  std::byte* header = out.data() + offset;
  std::memcpy(header, Envelope::kMagic, 4);
  header[4] = static_cast<std::byte>(version);
  putU64(header + 8, envelope.schemaId);
  putU64(header + 16, envelope.senderId);
  putU64(header + 24, envelope.sequence);
  return header + Envelope::kHeaderBytes;
}

}  // namespace

void checkTopic(std::string_view topic) {
  if (topic.size() > Envelope::kMaxTopicBytes) {
    throw InputError("topic is " + std::to_string(topic.size()) + " bytes; at most " +
                         std::to_string(Envelope::kMaxTopicBytes) + " are allowed",
                     Location::ofElement(std::string(topic.substr(0, 40)) + "..."));
  }
  if (topic.find('\0') != std::string_view::npos) {
    throw InputError("topic holds a NUL byte, which ends topics on the wire",
                     Location::ofElement(std::string(topic)));
  }
}

std::size_t encodedSize(std::string_view topic, capnp::MessageBuilder& message) {
  return Envelope::headerOffset(topic.size()) + Envelope::kHeaderBytes +
         capnp::computeSerializedSizeInWords(message) * sizeof(capnp::word);
}

void encodeEnvelope(const Envelope& envelope, capnp::MessageBuilder& message,
                    std::span<std::byte> out) {
  std::byte* body = writeHeader(envelope, Envelope::kVersion, out);
  const auto bodyBytes = static_cast<std::size_t>(out.data() + out.size() - body);
  kj::ArrayOutputStream stream(kj::arrayPtr(reinterpret_cast<kj::byte*>(body), bodyBytes));
  capnp::writeMessage(stream, message);
}

std::size_t segmentedHeadSize(std::string_view topic, std::size_t segments) {
  return Envelope::headerOffset(topic.size()) + Envelope::kHeaderBytes +
         Envelope::segmentTableBytes(segments);
}

void encodeSegmentedHead(const Envelope& envelope, Segments segments, std::span<std::byte> out) {
  std::byte* table = writeHeader(envelope, Envelope::kSegmentedVersion, out);
  std::memset(table, 0, Envelope::segmentTableBytes(segments.size()));
  putU32(table, static_cast<std::uint32_t>(segments.size() - 1));
  for (std::size_t i = 0; i < segments.size(); ++i) {
    putU32(table + 4 + 4 * i, static_cast<std::uint32_t>(segments[i].size()));
  }
}

}  // namespace knowteam::net
