// Publishing moved-in builders: large ones travel as a frame per segment, referenced by ZeroMQ
// and read in place; small ones as one copied frame; the caller's builder path is unchanged.
#include <capnp/message.h>
#include <gtest/gtest.h>
#include <zmq.hpp>

#include <cstring>
#include <memory>
#include <string>
#include <unistd.h>

#include "NetTestSupport.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/net/MessagePool.hpp"
#include "knowteam/net/Publisher.hpp"
#include "knowteam/net/Subscriber.hpp"
#include "knowteam/net/test/TestMessages.capnp.h"

namespace knowteam::net {
namespace {

struct Received {
  std::size_t payload = 0;
  bool intact = false;
  std::size_t frames = 0;
  bool zeroCopy = false;
};

// A greeting with `bytes` of payload; a first segment of `firstWords` spreads it over segments.
std::unique_ptr<capnp::MessageBuilder> greeting(std::size_t bytes, unsigned firstWords = 1024) {
  auto builder = std::make_unique<capnp::MallocMessageBuilder>(firstWords);
  auto g = builder->initRoot<net::test::Greeting>();
  g.setFrom(bytes == 0 ? "probe" : "splinter");
  auto payload = g.initPayload(static_cast<unsigned>(bytes));
  for (std::size_t i = 0; i < bytes; ++i) {
    payload[static_cast<unsigned>(i)] = static_cast<capnp::byte>(i % 251);
  }
  return builder;
}

class ZeroCopy : public ::testing::TestWithParam<std::string> {
 protected:
  std::string address() const {
    const std::string& transport = GetParam();
    if (transport == "ipc") {
      return "ipc:///tmp/knowteam-net-" + std::to_string(::getpid()) + "-zerocopy";
    }
    return transport == "inproc" ? "inproc://zerocopy" : "tcp://127.0.0.1:*";
  }
};

TEST_P(ZeroCopy, MovedInBuildersArriveWholeFromSegmentFrames) {
  Context context;
  Publisher pub(context);
  const std::string endpoint = pub.bind(address());
  test::Inbox<Received> inbox;
  test::Inbox<int> probes;
  Subscriber sub(context);
  sub.on<net::test::Greeting>([&](const MessageInfo& info, net::test::Greeting::Reader g) {
    if (g.getFrom() == "probe") {
      probes.push(1);
      return;
    }
    bool intact = g.getFrom() == "splinter";
    const auto payload = g.getPayload();
    for (std::size_t i = 0; i < payload.size() && intact; ++i) {
      intact = payload[i] == static_cast<capnp::byte>(i % 251);
    }
    inbox.push(Received{payload.size(), intact, info.frames, info.zeroCopy});
  });
  sub.connect(endpoint);
  sub.subscribe("big");
  sub.start();
  ASSERT_TRUE(test::primeUntil([&] { pub.publish<net::test::Greeting>("big", greeting(0)); },
                               [&](std::chrono::milliseconds t) { return probes.waitFor(1, t); }));

  pub.publish<net::test::Greeting>("big", greeting(300 * 1024));      // 2 segments
  pub.publish<net::test::Greeting>("big", greeting(200 * 1024, 16));  // small first segment
  pub.publish<net::test::Greeting>("big", greeting(100));             // small: one frame
  capnp::MallocMessageBuilder kept(16);  // the caller keeps it: copied into one frame
  kept.setRoot(greeting(64 * 1024)->getRoot<net::test::Greeting>().asReader());
  pub.publish<net::test::Greeting>("big", kept);
  ASSERT_TRUE(inbox.waitFor(4));
  sub.stop();

  const auto items = inbox.items();
  ASSERT_EQ(items.size(), 4u);
  EXPECT_EQ(items[0].payload, 300u * 1024u);
  EXPECT_EQ(items[1].payload, 200u * 1024u);
  EXPECT_EQ(items[2].payload, 100u);
  EXPECT_EQ(items[3].payload, 64u * 1024u);
  for (const auto& r : items) {
    EXPECT_TRUE(r.intact);
  }
  EXPECT_GE(items[0].frames, 3u);  // the header frame and a frame per segment
  EXPECT_GE(items[1].frames, 3u);
  EXPECT_EQ(items[2].frames, 1u);
  EXPECT_EQ(items[3].frames, 1u);
  if (GetParam() == "inproc") {
    // inproc hands over the very frames: the subscriber reads the publisher's builder.
    EXPECT_TRUE(items[0].zeroCopy);
    EXPECT_TRUE(items[1].zeroCopy);
  }
  const auto c = sub.counters();
  EXPECT_EQ(c.dropped, 0u);
  EXPECT_EQ(c.received, c.zeroCopy + c.copied);
  EXPECT_EQ(pub.counters().dropped, 0u);
}

INSTANTIATE_TEST_SUITE_P(Transports, ZeroCopy, ::testing::Values("tcp", "ipc", "inproc"));

TEST(ZeroCopyPublisher, RefusesNullAndOversizedMessages) {
  Context context;
  PublisherOptions options;
  options.maxMessageBytes = 64 * 1024;
  Publisher pub(context, options);
  pub.bind("tcp://127.0.0.1:*");
  EXPECT_THROW(pub.publish<net::test::Greeting>("t", std::unique_ptr<capnp::MessageBuilder>()),
               InputError);
  try {
    pub.publish<net::test::Greeting>("t", greeting(100 * 1024));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("larger than the publisher's limit of 65536"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(pub.publish<net::test::Greeting>(std::string(300, 'x'), greeting(40000)),
               InputError);
  EXPECT_EQ(pub.counters().dropped, 1u);
  EXPECT_EQ(pub.counters().sent, 0u);
}

// A raw ZeroMQ peer sends broken multi-frame messages; each is taken whole, counted as corrupt
// and dropped, and the next good message still arrives.
TEST(ZeroCopySubscriber, DropsBrokenMultiFrameMessagesWhole) {
  Context context;
  zmq::socket_t raw(context.zmq(), zmq::socket_type::pub);
  raw.bind("tcp://127.0.0.1:*");
  const std::string address = raw.get(zmq::sockopt::last_endpoint);
  Subscriber sub(context);
  test::Inbox<std::string> good;
  test::Inbox<std::string> after;
  sub.on<net::test::Greeting>([&](const MessageInfo&, net::test::Greeting::Reader g) {
    (g.getFrom() == "after" ? after : good).push(g.getFrom().cStr());
  });
  sub.connect(address);
  sub.subscribeAll();
  sub.start();

  // A valid segmented message, built by hand as the Publisher would send it.
  auto builder = greeting(0, 4);
  Segments segments = builder->getSegmentsForOutput();
  std::vector<std::byte> head;
  auto encodeHead = [&] {
    head.resize(segmentedHeadSize("t", segments.size()));
    encodeSegmentedHead(Envelope{"t", capnp::typeId<net::test::Greeting>(), 1, 1}, segments, head);
  };
  encodeHead();
  auto sendParts = [&](std::size_t parts, bool tooMany = false) {
    raw.send(zmq::buffer(head.data(), head.size()), zmq::send_flags::sndmore);
    for (std::size_t i = 0; i < parts; ++i) {
      const bool last = i + 1 == parts && !tooMany;
      const auto& s = segments[i % segments.size()];
      raw.send(zmq::buffer(s.begin(), s.size() * sizeof(capnp::word)),
               last ? zmq::send_flags::none : zmq::send_flags::sndmore);
    }
    if (tooMany) {
      for (int i = 0; i < 600; ++i) {
        raw.send(zmq::buffer("x", 1),
                 i + 1 == 600 ? zmq::send_flags::none : zmq::send_flags::sndmore);
      }
    }
  };
  ASSERT_TRUE(test::primeUntil([&] { sendParts(segments.size()); },
                               [&](std::chrono::milliseconds t) { return good.waitFor(1, t); }));
  const auto before = sub.counters().droppedFor(DropReason::Corrupt);
  sendParts(segments.size() - 1);    // a segment missing
  sendParts(segments.size() + 1);    // one too many
  sendParts(segments.size(), true);  // more frames than any message may have
  builder = greeting(0, 4);
  builder->getRoot<net::test::Greeting>().setFrom("after");
  segments = builder->getSegmentsForOutput();
  encodeHead();
  sendParts(segments.size());
  ASSERT_TRUE(after.waitFor(1));
  sub.stop();
  EXPECT_EQ(sub.counters().droppedFor(DropReason::Corrupt) - before, 3u);
}

}  // namespace
}  // namespace knowteam::net

namespace knowteam::net {
namespace {

// A pool's builders reuse their buffers, zeroed, and travel like any moved-in builder.
TEST(MessagePool, BuffersComeBackZeroedAndAreReused) {
  MessagePool pool;
  const capnp::byte* first = nullptr;
  {
    auto builder = pool.make();
    auto payload = builder->initRoot<net::test::Greeting>().initPayload(300 * 1024);
    std::memset(payload.begin(), 0xab, payload.size());
    first = payload.begin();
  }
  EXPECT_EQ(pool.idleBuffers(), 2u);  // the first segment and the payload's
  auto again = pool.make();
  auto payload = again->initRoot<net::test::Greeting>().initPayload(300 * 1024);
  EXPECT_EQ(payload.begin(), first);  // the same memory
  bool zero = true;
  for (const capnp::byte b : payload) {
    zero = zero && b == 0;
  }
  EXPECT_TRUE(zero);
}

TEST(MessagePool, PooledBuildersArriveWhole) {
  Context context;
  MessagePool pool;
  Publisher pub(context);
  const std::string endpoint = pub.bind("tcp://127.0.0.1:*");
  test::Inbox<std::size_t> sizes;
  Subscriber sub(context);
  sub.on<net::test::Greeting>([&](const MessageInfo&, net::test::Greeting::Reader g) {
    const auto p = g.getPayload();
    bool intact = true;
    for (std::size_t i = 0; i < p.size() && intact; ++i) {
      intact = p[i] == static_cast<capnp::byte>(i % 251);
    }
    sizes.push(intact ? p.size() : 0);
  });
  sub.connect(endpoint);
  sub.subscribe("big");
  sub.start();
  auto send = [&](std::size_t bytes) {
    auto builder = pool.make();
    auto p = builder->initRoot<net::test::Greeting>().initPayload(static_cast<unsigned>(bytes));
    for (std::size_t i = 0; i < bytes; ++i) {
      p[static_cast<unsigned>(i)] = static_cast<capnp::byte>(i % 251);
    }
    pub.publish<net::test::Greeting>("big", std::move(builder));
  };
  ASSERT_TRUE(test::primeUntil([&] { send(10); },
                               [&](std::chrono::milliseconds t) { return sizes.waitFor(1, t); }));
  const std::size_t before = sizes.size();
  for (const std::size_t bytes : {200 * 1024, 100, 1024 * 1024, 200 * 1024}) {
    send(bytes);
  }
  ASSERT_TRUE(sizes.waitFor(before + 4));
  sub.stop();
  const auto items = sizes.items();
  EXPECT_EQ(std::vector<std::size_t>(items.end() - 4, items.end()),
            (std::vector<std::size_t>{200 * 1024, 100, 1024 * 1024, 200 * 1024}));
}

}  // namespace
}  // namespace knowteam::net
