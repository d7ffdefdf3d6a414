#include <capnp/message.h>
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <string>
#include <thread>
#include <unistd.h>

#include "NetTestSupport.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/net/Publisher.hpp"
#include "knowteam/net/Subscriber.hpp"
#include "knowteam/net/test/TestMessages.capnp.h"

namespace knowteam::net {
namespace {

using test::Inbox;
using namespace std::chrono_literals;

std::string ipcPath(const std::string& name) {
  return "ipc:///tmp/knowteam-net-" + std::to_string(::getpid()) + "-" + name;
}

void sendGreeting(Publisher& pub, std::string_view topic, const std::string& from,
                  std::uint32_t count = 0) {
  capnp::MallocMessageBuilder message;
  auto g = message.initRoot<net::test::Greeting>();
  g.setFrom(from);
  g.setCount(count);
  pub.publish<net::test::Greeting>(topic, message);
}

void sendPosition(Publisher& pub, std::string_view topic, double x, double y) {
  capnp::MallocMessageBuilder message;
  auto p = message.initRoot<net::test::Position>();
  p.setX(x);
  p.setY(y);
  p.setLabel("cup");
  pub.publish<net::test::Position>(topic, message);
}

struct Greeted {
  std::string topic;
  std::string from;
  std::uint32_t count;
};

// A subscriber on its receive thread that records greetings; `primed` once a probe arrived.
struct GreetingSink {
  Inbox<Greeted> inbox;
  std::atomic<int> probes{0};
  std::mutex mutex;
  std::condition_variable probed;

