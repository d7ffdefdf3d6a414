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

std::uint32_t getU32(const std::byte* at) {
  std::uint32_t value = 0;
  for (int i = 3; i >= 0; --i) {
    value = (value << 8) | static_cast<std::uint32_t>(at[i]);
  }
  return value;
}

bool aligned(const std::byte* at) {
  return reinterpret_cast<std::uintptr_t>(at) % alignof(capnp::word) == 0;
}

// Checks the root and walks every pointer once, checking bounds, so handlers never meet a
// broken message. Throws kj::Exception for a broken one.
std::optional<DecodeFailure> validateRoot(capnp::MessageReader& reader) {
  auto root = reader.getRoot<capnp::AnyPointer>();
  if (root.getPointerType() != capnp::PointerType::STRUCT) {
    return DecodeFailure{DropReason::Corrupt, "the root is not a struct"};
  }
  (void)root.targetSize();
  return std::nullopt;
}

}  // namespace

std::optional<DecodeFailure> Decoder::decode(std::span<const std::byte> frame,
                                             DecodedMessage& out) const {
  const std::span<const std::byte> frames[] = {frame};
  return decodeFrames(frames, out);
}

std::optional<DecodeFailure> Decoder::decodeFrames(
    std::span<const std::span<const std::byte>> frames, DecodedMessage& out) const {
  out.flat_.reset();
  out.segmented_.reset();
  out.copy_ = nullptr;
  out.copiedBytes_ = 0;
  out.segmentCount_ = 0;
  out.frameBytes_ = 0;
  for (const auto& f : frames) {
    out.frameBytes_ += f.size();
  }
  if (out.frameBytes_ > limits_.maxMessageBytes) {
    return DecodeFailure{
        DropReason::Oversized,
        fmt::format("{} bytes, the limit is {}", out.frameBytes_, limits_.maxMessageBytes)};
  }
  if (frames.empty()) {
    return DecodeFailure{DropReason::Truncated, "no frame"};
  }
  const std::span<const std::byte> frame = frames[0];
  const auto* begin = reinterpret_cast<const char*>(frame.data());
  const std::size_t searched = std::min(frame.size(), Envelope::kMaxTopicBytes + 1);
  const void* nul = searched == 0 ? nullptr : std::memchr(begin, 0, searched);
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
  const auto version = static_cast<std::uint8_t>(header[4]);
  if (version != Envelope::kVersion && version != Envelope::kSegmentedVersion) {
    return DecodeFailure{DropReason::UnsupportedVersion,
                         fmt::format("envelope version {}, this build reads {} and {}",
                                     static_cast<unsigned>(version), Envelope::kVersion,
                                     Envelope::kSegmentedVersion)};
  }
  out.envelope_ = Envelope{std::string_view(begin, topicBytes), getU64(header + 8),
                           getU64(header + 16), getU64(header + 24)};
  const std::span<const std::byte> rest = frame.subspan(offset + Envelope::kHeaderBytes);
  try {
    if (version == Envelope::kVersion) {
      if (frames.size() != 1) {
        return DecodeFailure{
            DropReason::Corrupt,
            fmt::format("a version 1 envelope is one frame, not {}", frames.size())};
      }
      return decodeFlat(rest, out);
    }
    return decodeSegmented(rest, frames.subspan(1), out);
  } catch (const kj::Exception& e) {
    out.flat_.reset();
    out.segmented_.reset();
    return DecodeFailure{DropReason::Corrupt, e.getDescription().cStr()};
  }
}

capnp::ReaderOptions Decoder::readerOptions(std::size_t words) const {
  capnp::ReaderOptions options;
  // The validation visits every word once and handlers read them again, perhaps more than
  // once; a hostile message that points many times at the same words is stopped at 8 visits.
  options.traversalLimitInWords = words * 8 + 1024;
  options.nestingLimit = static_cast<int>(limits_.nestingLimit);
  return options;
}

