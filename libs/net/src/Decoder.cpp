#include "knowteam/net/Decoder.hpp"

#include <capnp/any.h>
#include <fmt/format.h>

#include <cstring>

namespace knowteam::net {
namespace {

std::uint64_t getU64(const std::byte* at) {
  std::uint64_t value = 0;
  for (int i = 7; i >= 0; --i) {
    value = (value << 8) | static_cast<std::uint64_t>(at[i]);
  }
  return value;
}

}  // namespace

std::optional<DecodeFailure> Decoder::decode(std::span<const std::byte> frame,
                                             DecodedMessage& out) const {
  out.reader_.reset();
  out.copy_ = nullptr;
  out.copied_ = false;
  out.frameBytes_ = frame.size();
  if (frame.size() > limits_.maxMessageBytes) {
    return DecodeFailure{DropReason::Oversized, fmt::format("{} bytes, the limit is {}",
                                                            frame.size(), limits_.maxMessageBytes)};
  }
  const auto* begin = reinterpret_cast<const char*>(frame.data());
  const std::size_t searched = std::min(frame.size(), Envelope::kMaxTopicBytes + 1);
  const void* nul = std::memchr(begin, 0, searched);
  if (nul == nullptr) {
    return DecodeFailure{DropReason::Truncated,
                         fmt::format("no topic terminator in the first {} bytes", searched)};
  }
  const auto topicBytes = static_cast<std::size_t>(static_cast<const char*>(nul) - begin);
  const std::size_t offset = Envelope::headerOffset(topicBytes);
  if (frame.size() < offset + Envelope::kHeaderBytes + sizeof(capnp::word)) {
    return DecodeFailure{DropReason::Truncated,
                         fmt::format("{} bytes end before the header and message", frame.size())};
  }
  const std::byte* header = frame.data() + offset;
  if (std::memcmp(header, Envelope::kMagic, 4) != 0) {
    return DecodeFailure{DropReason::BadMagic, "the header does not start with 'KTNM'"};
  }
  if (static_cast<std::uint8_t>(header[4]) != Envelope::kVersion) {
    return DecodeFailure{DropReason::UnsupportedVersion,
                         fmt::format("envelope version {}, this build reads {}",
                                     static_cast<unsigned>(header[4]), Envelope::kVersion)};
  }
  const std::byte* body = header + Envelope::kHeaderBytes;
  const std::size_t bodyBytes = frame.size() - offset - Envelope::kHeaderBytes;
  if (bodyBytes % sizeof(capnp::word) != 0) {
    return DecodeFailure{DropReason::Corrupt,
                         fmt::format("message body of {} bytes is not whole words", bodyBytes)};
  }
  out.envelope_ = Envelope{std::string_view(begin, topicBytes), getU64(header + 8),
                           getU64(header + 16), getU64(header + 24)};

  const std::size_t words = bodyBytes / sizeof(capnp::word);
  kj::ArrayPtr<const capnp::word> view;
  if (reinterpret_cast<std::uintptr_t>(body) % alignof(capnp::word) == 0) {
    view = kj::arrayPtr(reinterpret_cast<const capnp::word*>(body), words);
  } else {
    out.copy_ = kj::heapArray<capnp::word>(words);
    std::memcpy(out.copy_.begin(), body, bodyBytes);
    view = out.copy_.asPtr();
    out.copied_ = true;
  }

  capnp::ReaderOptions options;
  // The validation below visits every word once and handlers read them again, perhaps more than
  // once; a hostile message that points many times at the same words is stopped at 8 visits.
  options.traversalLimitInWords = words * 8 + 1024;
  options.nestingLimit = static_cast<int>(limits_.nestingLimit);
  try {
    out.reader_.emplace(view, options);
    auto root = out.reader_->getRoot<capnp::AnyPointer>();
    if (root.getPointerType() != capnp::PointerType::STRUCT) {
      out.reader_.reset();
      return DecodeFailure{DropReason::Corrupt, "the root is not a struct"};
    }
    // Walks every pointer once, checking bounds, so handlers never meet a broken message.
    (void)root.targetSize();
  } catch (const kj::Exception& e) {
    out.reader_.reset();
    return DecodeFailure{DropReason::Corrupt, e.getDescription().cStr()};
  }
  return std::nullopt;
}

}  // namespace knowteam::net