  void attach(Subscriber& sub) {
    sub.on<net::test::Greeting>([this](const MessageInfo& info, net::test::Greeting::Reader g) {
      if (g.getFrom() == "probe") {
        ++probes;
        probed.notify_all();
        return;
      }
      inbox.push(Greeted{std::string(info.topic), g.getFrom().cStr(), g.getCount()});
    });
  }
  bool waitProbe(std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex);
    return probed.wait_for(lock, timeout, [&] { return probes.load() > 0; });
  }
  bool prime(Publisher& pub, std::string_view topic) {
    return test::primeUntil([&] { sendGreeting(pub, topic, "probe"); },
                            [&](auto t) { return waitProbe(t); });
  }
};

TEST(PubSub, TypedDispatchOfTwoTypesOverIpc) {
  Context context;
  Inbox<std::pair<double, double>> positions;
  Publisher pub(context);
  const std::string address = ipcPath("typed");
  pub.bind(address);
  GreetingSink sink;
  Subscriber sub(context);
  sink.attach(sub);
  sub.on<net::test::Position>([&](const MessageInfo& info, net::test::Position::Reader p) {
    EXPECT_EQ(info.schemaId, capnp::typeId<net::test::Position>());
    EXPECT_EQ(p.getLabel(), "cup");
    positions.push({p.getX(), p.getY()});
  });
  sub.connect(address);
  sub.subscribe("t");
  sub.start();
  ASSERT_TRUE(sink.prime(pub, "t"));

  for (int i = 0; i < 5; ++i) {
    sendPosition(pub, "t", i, -i);
    sendGreeting(pub, "t", "leonardo", static_cast<std::uint32_t>(i));
  }
  ASSERT_TRUE(positions.waitFor(5));
  ASSERT_TRUE(sink.inbox.waitFor(5));
  EXPECT_EQ(positions.items()[3], (std::pair<double, double>{3, -3}));
  EXPECT_EQ(sink.inbox.items()[4].from, "leonardo");
  EXPECT_EQ(sink.inbox.items()[4].count, 4u);
  sub.stop();
  const auto c = sub.counters();
  EXPECT_EQ(c.received, c.zeroCopy + c.copied);
  EXPECT_EQ(c.dropped, 0u);
  EXPECT_GE(c.received, 10u);
  EXPECT_GT(c.bytes, 0u);
  EXPECT_EQ(c.lost, 0u);  // probes sent before the subscription arrived are not gaps
  EXPECT_LE(c.received, pub.counters().sent);
  std::filesystem::remove(address.substr(6));
}

TEST(PubSub, TopicFilteringIsExact) {
  Context context;
  Publisher pub(context);
  const std::string address = pub.bind("tcp://127.0.0.1:*");
  EXPECT_NE(address.find("127.0.0.1:"), std::string::npos);
  EXPECT_EQ(address.find('*'), std::string::npos);
  GreetingSink sink;
  Subscriber sub(context);
  sink.attach(sub);
  sub.connect(address);
  sub.subscribe("robot");
  sub.start();
  ASSERT_TRUE(sink.prime(pub, "robot"));

  sendGreeting(pub, "robot2", "wrong");
  sendGreeting(pub, "robo", "wrong");
  sendGreeting(pub, "", "wrong");
  sendGreeting(pub, "other", "wrong");
  sendGreeting(pub, "robot", "right", 1);
  sendGreeting(pub, "robot/x", "wrong");
  sendGreeting(pub, "robot", "right", 2);
  // One connection keeps its order: once the last "robot" message is in, the others either
  // came before it or were filtered out.
  ASSERT_TRUE(sink.inbox.waitFor(2));
  sub.stop();
  const auto items = sink.inbox.items();
  ASSERT_EQ(items.size(), 2u);
  for (const auto& item : items) {
    EXPECT_EQ(item.topic, "robot");
    EXPECT_EQ(item.from, "right");
  }
}

TEST(PubSub, SubscribeAllAndUnsubscribe) {
  Context context;
  Publisher pub(context);
  const std::string address = pub.bind("tcp://127.0.0.1:*");
  GreetingSink sink;
  Subscriber sub(context);
  sink.attach(sub);
  sub.connect(address);
  sub.subscribeAll();
  sub.start();
  ASSERT_TRUE(sink.prime(pub, "p"));
  sendGreeting(pub, "a", "x", 1);
  sendGreeting(pub, "b/c", "x", 2);
  ASSERT_TRUE(sink.inbox.waitFor(2));
  EXPECT_EQ(sink.inbox.items()[1].topic, "b/c");
}

TEST(PubSub, SeveralAddressesBothWays) {
  Context context;
  // One publisher bound to ipc and tcp; one subscriber on each.
  Publisher pub(context, [&] {
    PublisherOptions o;
    o.name = "p1";
    return o;
  }());
  const std::string ipc = ipcPath("multi");
  pub.bind(ipc);
  const std::string tcp = pub.bind("tcp://127.0.0.1:*");
  EXPECT_EQ(pub.addresses().size(), 2u);

  // A second publisher; the tcp subscriber receives from both.
  Publisher pub2(context, [&] {
    PublisherOptions o;
    o.name = "p2";
    return o;
  }());
  const std::string tcp2 = pub2.bind("tcp://127.0.0.1:*");
  GreetingSink ipcSink;
  Subscriber viaIpc(context);
  ipcSink.attach(viaIpc);
  viaIpc.connect(ipc);
  viaIpc.subscribe("t");
  viaIpc.start();
  GreetingSink tcpSink;
  Subscriber viaTcp(context);
  tcpSink.attach(viaTcp);
  viaTcp.connect(tcp);
  viaTcp.connect(tcp2);
  viaTcp.subscribe("t");
  viaTcp.start();

  ASSERT_TRUE(ipcSink.prime(pub, "t"));
  ASSERT_TRUE(tcpSink.prime(pub, "t"));
  tcpSink.probes = 0;
  ASSERT_TRUE(tcpSink.prime(pub2, "t"));

  sendGreeting(pub, "t", "from-p1");
  sendGreeting(pub2, "t", "from-p2");
  ASSERT_TRUE(ipcSink.inbox.waitFor(1));
  ASSERT_TRUE(tcpSink.inbox.waitFor(2));
  EXPECT_EQ(ipcSink.inbox.items()[0].from, "from-p1");
  std::set<std::string> froms;
  for (const auto& g : tcpSink.inbox.items()) {
    froms.insert(g.from);
  }
  EXPECT_EQ(froms, (std::set<std::string>{"from-p1", "from-p2"}));
  viaIpc.stop();
  std::filesystem::remove(ipc.substr(6));
}

TEST(PubSub, PolledFromTheCallersLoop) {
  Context context;
  Publisher pub(context);
  const std::string address = pub.bind("tcp://127.0.0.1:*");
  std::vector<std::uint32_t> counts;
  bool probed = false;
  Subscriber sub(context);
  sub.on<net::test::Greeting>([&](const MessageInfo&, net::test::Greeting::Reader g) {
    if (g.getFrom() == "probe") {
      probed = true;
    } else {
      counts.push_back(g.getCount());
    }
  });
  sub.connect(address);
  sub.subscribe("t");
  ASSERT_TRUE(test::primeUntil([&] { sendGreeting(pub, "t", "probe"); },
                               [&](std::chrono::milliseconds t) {
                                 sub.poll(t);
                                 return probed;
                               }));
  for (std::uint32_t i = 0; i < 20; ++i) {
    sendGreeting(pub, "t", "x", i);
  }
  for (int round = 0; round < 500 && counts.size() < 20; ++round) {
    sub.poll(20ms);
  }
  ASSERT_EQ(counts.size(), 20u);
  EXPECT_EQ(counts.back(), 19u);
  // While a receive thread runs, polling would race it.
  sub.start();
  EXPECT_THROW(sub.poll(0ms), StateError);
  EXPECT_THROW(sub.on<net::test::Position>([](const MessageInfo&, auto) {}), StateError);
}

TEST(PubSub, ConnectWhileRunningAndBadAddressReportedThroughTheThread) {
  Context context;
  Publisher pub(context);
  const std::string address = pub.bind("tcp://127.0.0.1:*");
  GreetingSink sink;
  Subscriber sub(context);
  sink.attach(sub);
  sub.start();
  sub.connect(address);
  sub.subscribe("late");
  ASSERT_TRUE(sink.prime(pub, "late"));
  EXPECT_THROW(sub.connect("tcp://127.0.0.1"), InputError);
  EXPECT_THROW(sub.connect("udp://127.0.0.1:5"), InputError);
  EXPECT_EQ(sub.addresses().size(), 1u);
}

TEST(PubSub, QueueLimitsDropAndGapsAreCountedAsLost) {
  Context context;
  // inproc has no kernel buffers, so the queue limits alone decide what fits.
  Publisher pub(context, [&] {
    PublisherOptions o;
    o.sendQueueLimit = 10;
    return o;
  }());
  pub.bind("inproc://queue-limits");
  Subscriber sub(context, [&] {
    SubscriberOptions o;
    o.receiveQueueLimit = 10;
    return o;
  }());
  std::uint64_t received = 0;
  std::uint64_t firstSequence = 0;
  std::uint64_t lastSequence = 0;
  bool probe = false;
  sub.on<net::test::Greeting>([&](const MessageInfo& info, net::test::Greeting::Reader g) {
    ++received;
    if (firstSequence == 0) {
      firstSequence = info.sequence;
    }
    lastSequence = info.sequence;
    probe = g.getFrom() == "probe";
  });
  sub.connect("inproc://queue-limits");
  sub.subscribe("t");
  auto prime = [&] {
    probe = false;
    return test::primeUntil([&] { sendGreeting(pub, "t", "probe"); },
                            [&](std::chrono::milliseconds t) {
                              sub.poll(t);
                              return probe;
                            });
  };
  ASSERT_TRUE(prime());
  for (std::uint32_t i = 0; i < 1000; ++i) {
    sendGreeting(pub, "t", "burst", i);
  }
  ASSERT_TRUE(prime());
  const auto c = sub.counters();
  EXPECT_GT(c.lost, 0u);
  EXPECT_LT(c.received, 1000u);
  // Every sequence number from the first to the last is either received or lost.
  EXPECT_EQ(received + c.lost, lastSequence - firstSequence + 1);
  EXPECT_EQ(pub.counters().sent, lastSequence);
}

TEST(PubSub, BadAddressesAndOversizedMessagesAreRefusedClearly) {
  Context context;
  Publisher pub(context, [&] {
    PublisherOptions o;
    o.maxMessageBytes = 1024;
    return o;
  }());
  try {
    pub.bind("tcp://127.0.0.1:99999");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tcp://127.0.0.1:99999"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("1 to 65535"), std::string::npos);
  }
  const std::string bound = pub.bind("tcp://127.0.0.1:*");
  Publisher other(context);
  try {
    other.bind(bound);
    FAIL() << "expected SystemError";
  } catch (const SystemError& e) {
    EXPECT_NE(std::string(e.what()).find(bound), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("another socket is bound there"), std::string::npos);
  }
  try {
    pub.connect("epgm://no-such-if0;239.192.1.1:5555");
    FAIL() << "expected SystemError";
  } catch (const SystemError& e) {
    EXPECT_NE(std::string(e.what()).find("no network interface 'no-such-if0'"), std::string::npos);
  }

  capnp::MallocMessageBuilder message;
  auto g = message.initRoot<net::test::Greeting>();
  g.initPayload(4096);
  try {
    pub.publish<net::test::Greeting>("t", message);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("larger than the publisher's limit of 1024"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(pub.publish<net::test::Greeting>(std::string(300, 'x'), message), InputError);
  EXPECT_THROW(pub.publish<net::test::Greeting>(std::string("a\0b", 3), message), InputError);
  EXPECT_EQ(pub.counters().dropped, 1u);
  EXPECT_EQ(pub.counters().sent, 0u);
}

}  // namespace
}  // namespace knowteam::net

namespace knowteam::net {
namespace {

// Large frames come out of ZeroMQ in their own 8-aligned allocation, so the subscriber reads them
// in place; the counters say which path each message took.
TEST(PubSub, LargeMessagesAreReadInPlace) {
  Context context;
  Publisher pub(context);
  const std::string address = pub.bind("tcp://127.0.0.1:*");
  test::Inbox<std::size_t> sizes;
  Subscriber sub(context);
  sub.on<net::test::Greeting>([&](const MessageInfo& info, net::test::Greeting::Reader g) {
    sizes.push(g.getPayload().size());
    EXPECT_EQ(info.zeroCopy,
              reinterpret_cast<std::uintptr_t>(g.getPayload().begin()) % 8 == 0 && info.zeroCopy);
  });
  sub.connect(address);
  sub.subscribe("big");
  sub.start();
  auto sendBig = [&] {
    capnp::MallocMessageBuilder message;
    auto payload = message.initRoot<net::test::Greeting>().initPayload(256 * 1024);
    for (std::size_t i = 0; i < payload.size(); ++i) {
      payload[static_cast<unsigned>(i)] = static_cast<capnp::byte>(i);
    }
    pub.publish<net::test::Greeting>("big", message);
  };
  ASSERT_TRUE(
      test::primeUntil(sendBig, [&](std::chrono::milliseconds t) { return sizes.waitFor(1, t); }));
  for (int i = 0; i < 5; ++i) {
    sendBig();
  }
  ASSERT_TRUE(sizes.waitFor(6));
  sub.stop();
  const auto c = sub.counters();
  EXPECT_EQ(c.zeroCopy + c.copied, c.received);
  EXPECT_GE(c.zeroCopy, 5u);
  EXPECT_EQ(sizes.items().back(), 256u * 1024u);
}

}  // namespace
}  // namespace knowteam::net
