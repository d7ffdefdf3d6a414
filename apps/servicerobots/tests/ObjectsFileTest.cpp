// The Objects.conf format of service-robot-ai, and what the World checks about its objects.
#include <gtest/gtest.h>

#include "TestMaps.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/servicerobots/ObjectsFile.hpp"
#include "knowteam/servicerobots/TmxLoader.hpp"

namespace knowteam::servicerobots {
namespace {

// Expects parseObjects to fail with "<file>:<line> [object <id>]: <message>" containing `what`.
void expectError(const std::string& text, const std::string& what) {
  try {
    parseObjects(text, "o.conf");
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(ObjectsFile, TheDepartmentsObjects) {
  const auto objects = loadObjects(test::departmentDir() / "Objects.conf");
  ASSERT_EQ(objects.size(), 34u);
  int cups = 0, doors = 0, open = 0;
  for (const auto& o : objects) {
    cups += cupColour(o.type) ? 1 : 0;
    doors += o.type == ObjectType::Door ? 1 : 0;
    open += o.type == ObjectType::Door && o.open ? 1 : 0;
  }
  EXPECT_EQ(cups, 8);
  EXPECT_EQ(doors, 26);
  EXPECT_EQ(open, 26);
  EXPECT_EQ(objects[0].id, 1000);
  EXPECT_EQ(objects[0].type, ObjectType::CupRed);
  EXPECT_EQ(objects[0].cell, (Cell{72, 19}));
  EXPECT_EQ(objects[0].line, 3u);
}

TEST(ObjectsFile, BrokenFilesSayWhereAndWhat) {
  expectError("[Objects]\n  [7]\n    type = cup_green\n",
              "o.conf:3 [object 7]: unknown type 'cup_green'");
  expectError("[Objects]\n  [7]\n    type = door\n    x = 1\n    y = 2\n    colour = red\n",
              "o.conf:6 [object 7]: unknown key 'colour'");
  expectError("[Objects]\n  [7]\n    type = door\n    x = one\n",
              "o.conf:4 [object 7]: x = 'one' is not an integer");
  expectError("[Objects]\n  [7]\n    type = door\n    x = 1\n  [!7]\n",
              "o.conf:5 [object 7]: object 7 needs both x and y");
  expectError("[Objects]\n  [7]\n    x = 1\n    y = 1\n  [!7]\n", "object 7 has no type");
  expectError("[Objects]\n  [7]\n    type = door\n    x = 1\n    y = 1\n  [!8]\n",
              "o.conf:6 [object 7]: [!8] closes no open block (open: [7])");
  expectError("[Objects]\n  [7]\n    type = door\n    x = 1\n    y = 1\n",
              "o.conf:5 [object 7]: object block [7] is not closed");
  expectError("[Objects]\n  [7]\n  type = cup_red\n  x = 1\n  y = 1\n  [!7]\n  [7]\n",
              "o.conf:7 [object 7]: object id 7 is used twice");
  expectError("[7]\n", "o.conf:1: object block [7] outside [Objects]");
  expectError("[Objects]\n  [x7]\n", "o.conf:2: object id 'x7' is not an integer");
  expectError("[Objects]\n  type = door\n", "o.conf:2: 'key = value' outside an object block");
  expectError("[Objects]\n  [7]\n  type = cup_red\n  open = true\n  x = 1\n  y = 1\n  [!7]\n",
              "only doors have 'open'");
  expectError("[Objects]\n  [7]\n  type = door\n  open = maybe\n", "open = 'maybe' is neither");
  expectError("[Objects]\n  [7]\n  type = door\n  x = 1\n  x = 2\n",
              "o.conf:5 [object 7]: 'x' is given twice");
  expectError("[Objects]\n", "[Objects] is not closed with [!Objects]");
  expectError("# nothing\n", "no [Objects] section");
  expectError("[Objects]\n  [7\n", "o.conf:2: a section header must end with ']'");
  EXPECT_THROW(loadObjects("/nonexistent/Objects.conf"), InputError);
}

TEST(ObjectsFile, TheWorldRefusesObjectsThatDoNotFitTheMap) {
  const GridMap map = loadTmxMap(test::smallMapDir() / "Small.tmx");
  auto expectWorldError = [&](const std::string& block, const std::string& what) {
    const auto objects = parseObjects("[Objects]\n" + block + "[!Objects]\n", "o.conf");
    try {
      World world(map, objects, "o.conf");
      ADD_FAILURE() << "no error for " << block;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  expectWorldError("[5]\ntype = cup_red\nx = 0\ny = 0\n[!5]\n",
                   "o.conf:2 [object 5]: cup_red at (0,0) is on a wall");
  expectWorldError("[5]\ntype = cup_red\nx = 40\ny = 1\n[!5]\n", "is outside the 14 x 8 map");
  expectWorldError(
      "[5]\ntype = cup_red\nx = 1\ny = 1\n[!5]\n[6]\ntype = cup_blue\nx = 1\ny = 1\n[!6]\n",
      "o.conf:7 [object 6]: cup at (1,1) is where cup 5 is");
  expectWorldError("[5]\ntype = cup_red\nx = 2\ny = 4\n[!5]\n",
                   "[object 5]: cup on the door at (2,4)");
  expectWorldError("[5]\ntype = human\nx = 7\ny = 4\n[!5]\n", "[object 5]: human 5 cannot start");
}

TEST(ObjectsFile, DoorsOnlyDrawnInTheMapGetTheirOwnIds) {
  const World world = test::smallWorld();
  ASSERT_EQ(world.doors().size(), 3u);
  EXPECT_EQ(world.doorAt({2, 4})->id, 1010);
  EXPECT_FALSE(world.doorAt({7, 4})->open);
  EXPECT_EQ(world.doorAt({11, 4})->id, 2001);  // after the largest object id (human 2000)
  EXPECT_TRUE(world.doorAt({11, 4})->open);
  EXPECT_EQ(world.cups().size(), 3u);
  ASSERT_EQ(world.agents().size(), 1u);
  EXPECT_EQ(world.agents()[0].kind, AgentKind::Human);
}

}  // namespace
}  // namespace knowteam::servicerobots
