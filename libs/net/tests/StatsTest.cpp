#include <capnp/message.h>
#include <gtest/gtest.h>

#include "NetTestSupport.hpp"
#include "knowteam/core/SimulatedClock.hpp"
#include "knowteam/net/Publisher.hpp"
#include "knowteam/net/StatsReporter.hpp"
#include "knowteam/net/TrafficMonitor.hpp"
#include "knowteam/net/schemas/EngineMessages.capnp.h"

namespace knowteam::net {
namespace {

using namespace std::chrono_literals;

TEST(Stats, MonitorCountsTrafficAndReportedCounters) {
  Context context;
  SimulatedClock clock;
  Publisher pub(context, [&] {
    PublisherOptions o;
    o.name = "engine";
    return o;
  }());
  const std::string address = pub.bind("tcp://127.0.0.1:*");
  StatsReporter reporter(pub, "leonardo", clock);
  reporter.watch(pub);
  TrafficMonitor monitor(context, {address});

  auto sendInfo = [&] {
    capnp::MallocMessageBuilder message;
    message.initRoot<schema::PlanTreeInfo>().setSenderId(7);
    pub.publish<schema::PlanTreeInfo>("team/plantree", message);
  };
  auto seen = [&](const std::string& type) {
    for (const auto& row : monitor.sample(clock.now()).traffic) {
      if (row.type == type)
        return row.messages;
    }
    return std::uint64_t{0};
  };
  ASSERT_TRUE(test::primeUntil(sendInfo, [&](std::chrono::milliseconds t) {
    monitor.poll(t);
    return seen("PlanTreeInfo") > 0;
  }));
  const std::uint64_t before = seen("PlanTreeInfo");
  monitor.sample(clock.now());
  for (int i = 0; i < 10; ++i) {
    sendInfo();
  }
  reporter.report();
  clock.advance(std::chrono::seconds(2));
  for (int i = 0; i < 10; ++i) {
    sendInfo();
  }
  reporter.report();
  for (int round = 0; round < 500; ++round) {
    monitor.poll(20ms);
    const auto s = monitor.sample(clock.now());
    if (s.reported.size() == 1 && s.reported[0].messagesPerSecond > 0)
      break;
  }
  clock.advance(std::chrono::seconds(2));
  const TrafficSample sample = monitor.sample(clock.now());
  ASSERT_EQ(sample.reported.size(), 1u);
  const ReportedRate& r = sample.reported[0];
  EXPECT_EQ(r.agent, "leonardo");
  EXPECT_EQ(r.name, "engine");
  EXPECT_EQ(r.kind, "publisher");
  // Between the two reports (2 s apart on the simulated clock) the publisher sent 10 infos and
  // the first report.
  EXPECT_DOUBLE_EQ(r.messagesPerSecond, 11.0 / 2.0);
  std::uint64_t infos = 0;
  for (const auto& row : sample.traffic) {
    if (row.type == "PlanTreeInfo") {
      EXPECT_EQ(row.topic, "team/plantree");
      infos = row.messages;
    }
  }
  EXPECT_EQ(infos, before + 20);
}

}  // namespace
}  // namespace knowteam::net
