#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "knowteam/core/Error.hpp"
#include "knowteam/studio/WumpusView.hpp"

namespace knowteam::studio {
namespace {

TEST(WumpusViewTest, KeepsAgentsVisitedCellsTurnsAndTheEnd) {
  WumpusView view(WumpusViewOptions{});
  WumpusView::Status s;
  s.x = 0;
  s.y = 0;
  s.heading = "right";
  s.hasArrow = true;
  view.agentSeen(1, s, {true, false, false, false, false}, std::nullopt, 0);
  view.turnOf(1, 1);
  s.x = 1;
  view.agentSeen(1, s, {false, true, false, false, false}, std::string("move"), 1);
  view.over(false, 2, 0);
  const auto snap = view.snapshot();
  ASSERT_EQ(snap["agents"].size(), 1u);
  EXPECT_EQ(snap["agents"][0]["x"], 1);
  ASSERT_EQ(snap["visited"].size(), 2u);
  EXPECT_EQ(snap["visited"][0]["breeze"], true);
  EXPECT_EQ(snap["visited"][1]["stench"], true);
  EXPECT_EQ(snap["actions"][0]["action"], "move");
  EXPECT_EQ(snap["over"]["turns"], 2);
  EXPECT_TRUE(snap["world"].is_null());
}

TEST(WumpusViewTest, ShowsTheWorldFileAndRefusesABrokenOne) {
  const auto dir = std::filesystem::temp_directory_path() / "studio-wumpus-view-test";
  std::filesystem::create_directories(dir);
  {
    std::ofstream(dir / "w.wwf") << R"({"playGroundSize": 4, "agentHasArrow": true,
      "playground": [{"x": 0, "y": 0, "isStartpoint": true, "startAgentID": 1},
      {"x": 2, "y": 2, "hasGold": true}, {"x": 3, "y": 1, "hasTrap": true},
      {"x": 1, "y": 3, "movableType": "WUMPUS"}]})";
    std::ofstream(dir / "bad.wwf") << "{ not json";
  }
  WumpusView view(WumpusViewOptions{{}, dir / "w.wwf"});
  const auto world = view.snapshot()["world"];
  EXPECT_EQ(world["size"], 4);
  EXPECT_EQ(world["gold"], nlohmann::json({2, 2}));
  EXPECT_EQ(world["traps"].size(), 1u);
  EXPECT_EQ(world["wumpi"].size(), 1u);
  EXPECT_THROW(WumpusView(WumpusViewOptions{{}, dir / "bad.wwf"}), InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace knowteam::studio
