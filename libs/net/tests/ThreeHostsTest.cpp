#include <capnp/message.h>
#include <gtest/gtest.h>

#include <set>
#include <thread>
#include <unistd.h>

#include "NetTestSupport.hpp"
#include "knowteam/net/Publisher.hpp"
#include "knowteam/net/Subscriber.hpp"
#include "knowteam/net/test/TestMessages.capnp.h"

namespace knowteam::net {
namespace {

using test::ThreeHosts;

TEST(ThreeHosts, ExchangeMessagesOverVethAndMulticast) {
  if (auto why = test::namespaceTestsUnavailable()) {
    GTEST_SKIP() << *why;
  }
  ThreeHosts net;
  if (auto error = net.create()) {
    GTEST_SKIP() << "cannot build the three-host network: " << *error;
  }
  // OpenPGM names the interface by its address (it does not resolve every interface name).
  auto group = [](int self) { return "epgm://" + ThreeHosts::ip(self) + ";239.192.9.1:5702"; };
  test::Inbox<std::string> heard;  // "<receiver> <transport> <sender>"
  std::array<std::optional<std::string>, 3> errors;
  std::atomic<bool> finished{false};
  std::mutex finishMutex;
  std::condition_variable finishCv;

  auto host = [&](int self) {
    if (auto e = test::enterNamedNetworkNamespace(net.host(self))) {
      errors[self] = e;
      return;
    }
    Context context;  // its I/O threads start here, so they live in this host's namespace
    Publisher tcp(context);
    tcp.bind("tcp://" + ThreeHosts::ip(self) + ":5701");
    Publisher mc(context);
    mc.connect(group(self));
    Subscriber sub(context);
    std::set<std::string> seen;
    sub.on<net::test::Greeting>([&](const MessageInfo& info, net::test::Greeting::Reader g) {
      const std::string line =
          std::to_string(self) + " " + std::string(info.topic) + " " + std::to_string(g.getCount());
      if (static_cast<int>(g.getCount()) != self && seen.insert(line).second) {
        heard.push(line);
      }
    });
    for (int other = 0; other < 3; ++other) {
      if (other != self) {
        sub.connect("tcp://" + ThreeHosts::ip(other) + ":5701");
      }
    }
    sub.connect(group(self));
    sub.subscribe("tcp");
    sub.subscribe("epgm");
    sub.start();
    // Every host keeps announcing itself until all six pairs on both transports were heard.
    for (int round = 0; round < 1000 && !finished; ++round) {
      for (auto [pub, topic] : {std::pair<Publisher*, const char*>{&tcp, "tcp"}, {&mc, "epgm"}}) {
        capnp::MallocMessageBuilder message;
        message.initRoot<net::test::Greeting>().setCount(static_cast<std::uint32_t>(self));
        pub->publish<net::test::Greeting>(topic, message);
      }
      std::unique_lock lock(finishMutex);
      finishCv.wait_for(lock, std::chrono::milliseconds(20), [&] { return finished.load(); });
    }
    sub.stop();
  };

  std::vector<std::thread> hosts;
  for (int i = 0; i < 3; ++i) {
    hosts.emplace_back(host, i);
  }
  const bool all = heard.waitFor(12, std::chrono::seconds(30));
  finished = true;
  finishCv.notify_all();
  for (auto& t : hosts) {
    t.join();
  }
  for (const auto& e : errors) {
    ASSERT_FALSE(e.has_value()) << *e;
  }
  ASSERT_TRUE(all) << "heard only " << heard.size() << " of 12";
  std::set<std::string> lines;
  for (const auto& l : heard.items()) {
    lines.insert(l);
  }
  for (int r = 0; r < 3; ++r) {
    for (int s = 0; s < 3; ++s) {
      if (r != s) {
        for (const char* t : {"tcp", "epgm"}) {
          EXPECT_EQ(lines.count(std::to_string(r) + " " + t + " " + std::to_string(s)), 1u);
        }
      }
    }
  }
}

}  // namespace
}  // namespace knowteam::net
