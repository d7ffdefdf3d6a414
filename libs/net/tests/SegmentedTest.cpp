// Segmented messages (envelope version 2): a header frame, then one frame per Cap'n Proto segment,
// sent from the builder's memory without a copy (docs/formats/net-envelope.md).
#include <capnp/message.h>
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "knowteam/net/Decoder.hpp"
#include "knowteam/net/Envelope.hpp"
#include "knowteam/net/test/TestMessages.capnp.h"

namespace knowteam::net {
namespace {

// One frame in its own buffer, `shift` bytes past an 8-aligned start.
struct Frame {
  std::vector<std::uint64_t> storage;
  std::size_t shift = 0;
  std::size_t size = 0;
  std::byte* data() { return reinterpret_cast<std::byte*>(storage.data()) + shift; }
};

Frame frameOf(const void* bytes, std::size_t size, std::size_t shift) {
  Frame f;
  f.shift = shift;
  f.size = size;
  f.storage.resize((size + shift) / 8 + 2);
  if (size > 0) {
    std::memcpy(f.data(), bytes, size);
  }
  return f;
}

struct Message {
  std::vector<Frame> frames;
  std::vector<std::span<const std::byte>> views() {
    std::vector<std::span<const std::byte>> v;
    for (auto& f : frames) {
      v.emplace_back(f.data(), f.size);
    }
    return v;
  }
  std::byte* table() {
    return frames[0].data() + Envelope::headerOffset(1) + Envelope::kHeaderBytes;
  }
};

// A greeting whose builder has a first segment of 4 words, so that its text and payload land in
// further segments; `shifts[i]` places frame i+1 (segment i) off alignment.
Message segmentedGreeting(std::size_t payloadBytes, std::vector<std::size_t> shifts = {}) {
  capnp::MallocMessageBuilder builder(4, capnp::AllocationStrategy::FIXED_SIZE);
  auto g = builder.initRoot<net::test::Greeting>();
  g.setFrom("donatello");
  g.setCount(11);
  auto payload = g.initPayload(static_cast<unsigned>(payloadBytes));
  for (std::size_t i = 0; i < payloadBytes; ++i) {
    payload[static_cast<unsigned>(i)] = static_cast<capnp::byte>(i * 7);
  }
  const Segments segments = builder.getSegmentsForOutput();
  std::vector<std::byte> head(segmentedHeadSize("t", segments.size()));
  encodeSegmentedHead(Envelope{"t", capnp::typeId<net::test::Greeting>(), 5, 9}, segments, head);
  Message m;
  m.frames.push_back(frameOf(head.data(), head.size(), 0));
  for (std::size_t i = 0; i < segments.size(); ++i) {
    m.frames.push_back(frameOf(segments[i].begin(), segments[i].size() * sizeof(capnp::word),
                               i < shifts.size() ? shifts[i] : 0));
  }
  return m;
}

void expectGreeting(DecodedMessage& out, std::size_t payloadBytes) {
  auto g = out.reader().getRoot<net::test::Greeting>();
  EXPECT_EQ(g.getFrom(), "donatello");
  EXPECT_EQ(g.getCount(), 11u);
  const auto payload = g.getPayload();  // once: every get counts against the traversal limit
  ASSERT_EQ(payload.size(), payloadBytes);
  for (std::size_t i = 0; i < payloadBytes; ++i) {
    ASSERT_EQ(payload[i], static_cast<capnp::byte>(i * 7)) << i;
  }
}

TEST(Segmented, SeveralSegmentsAreReadInPlace) {
  Message m = segmentedGreeting(1000);
  ASSERT_GE(m.frames.size(), 4u);  // the header frame and at least 3 segments
  DecodedMessage out;
  const auto views = m.views();
  ASSERT_FALSE(Decoder().decodeFrames(views, out).has_value());
  EXPECT_TRUE(out.segmented());
  EXPECT_EQ(out.segments(), m.frames.size() - 1);
  EXPECT_EQ(out.envelope().topic, "t");
  EXPECT_EQ(out.envelope().senderId, 5u);
  EXPECT_EQ(out.envelope().sequence, 9u);
  EXPECT_FALSE(out.copied());
  expectGreeting(out, 1000);
  // In place: the payload lies inside the last frame's buffer.
  const auto* payload = reinterpret_cast<const std::byte*>(
      out.reader().getRoot<net::test::Greeting>().getPayload().begin());
  Frame& last = m.frames.back();
  EXPECT_GE(payload, last.data());
  EXPECT_LT(payload, last.data() + last.size);
}

TEST(Segmented, UnalignedFramesAreCopiedAlignedOnesAreNot) {
  Message all = segmentedGreeting(1000, {1, 3, 5, 7, 2, 4, 6});
  DecodedMessage out;
  auto views = all.views();
  ASSERT_FALSE(Decoder().decodeFrames(views, out).has_value());
  std::size_t segmentBytes = 0;
  for (std::size_t i = 1; i < all.frames.size(); ++i) {
    segmentBytes += all.frames[i].size;
  }
  EXPECT_EQ(out.copiedBytes(), segmentBytes);
  expectGreeting(out, 1000);

  Message some = segmentedGreeting(1000, {0, 3});  // only segment 1 is off alignment
  views = some.views();
  ASSERT_FALSE(Decoder().decodeFrames(views, out).has_value());
  EXPECT_EQ(out.copiedBytes(), some.frames[2].size);
  expectGreeting(out, 1000);
}

TEST(Segmented, CorruptSegmentTablesAreNamedAndDropped) {
  const Decoder decoder(DecodeLimits{1u << 16});
  auto failureOf = [&](Message& m) {
    DecodedMessage out;
    const auto views = m.views();
    auto failure = decoder.decodeFrames(views, out);
    return failure ? *failure : DecodeFailure{static_cast<DropReason>(99), "decoded"};
  };
  auto expectCorrupt = [&](Message m, std::string_view detail) {
    const DecodeFailure f = failureOf(m);
    EXPECT_EQ(f.reason, DropReason::Corrupt) << f.detail;
    EXPECT_NE(f.detail.find(detail), std::string::npos) << f.detail;
  };

  Message m = segmentedGreeting(100);
  const std::size_t segments = m.frames.size() - 1;
  {
    Message more = m;  // the table claims one segment more than follow
    more.table()[0] = static_cast<std::byte>(segments);
    expectCorrupt(more, "");  // its table no longer fits the frame, or a frame is missing
  }
  {
    Message many = m;
    std::memset(many.table(), 0xff, 4);
    expectCorrupt(many, "at most 512");
  }
  {
    Message missing = m;
    missing.frames.pop_back();
    expectCorrupt(missing, std::to_string(segments - 1) + " frames follow");
  }
  {
    Message extra = m;
    extra.frames.push_back(frameOf("12345678", 8, 0));
    expectCorrupt(extra, "frames follow");
  }
  {
    Message size = m;  // segment 1 claims a word more than its frame has
    size.table()[8] = static_cast<std::byte>(static_cast<unsigned>(size.table()[8]) + 1);
    expectCorrupt(size, "segment 1 should be");
  }
  {
    Message empty = m;
    std::memset(empty.table() + 4, 0, 4);
    empty.frames[1].size = 0;
    expectCorrupt(empty, "first segment is empty");
  }
  {
    Message ragged = m;
    ragged.frames[2].size -= 3;
    expectCorrupt(ragged, "segment 1 should be");
  }
  {
    Message far = m;  // the root's far pointer names a segment that does not exist
    std::byte* root = far.frames[1].data();
    root[4] = std::byte{0x7f};
    const DecodeFailure f = failureOf(far);
    EXPECT_EQ(f.reason, DropReason::Corrupt) << f.detail;
  }
  {
    Message oneFrame = m;  // a version 1 envelope with frames after it
    oneFrame.frames[0].data()[Envelope::headerOffset(1) + 4] = std::byte{1};
    expectCorrupt(oneFrame, "version 1 envelope is one frame");
  }
  {
    Message cut = m;  // the header frame ends inside the table
    cut.frames[0].size -= 4;
    EXPECT_NE(failureOf(cut).detail, "decoded");
  }
  Message big = segmentedGreeting(70000);
  const DecodeFailure f = failureOf(big);
  EXPECT_EQ(f.reason, DropReason::Oversized);
  EXPECT_NE(f.detail.find("the limit is 65536"), std::string::npos) << f.detail;

  Message good = segmentedGreeting(100);
  EXPECT_EQ(failureOf(good).detail, "decoded");
}

}  // namespace
}  // namespace knowteam::net
