#include <capnp/message.h>
#include <capnp/serialize.h>
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "NetTestSupport.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/core/Logger.hpp"
#include "knowteam/net/Decoder.hpp"
#include "knowteam/net/Envelope.hpp"
#include "knowteam/net/Subscriber.hpp"
#include "knowteam/net/test/TestMessages.capnp.h"

namespace knowteam::net {
namespace {

using namespace std::chrono_literals;

// A frame in a 16-byte-aligned buffer, `shift` bytes after the aligned start.
struct Frame {
  std::vector<std::uint64_t> storage;
  std::size_t shift = 0;
  std::size_t size = 0;
  std::byte* data() { return reinterpret_cast<std::byte*>(storage.data()) + shift; }
  std::span<const std::byte> span() { return {data(), size}; }
};

Frame encodeGreeting(std::string_view topic, std::string_view from, std::size_t shift = 0) {
  capnp::MallocMessageBuilder message;
  auto g = message.initRoot<net::test::Greeting>();
  g.setFrom(std::string(from));
  g.setCount(7);
  Frame frame;
  frame.shift = shift;
  frame.size = encodedSize(topic, message);
  frame.storage.resize(frame.size / 8 + 2);
  encodeEnvelope(Envelope{topic, capnp::typeId<net::test::Greeting>(), 42, 3}, message,
                 std::span(frame.data(), frame.size));
  return frame;
}

TEST(Decoder, RoundTripReadsInPlaceWhenAligned) {
  Frame frame = encodeGreeting("robot/1", "leonardo");
  EXPECT_EQ(frame.size % 8, 0u);
  DecodedMessage out;
  ASSERT_FALSE(Decoder().decode(frame.span(), out).has_value());
  EXPECT_EQ(out.envelope().topic, "robot/1");
  EXPECT_EQ(out.envelope().schemaId, capnp::typeId<net::test::Greeting>());
  EXPECT_EQ(out.envelope().senderId, 42u);
  EXPECT_EQ(out.envelope().sequence, 3u);
  EXPECT_FALSE(out.copied());
  auto g = out.reader().getRoot<net::test::Greeting>();
  EXPECT_EQ(g.getFrom(), "leonardo");
  EXPECT_EQ(g.getCount(), 7u);
}

TEST(Decoder, CopiesWhenTheBufferIsNotAligned) {
  Frame aligned = encodeGreeting("t", "raphael");
  Frame shifted;
  shifted.shift = 3;
  shifted.size = aligned.size;
  shifted.storage.resize(aligned.storage.size() + 1);
  std::memcpy(shifted.data(), aligned.data(), aligned.size);
  DecodedMessage out;
  ASSERT_FALSE(Decoder().decode(shifted.span(), out).has_value());
  EXPECT_TRUE(out.copied());
  EXPECT_EQ(out.reader().getRoot<net::test::Greeting>().getFrom(), "raphael");
}

TEST(Decoder, EveryKindOfBadFrameIsNamed) {
  const Decoder decoder(DecodeLimits{4096});
  DecodedMessage out;
  auto reasonOf = [&](Frame& f) {
    auto failure = decoder.decode(f.span(), out);
    return failure ? failure->reason : static_cast<DropReason>(99);
  };

  Frame empty;
  empty.storage.resize(1);
  EXPECT_EQ(reasonOf(empty), DropReason::Truncated);

  Frame noNul;
  noNul.storage.assign(64, 0x4141414141414141ull);
  noNul.size = 400;
  EXPECT_EQ(reasonOf(noNul), DropReason::Truncated);

  Frame cut = encodeGreeting("t", "x");
  cut.size = Envelope::headerOffset(1) + 10;
  EXPECT_EQ(reasonOf(cut), DropReason::Truncated);

  Frame magic = encodeGreeting("t", "x");
  magic.data()[Envelope::headerOffset(1)] = std::byte{'X'};
  EXPECT_EQ(reasonOf(magic), DropReason::BadMagic);

  Frame version = encodeGreeting("t", "x");
  version.data()[Envelope::headerOffset(1) + 4] = std::byte{9};
  auto failure = decoder.decode(version.span(), out);
  ASSERT_TRUE(failure);
  EXPECT_EQ(failure->reason, DropReason::UnsupportedVersion);
  EXPECT_NE(failure->detail.find("version 9"), std::string::npos);

  Frame big;
  big.storage.resize(1000);
  big.size = 8000;
  failure = decoder.decode(big.span(), out);
  ASSERT_TRUE(failure);
  EXPECT_EQ(failure->reason, DropReason::Oversized);
  EXPECT_NE(failure->detail.find("8000 bytes, the limit is 4096"), std::string::npos);

  Frame ragged = encodeGreeting("t", "x");
  ragged.size -= 3;
  EXPECT_EQ(reasonOf(ragged), DropReason::Corrupt);

  // A segment table that claims more words than the frame holds.
  Frame segments = encodeGreeting("t", "x");
  const std::size_t body = Envelope::headerOffset(1) + Envelope::kHeaderBytes;
  segments.data()[body + 4] = std::byte{0xff};
  EXPECT_EQ(reasonOf(segments), DropReason::Corrupt);

  // A root pointer that points far outside the segment.
  Frame pointer = encodeGreeting("t", "x");
  pointer.data()[body + 8 + 3] = std::byte{0x7f};
  EXPECT_EQ(reasonOf(pointer), DropReason::Corrupt);
}

TEST(Decoder, TopicRules) {
  EXPECT_NO_THROW(checkTopic(""));
  EXPECT_NO_THROW(checkTopic(std::string(255, 'a')));
  EXPECT_THROW(checkTopic(std::string(256, 'a')), InputError);
  EXPECT_THROW(checkTopic(std::string("a\0", 2)), InputError);
  EXPECT_EQ(Envelope::headerOffset(0), 8u);
  EXPECT_EQ(Envelope::headerOffset(7), 8u);
  EXPECT_EQ(Envelope::headerOffset(8), 16u);
}

// A raw ZeroMQ publisher sends what a broken or hostile peer might; the subscriber counts each
// kind, logs each kind once, drops them, and keeps delivering good messages.
TEST(Decoder, SubscriberCountsLogsOnceAndDropsBadMessages) {
  Context context;
  zmq::socket_t raw(context.zmq(), zmq::socket_type::pub);
  raw.bind("tcp://127.0.0.1:*");
  const std::string address = raw.get(zmq::sockopt::last_endpoint);

  auto sink = std::make_shared<MemorySink>();
  Subscriber sub(context, [&] {
    SubscriberOptions o;
    o.name = "victim";
    o.maxMessageBytes = 2048;
    o.logger = Logger("test", sink, LogLevel::Warn);
    return o;
  }());
  test::Inbox<std::string> good;
  test::Inbox<int> probes;
  sub.on<net::test::Greeting>([&](const MessageInfo&, net::test::Greeting::Reader g) {
    if (g.getFrom() == "probe") {
      probes.push(1);
      return;
    }
    if (g.getFrom() == "fail") {
      throw std::runtime_error("handler refused");
    }
    good.push(g.getFrom().cStr());
  });
  sub.connect(address);
  sub.subscribeAll();
  sub.start();

  auto sendFrame = [&](Frame f) { raw.send(zmq::buffer(f.data(), f.size)); };
  ASSERT_TRUE(test::primeUntil([&] { sendFrame(encodeGreeting("t", "probe")); },
                               [&](std::chrono::milliseconds t) { return probes.waitFor(1, t); }));

  for (int round = 0; round < 2; ++round) {
    Frame magic = encodeGreeting("t", "x");
    magic.data()[8] = std::byte{'Z'};
    sendFrame(magic);
    raw.send(zmq::buffer(std::string_view("t\0", 2)));  // truncated
    Frame version = encodeGreeting("t", "x");
    version.data()[12] = std::byte{9};  // 1 and 2 (segmented) are read
    sendFrame(version);
    Frame big;
    big.storage.resize(600);
    big.size = 4096;
    std::memcpy(big.data(), "t\0", 2);
    sendFrame(big);
    Frame corrupt = encodeGreeting("t", "x");
    corrupt.data()[8 + 32 + 4] = std::byte{0xff};
    sendFrame(corrupt);
    {
      capnp::MallocMessageBuilder message;
      message.initRoot<net::test::NotHandled>().setValue(1);
      Frame f;
      f.size = encodedSize("t", message);
      f.storage.resize(f.size / 8 + 1);
      encodeEnvelope(Envelope{"t", capnp::typeId<net::test::NotHandled>(), 1, 1}, message,
                     std::span(f.data(), f.size));
      sendFrame(f);
    }
    sendFrame(encodeGreeting("t", "fail"));
  }
  sendFrame(encodeGreeting("t", "after"));
  ASSERT_TRUE(good.waitFor(1));
  sub.stop();
  EXPECT_EQ(good.items(), std::vector<std::string>{"after"});

  const auto c = sub.counters();
  for (DropReason reason :
       {DropReason::BadMagic, DropReason::Truncated, DropReason::UnsupportedVersion,
        DropReason::Oversized, DropReason::Corrupt, DropReason::UnknownType,
        DropReason::HandlerFailed}) {
    EXPECT_EQ(c.droppedFor(reason), 2u) << toString(reason);
    EXPECT_EQ(sink->count("(" + std::string(toString(reason)) + ")"), 1u) << toString(reason);
  }
  EXPECT_EQ(c.dropped, 14u);
  EXPECT_EQ(sink->count("no handler for schema id"), 1u);
  EXPECT_EQ(sink->count("handler refused"), 1u);
}

}  // namespace
}  // namespace knowteam::net
