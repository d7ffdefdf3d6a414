// Tiled maps: the department map as the thesis used it, the small map, and broken files.
#include <gtest/gtest.h>

#include "TestMaps.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/servicerobots/TmxLoader.hpp"

namespace knowteam::servicerobots {
namespace {

int countRooms(const GridMap& map, RoomType type) {
  int n = 0;
  for (const auto& r : map.rooms())
    n += r.type == type ? 1 : 0;
  return n;
}

TEST(TmxLoader, TheDepartmentMap) {
  const GridMap map = loadTmxMap(test::departmentDir() / "Department.tmx");
  EXPECT_EQ(map.width(), 121);
  EXPECT_EQ(map.height(), 38);
  EXPECT_EQ(map.rooms().size(), 27u);
  EXPECT_TRUE(map.isWall({0, 0}));
  EXPECT_TRUE(map.isWall({120, 37}));
  EXPECT_TRUE(map.isWall({-1, 5}));
  int free = 0;
  for (int y = 0; y < map.height(); ++y)
    for (int x = 0; x < map.width(); ++x)
      if (!map.isWall({x, y})) {
        ++free;
        EXPECT_NE(map.roomAt({x, y}), nullptr) << toString(Cell{x, y});  // every floor cell
      }
  EXPECT_EQ(free, 3694);
  const Room* kitchen = map.room("1405b");
  ASSERT_NE(kitchen, nullptr);
  EXPECT_EQ(kitchen->type, RoomType::Kitchen);
  EXPECT_EQ(kitchen->id, 14052);
  EXPECT_EQ(map.roomAt({72, 19}), kitchen);  // where cup 1000 starts
  EXPECT_EQ(countRooms(map, RoomType::Kitchen), 1);
  EXPECT_EQ(countRooms(map, RoomType::Office), 9);
  EXPECT_EQ(map.room("1407")->type, RoomType::Floor);
  EXPECT_TRUE(map.doors().empty());  // the department's doors are in Objects.conf
}

TEST(TmxLoader, TheDepartmentWorld) {
  const World world = test::departmentWorld();
  EXPECT_EQ(world.cups().size(), 8u);
  EXPECT_EQ(world.doors().size(), 26u);
  for (const auto& c : world.cups())
    EXPECT_EQ(world.map().roomAt(*c.cell)->type, RoomType::Kitchen);
}

TEST(TmxLoader, TheSmallMap) {
  const GridMap map = loadTmxMap(test::smallMapDir() / "Small.tmx");
  EXPECT_EQ(map.width(), 14);
  EXPECT_EQ(map.height(), 8);
  ASSERT_EQ(map.rooms().size(), 4u);
  EXPECT_EQ(map.roomAt({1, 1})->type, RoomType::Kitchen);
  EXPECT_EQ(map.roomAt({9, 3})->type, RoomType::Office);
  EXPECT_EQ(map.roomAt({12, 2})->type, RoomType::Storeroom);
  EXPECT_EQ(map.roomAt({5, 5})->name, "corridor");
  EXPECT_EQ(map.roomAt({2, 4}), nullptr);
  EXPECT_FALSE(map.isWall({2, 4}));  // a door tile
  ASSERT_EQ(map.doors().size(), 3u);
  EXPECT_EQ(map.doors()[1].cell, (Cell{7, 4}));
  EXPECT_FALSE(map.doors()[1].open);
}

class BrokenTmx : public ::testing::Test {
 protected:
  void SetUp() override {
    original = test::readFile(test::smallMapDir() / "Small.tmx");
    test::writeTemp("Tiles.tsx", test::readFile(test::smallMapDir() / "Tiles.tsx"));
    test::writeTemp("Rooms.tsx", test::readFile(test::smallMapDir() / "Rooms.tsx"));
  }
  // Loads the small map with `from` replaced by `to` (the first occurrence after `after`) and
  // expects an InputError containing each of `parts`.
  void expectError(const std::string& from, const std::string& to,
                   const std::vector<std::string>& parts, const std::string& after = {}) {
    std::string text = original;
    const auto start = after.empty() ? 0 : text.find(after);
    ASSERT_NE(start, std::string::npos) << after;
    const auto at = text.find(from, start);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    expectErrorIn(text, parts);
  }
  void expectErrorIn(const std::string& text, const std::vector<std::string>& parts) {
    const auto file = test::writeTemp("Small.tmx", text);
    try {
      loadTmxMap(file);
      ADD_FAILURE() << "no error for\n" << text;
    } catch (const InputError& e) {
      EXPECT_NE(e.where().file.find("Small.tmx"), std::string::npos) << e.what();
      for (const auto& p : parts)
        EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
    }
  }
  std::string original;
};

TEST_F(BrokenTmx, NotXml) {
  expectError("</layer>", "</layr>", {"Small.tmx:", "not well-formed XML"});
}

TEST_F(BrokenTmx, AnUnknownTile) {
  // Line 8 is the map layer's second row; (3,1) is the fourth value in it.
  expectError("3,0,0,0,0,3", "3,0,0,99,0,3",
              {"Small.tmx:8 [layer map (3,1)]", "tile 99 is in no tileset"});
}

TEST_F(BrokenTmx, ATileIdThatIsNotANumber) {
  expectError("3,0,0,0,0,3", "3,0,x,0,0,3", {"Small.tmx:8 [layer map]", "'x' is not a tile id"});
}

TEST_F(BrokenTmx, TooFewTiles) {
  expectError("3,3,3,3,3,3,3,3,3,3,3,3,3,3,\n", "", {"[layer map]", "holds 98 tiles, not 14 x 8"});
}

TEST_F(BrokenTmx, NoWallLayer) {
  std::string text = original;
  const auto from = text.find("<layer name=\"map\"");
  const auto to = text.find("</layer>", from) + std::string("</layer>").size();
  text.erase(from, to - from);
  expectErrorIn(text, {"Small.tmx:2 [map]", "no layer named 'map'"});
}

TEST_F(BrokenTmx, ARoomOfTwoTypes) {
  expectError("21,21", "21,18",
              {"[layer kitchen (2,1)]", "mixes tile types 'kitchen' and 'workroom'"},
              "<layer name=\"kitchen\"");
}

TEST_F(BrokenTmx, ATileThatIsNoRoomType) {
  expectError("21,21", "3,3", {"[layer kitchen (1,1)]", "tile type 'wall' is not a room type"},
              "<layer name=\"kitchen\"");
}

TEST_F(BrokenTmx, TwoRoomsOnOneCell) {
  expectError("0,0,0,0,0,0,25,25,0", "0,25,0,0,0,0,25,25,0",
              {"[layer store]", "cell (6,1) is already in room office"}, "<layer name=\"store\"");
}

TEST_F(BrokenTmx, EncodingsOtherThanCsv) {
  expectError("encoding=\"csv\"", "encoding=\"base64\"", {"[layer map]", "only CSV-encoded"});
}

TEST_F(BrokenTmx, AMissingTileset) {
  expectError("source=\"Rooms.tsx\"", "source=\"Nowhere.tsx\"",
              {"Small.tmx:4 [tileset Nowhere.tsx]", "cannot read"});
}

TEST_F(BrokenTmx, ABadSize) {
  expectError("width=\"14\" height=\"8\" tilewidth", "width=\"0\" height=\"8\" tilewidth",
              {"[map]", "size 0 x 8 is out of range"});
  expectError("<layer name=\"office\" width=\"14\"", "<layer name=\"office\" width=\"13\"",
              {"[layer office]", "size differs"});
}

TEST(TmxLoader, MissingFile) {
  EXPECT_THROW(loadTmxMap("/nonexistent/map.tmx"), InputError);
}

}  // namespace
}  // namespace knowteam::servicerobots
