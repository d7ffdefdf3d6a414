#include <gtest/gtest.h>

#include <fstream>

#include "AgentFixture.hpp"
#include "knowteam/commonsense/ConceptStore.hpp"
#include "knowteam/commonsense/DumpImporter.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/servicerobots/agent/Experiment.hpp"
#include "knowteam/servicerobots/agent/LocationKnowledge.hpp"

namespace knowteam::servicerobots::agent::test {
namespace {

TEST(LocationKnowledge, NoPriorWithoutKnowledge) {
  const World world = smallWorld();
  LocationKnowledge k(world.map());
  EXPECT_TRUE(k.priorities().empty());
}

TEST(LocationKnowledge, CommonsenseNamesTheMapsRoomTypes) {
  const World world = smallWorld();
  LocationKnowledge k(world.map());
  // The small map has no conference room: ConceptNet's word for one changes nothing.
  k.addCommonsense({{"kitchen", 2.0}, {"conference room", 5.0}, {"cafe", 9.0}});
  ASSERT_EQ(k.priorities().size(), 1u);
  EXPECT_EQ(k.priorities().at(RoomType::Kitchen), 200);
}

TEST(LocationKnowledge, TaughtLessonsAddAndExcept) {
  const World world = smallWorld();
  LocationKnowledge k(world.map());
  k.addCommonsense({{"kitchen", 2.0}});
  k.teach(kDefaultLesson);
  EXPECT_EQ(k.priorities().at(RoomType::Office), 100000);
  EXPECT_EQ(k.priorities().at(RoomType::Kitchen), 200);
  k.teach("-likely(kitchen).");
  EXPECT_EQ(k.priorities().count(RoomType::Kitchen), 0u);
  EXPECT_EQ(k.lessons(), 2u);
}

TEST(LocationKnowledge, ALessonThatDoesNotParseChangesNothing) {
  const World world = smallWorld();
  LocationKnowledge k(world.map());
  k.teach("likely(storeroom, 3).");
  const auto before = k.priorities();
  try {
    k.teach("likely(workroom 7", "human 4");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("human 4"), std::string::npos) << e.what();
  }
  EXPECT_EQ(k.priorities(), before);
  EXPECT_EQ(k.lessons(), 1u);
}

TEST(LocationKnowledge, Algorithm2OnASmallConceptNetStore) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "srsim-agent-cn";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  {
    std::ofstream csv(dir / "edges.csv");
    csv << "/a/[/r/AtLocation/,/c/en/cup/,/c/en/kitchen/]\t/r/AtLocation\t/c/en/cup\t/c/en/"
           "kitchen\t"
           "{\"weight\": 2.0}\n"
           "/a/[/r/IsA/,/c/en/kitchen/,/c/en/room/]\t/r/IsA\t/c/en/kitchen\t/c/en/room\t"
           "{\"weight\": 1.0}\n";
  }
  commonsense::ConceptStore store(dir / "store.sqlite");
  commonsense::importDump(store, dir / "edges.csv");
  const auto found = typicalCupLocations(store);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found.front().name, "kitchen");
  EXPECT_GT(found.front().weight, 0.0);
  const World world = smallWorld();
  LocationKnowledge k(world.map());
  k.addCommonsense(found);
  EXPECT_EQ(k.priorities().count(RoomType::Kitchen), 1u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace knowteam::servicerobots::agent::test