std::optional<DecodeFailure> Decoder::decodeFlat(std::span<const std::byte> body,
                                                 DecodedMessage& out) const {
  if (body.size() % sizeof(capnp::word) != 0) {
    return DecodeFailure{DropReason::Corrupt,
                         fmt::format("message body of {} bytes is not whole words", body.size())};
  }
  const std::size_t words = body.size() / sizeof(capnp::word);
  kj::ArrayPtr<const capnp::word> view;
  if (aligned(body.data())) {
    view = kj::arrayPtr(reinterpret_cast<const capnp::word*>(body.data()), words);
  } else {
    out.copy_ = kj::heapArray<capnp::word>(words);
    std::memcpy(out.copy_.begin(), body.data(), body.size());
    view = out.copy_.asPtr();
    out.copiedBytes_ = body.size();
  }
  out.flat_.emplace(view, readerOptions(words));
  out.segmentCount_ = std::size_t{getU32(body.data())} + 1;  // the reader checked the table
  if (auto failure = validateRoot(*out.flat_)) {
    out.flat_.reset();
    return failure;
  }
  return std::nullopt;
}

std::optional<DecodeFailure> Decoder::decodeSegmented(
    std::span<const std::byte> table, std::span<const std::span<const std::byte>> segments,
    DecodedMessage& out) const {
  if (table.size() < 4) {
    return DecodeFailure{DropReason::Truncated, "the segment table is missing"};
  }
  const std::size_t count = std::size_t{getU32(table.data())} + 1;
  if (count > Envelope::kMaxSegments) {
    return DecodeFailure{DropReason::Corrupt, fmt::format("{} segments, at most {} are allowed",
                                                          count, Envelope::kMaxSegments)};
  }
  if (table.size() != Envelope::segmentTableBytes(count)) {
    return DecodeFailure{DropReason::Corrupt,
                         fmt::format("a table of {} segments takes {} bytes, the frame has {}",
                                     count, Envelope::segmentTableBytes(count), table.size())};
  }
  if (segments.size() != count) {
    return DecodeFailure{DropReason::Corrupt,
                         fmt::format("the segment table names {} segments, {} frames follow", count,
                                     segments.size())};
  }
  std::size_t words = 0;
  std::size_t unalignedWords = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t size = getU32(table.data() + 4 + 4 * i);
    if (segments[i].size() != size * sizeof(capnp::word)) {
      return DecodeFailure{DropReason::Corrupt,
                           fmt::format("segment {} should be {} words, its frame has {} bytes", i,
                                       size, segments[i].size())};
    }
    if (i == 0 && size == 0) {
      return DecodeFailure{DropReason::Corrupt, "the first segment is empty (no root pointer)"};
    }
    words += size;
    if (size > 0 && !aligned(segments[i].data())) {
      unalignedWords += size;
    }
  }
  if (unalignedWords > 0) {
    out.copy_ = kj::heapArray<capnp::word>(unalignedWords);
  }
  out.segmentViews_.clear();
  capnp::word* next = out.copy_.begin();
  for (const auto& segment : segments) {
    const std::size_t size = segment.size() / sizeof(capnp::word);
    if (size == 0 || aligned(segment.data())) {
      out.segmentViews_.push_back(
          kj::arrayPtr(reinterpret_cast<const capnp::word*>(segment.data()), size));
    } else {
      std::memcpy(next, segment.data(), segment.size());
      out.segmentViews_.push_back(kj::arrayPtr(next, size));
      next += size;
      out.copiedBytes_ += segment.size();
    }
  }
  out.segmentCount_ = count;
  out.segmented_.emplace(kj::arrayPtr(out.segmentViews_.data(), out.segmentViews_.size()),
                         readerOptions(words));
  if (auto failure = validateRoot(*out.segmented_)) {
    out.segmented_.reset();
    return failure;
  }
  return std::nullopt;
}

}  // namespace knowteam::net
