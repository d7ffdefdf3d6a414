#include <capnp/message.h>
#include <gtest/gtest.h>

#include "knowteam/net/Context.hpp"
#include "knowteam/net/Publisher.hpp"
#include "knowteam/net/schemas/EngineMessages.capnp.h"
#include "knowteam/studio/LiveMonitor.hpp"

namespace knowteam::studio {
namespace {

namespace schema = net::schema;

TEST(LiveMonitorTest, KeepsEachAgentsEngineInfoAndPlanTree) {
  LiveMonitor monitor;
  const std::string endpoint = monitor.bind("tcp://127.0.0.1:*");
  monitor.start();
  net::Context context;
  net::Publisher publisher(context);
  publisher.connect(endpoint);

  // ZeroMQ drops what is sent before the connection stands: publish until the monitor has it,
  // at most 250 rounds of at most 20 ms.
  std::uint64_t version = monitor.version();
  for (int round = 0; round < 250; ++round) {
    capnp::MallocMessageBuilder info;
    auto e = info.initRoot<schema::EngineInfo>();
    e.setSenderId(7);
    e.setCurrentPlan("Coffee");
    e.setCurrentState("Search");
    e.setCurrentRole("Robot");
    e.setCurrentTask("Serve");
    publisher.publish<schema::EngineInfo>("team/info", info);
    capnp::MallocMessageBuilder tree;
    auto t = tree.initRoot<schema::PlanTreeInfo>();
    t.setSenderId(7);
    auto ids = t.initStateIds(3);
    ids.set(0, 110);
    ids.set(1, -1);
    ids.set(2, 210);
    publisher.publish<schema::PlanTreeInfo>("team/plantree", tree);
    version = monitor.waitNewer(version, std::chrono::milliseconds(20));
    const auto snapshot = monitor.snapshot();
    if (!snapshot["agents"].empty() && snapshot["agents"][0].contains("stateIds") &&
        snapshot["agents"][0].contains("state")) {
      break;
    }
  }
  const auto snapshot = monitor.snapshot();
  ASSERT_EQ(snapshot["agents"].size(), 1u);
  const auto& agent = snapshot["agents"][0];
  EXPECT_EQ(agent["id"], "7");
  EXPECT_EQ(agent["plan"], "Coffee");
  EXPECT_EQ(agent["state"], "Search");
  EXPECT_EQ(agent["task"], "Serve");
  EXPECT_EQ(agent["stateIds"], nlohmann::json({110, -1, 210}));
  EXPECT_EQ(snapshot["addresses"][0], endpoint);
}

TEST(LiveMonitorTest, WaitingEndsWhenTheMonitorCloses) {
  LiveMonitor monitor;
  monitor.close();
  EXPECT_EQ(monitor.waitNewer(0, std::chrono::milliseconds(5000)), 0u);
}

}  // namespace
}  // namespace knowteam::studio
