#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "knowteam/core/Error.hpp"
#include "knowteam/wumpus/WorldFile.hpp"
#include "knowteam/wumpus/WorldGenerator.hpp"

namespace knowteam::wumpus {
namespace {

std::string errorOf(std::string_view text) {
  try {
    parseWorldFile(text, "w.wwf");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(WorldFile, RoundTripsGeneratedWorlds) {
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    World w = generateWorld({5, 3, 4, 3, seed % 2 == 0}, seed);
    EXPECT_EQ(parseWorldFile(worldFileText(w)), w);
  }
}

TEST(WorldFile, WritesTheOriginalSimulatorsFields) {
  World w = generateWorld({4, 1, 1, 1, true}, 3);
  auto text = worldFileText(w);
  for (const char* field :
       {"playGroundSize", "wumpusCount", "trapCount", "agentHasArrow", "playground", "hasTrap",
        "hasGold", "hasStench", "hasBreeze", "isStartpoint", "startAgentID", "movableType",
        "agentHeading", "agentId"}) {
    EXPECT_NE(text.find(std::string("\"") + field + "\""), std::string::npos) << field;
  }
}

TEST(WorldFile, ReadsTheShippedExample) {
  World w = loadWorldFile(KNOWTEAM_SOURCE_DIR "/examples/wumpus/two-agents.wwf");
  EXPECT_EQ(w.size, 4);
  EXPECT_EQ(w.spawns.size(), 2u);
  EXPECT_EQ(w.gold, (Cell{2, 2}));
}

TEST(WorldFile, BrokenFilesGiveClearErrors) {
  EXPECT_NE(errorOf("{\n  \"playGroundSize\": 4,\n  oops\n}").find("w.wwf:3:"), std::string::npos)
      << errorOf("{\n  \"playGroundSize\": 4,\n  oops\n}");
  EXPECT_NE(errorOf("[]").find("JSON object"), std::string::npos);
  EXPECT_NE(errorOf("{\"playground\": []}").find("missing field 'playGroundSize'"),
            std::string::npos);
  EXPECT_NE(
      errorOf("{\"playGroundSize\": \"four\", \"playground\": []}").find("must be an integer"),
      std::string::npos);
  const std::string gold = R"({"x":0,"y":0,"hasGold":true})";
  EXPECT_NE(errorOf(R"({"playGroundSize":4,"playground":[{"x":9,"y":0}]})")
                .find("playground[0] (9,0)]: tile is outside"),
            std::string::npos)
      << errorOf(R"({"playGroundSize":4,"playground":[{"x":9,"y":0}]})");
  EXPECT_NE(errorOf(R"({"playGroundSize":4,"playground":[)" + gold + "," + gold + "]}")
                .find("second tile"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"playGroundSize":4,"playground":[{"x":0,"y":0,"hasTrap":"yes"}]})")
                .find("true or false"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"playGroundSize":4,"playground":[{"x":1,"y":0}]})")
                .find("exactly one tile with hasGold"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"playGroundSize":4,"wumpusCount":2,"playground":[)" + gold + "]}")
                .find("wumpusCount is 2"),
            std::string::npos);
  EXPECT_NE(
      errorOf(R"({"playGroundSize":4,"playground":[{"x":0,"y":0,"hasGold":true,"hasTrap":true}]})")
          .find("gold (0,0) is on a trap"),
      std::string::npos);
  EXPECT_NE(errorOf(R"({"playGroundSize":4,"playground":[)" + gold +
                    R"(,{"x":1,"y":0,"movableType":"DRAGON"}]})")
                .find("movableType 'DRAGON'"),
            std::string::npos);
  EXPECT_NE(
      errorOf(R"({"playGroundSize":4,"playground":[)" + gold +
              R"(,{"x":1,"y":0,"isStartpoint":true,"startAgentID":1,"agentHeading":"NORTH"}]})")
          .find("agentHeading 'NORTH'"),
      std::string::npos);
  EXPECT_THROW(loadWorldFile("/nonexistent/w.wwf"), InputError);
}

TEST(WorldFile, SavesAndLoads) {
  auto path = std::filesystem::temp_directory_path() / "knowteam-wumpus-test.wwf";
  World w = generateWorld({6, 2, 3, 4, true}, 9);
  saveWorldFile(w, path);
  EXPECT_EQ(loadWorldFile(path), w);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace knowteam::wumpus
