#include <gtest/gtest.h>

#include "knowteam/core/Error.hpp"
#include "knowteam/studio/EmbeddedSimulator.hpp"
#include "knowteam/studio/ServiceRobotView.hpp"

namespace knowteam::studio {
namespace {

using nlohmann::json;

bool robotAt(const json& s, int x) {
  for (const auto& a : s["agents"])
    if (a["id"] == 1 && a["x"] == x)
      return true;
  return false;
}

// Sends `line` every tenth round until `done`; at most 300 rounds of at most 10 ms each.
template <typename Done>
bool sendUntil(ServiceRobotView& view, const std::string& line, Done done) {
  for (int round = 0; round < 300; ++round) {
    if (round % 10 == 0)
      view.send(line);
    view.waitNewer(view.snapshot()["version"].get<std::uint64_t>(), std::chrono::milliseconds(10));
    if (done(view.snapshot()))
      return true;
  }
  return false;
}

TEST(EmbeddedSimulatorTest, StartsStopsAndGoesOnWhereItStopped) {
  const std::filesystem::path map = KNOWTEAM_SMALL_MAP;
  EmbeddedSimulator sim(EmbeddedSimulatorOptions{map, {}, 1, 0});
  ServiceRobotView view(
      ServiceRobotViewOptions{map, {}, sim.publishEndpoint(), sim.commandEndpoint(), {}, {}});
  view.start();
  EXPECT_FALSE(sim.running());
  sim.start();
  EXPECT_TRUE(sim.running());
  ASSERT_TRUE(sendUntil(view, "spawn 1 6 5", [](const json& s) { return robotAt(s, 6); }));

  sim.stop();
  EXPECT_FALSE(sim.running());
  const auto stoppedAt = sim.ticks();
  // Stopped: a command is queued but not carried out, and no tick runs.
  view.send("move 1 right");
  for (int round = 0; round < 20; ++round)
    view.waitNewer(view.snapshot()["version"].get<std::uint64_t>(), std::chrono::milliseconds(10));
  EXPECT_EQ(sim.ticks(), stoppedAt);
  EXPECT_TRUE(robotAt(view.snapshot(), 6));

  sim.start();
  EXPECT_TRUE(sendUntil(view, "move 1 right", [](const json& s) {
    for (const auto& a : s["agents"])
      if (a["id"] == 1 && a["x"].get<int>() >= 7)
        return true;
    return false;
  }));
  // The tick that carried the move out may publish before its count is read: wait (bounded).
  for (int round = 0; round < 100 && sim.ticks() <= stoppedAt; ++round)
    view.waitNewer(view.snapshot()["version"].get<std::uint64_t>(), std::chrono::milliseconds(10));
  EXPECT_GT(sim.ticks(), stoppedAt);
}

TEST(EmbeddedSimulatorTest, ABrokenMapIsAClearError) {
  EXPECT_THROW(EmbeddedSimulator(EmbeddedSimulatorOptions{"/nonexistent/Map.tmx", {}, 1, 0}),
               InputError);
}

}  // namespace
}  // namespace knowteam::studio
