#include <capnp/message.h>
#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

// OpenPGM's headers are C99: `restrict` is no C++ keyword (GCC takes it anyway, Clang does not).
#define restrict __restrict
#include <pgm/pgm.h>
#undef restrict

#include "NetTestSupport.hpp"
#include "knowteam/net/Publisher.hpp"
#include "knowteam/net/Subscriber.hpp"
#include "knowteam/net/test/TestMessages.capnp.h"

namespace knowteam::net {
namespace {

// Multicast needs a MULTICAST-capable interface; this machine's lo is not. Each test runs its
// body on a thread that moves into a network namespace of its own (lo up, multicast on, a route
// for 224.0.0.0/4), so the rest of the process keeps its network.
void inFreshNamespace(const std::function<void()>& body) {
  if (auto why = test::namespaceTestsUnavailable()) {
    GTEST_SKIP() << *why;
  }
  std::optional<std::string> error;
  std::thread worker([&] {
    error = test::enterFreshNetworkNamespace();
    if (!error) {
      body();
    }
  });
  worker.join();
  if (error) {
    GTEST_SKIP() << *error;
  }
}

void multicastRoundTrip(const std::string& address) {
  Context context;
  Publisher pub(context);
  pub.connect(address);
  test::Inbox<std::uint32_t> greetings;
  test::Inbox<double> positions;
  Subscriber sub(context);
  sub.on<net::test::Greeting>([&](const MessageInfo& info, net::test::Greeting::Reader g) {
    EXPECT_EQ(info.topic, "mc");
    greetings.push(g.getCount());
  });
  sub.on<net::test::Position>(
      [&](const MessageInfo&, net::test::Position::Reader p) { positions.push(p.getX()); });
  sub.connect(address);
  sub.subscribe("mc");
  sub.start();

  auto greet = [&](std::string_view topic, std::uint32_t count) {
    capnp::MallocMessageBuilder message;
    message.initRoot<net::test::Greeting>().setCount(count);
    pub.publish<net::test::Greeting>(topic, message);
  };
  ASSERT_TRUE(
      test::primeUntil([&] { greet("mc", 0); },
                       [&](std::chrono::milliseconds t) { return greetings.waitFor(1, t); }))
      << address;
  const std::size_t before = greetings.size();
  greet("other", 99);
  for (std::uint32_t i = 1; i <= 20; ++i) {
    greet("mc", 1000 + i);
    capnp::MallocMessageBuilder message;
    message.initRoot<net::test::Position>().setX(i);
    pub.publish<net::test::Position>("mc", message);
  }
  ASSERT_TRUE(greetings.waitFor(before + 20)) << address;
  ASSERT_TRUE(positions.waitFor(20)) << address;
  sub.stop();
  const auto got = greetings.items();
  EXPECT_EQ(got.back(), 1020u);
  EXPECT_EQ(std::count(got.begin(), got.end(), 99u), 0);
  EXPECT_EQ(positions.items().back(), 20.0);
}

TEST(Multicast, EpgmInANamespace) {
  inFreshNamespace([] { multicastRoundTrip("epgm://127.0.0.1;239.192.7.1:5601"); });
}

// PGM straight over IP needs raw sockets: root, which these tests have.
TEST(Multicast, PgmInANamespace) {
  inFreshNamespace([] { multicastRoundTrip("pgm://127.0.0.1;239.192.7.3:5603"); });
}

TEST(Multicast, NormInANamespace) {
  inFreshNamespace([] { multicastRoundTrip("norm://lo;239.192.7.2:5602"); });
}

// OpenPGM is started once per process and stays up when contexts end (PgmEnvironment.hpp):
// ZeroMQ's own pgm_shutdown() at a context's end no longer tears it down, so a context started
// later on another thread never meets it half set up.
TEST(Multicast, OpenPgmStaysStartedWhenEveryContextHasEnded) {
  { Context first; }
  EXPECT_TRUE(pgm_supported());
  { Context second; }
  EXPECT_TRUE(pgm_supported());
}

// Contexts created at the same moment on several threads, each opening a PGM socket at once: the
// way a process with several agents starts. OpenPGM's start-up is not safe against that by itself
// (PgmEnvironment.hpp); the rounds also end every context, which used to tear OpenPGM down and
// start it again underneath the next round. Crashed (a null clock in pgm_bind3) before the fix.
TEST(Multicast, ContextsStartedTogetherOpenPgmSocketsSafely) {
  inFreshNamespace([] {
    constexpr int kThreads = 4;
    constexpr int kRounds = 12;
    for (int round = 0; round < kRounds; ++round) {
      std::atomic<int> waiting{kThreads};
      std::atomic<int> opened{0};
      std::vector<std::thread> agents;
      for (int i = 0; i < kThreads; ++i) {
        agents.emplace_back([&, i] {
          waiting.fetch_sub(1);
          while (waiting.load() > 0) {
            std::this_thread::yield();
          }
          Context context;
          Publisher pub(context);
          pub.connect("epgm://127.0.0.1;239.192.7.9:" + std::to_string(5610 + i));
          capnp::MallocMessageBuilder message;
          message.initRoot<net::test::Greeting>().setCount(static_cast<std::uint32_t>(i));
          pub.publish<net::test::Greeting>("mc", message);
          opened.fetch_add(1);
        });
      }
      for (auto& a : agents) {
        a.join();
      }
      ASSERT_EQ(opened.load(), kThreads) << "round " << round;
    }
  });
}

TEST(Multicast, TcpStillWorksInsideTheNamespace) {
  inFreshNamespace([] {
    Context context;
    Publisher pub(context);
    const std::string address = pub.bind("tcp://127.0.0.1:*");
    test::Inbox<int> got;
    Subscriber sub(context);
    sub.on<net::test::Greeting>([&](const MessageInfo&, auto) { got.push(1); });
    sub.connect(address);
    sub.subscribeAll();
    sub.start();
    ASSERT_TRUE(test::primeUntil(
        [&] {
          capnp::MallocMessageBuilder m;
          m.initRoot<net::test::Greeting>();
          pub.publish<net::test::Greeting>("x", m);
        },
        [&](std::chrono::milliseconds t) { return got.waitFor(1, t); }));
  });
}

}  // namespace
}  // namespace knowteam::net
