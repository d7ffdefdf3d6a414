#include <gtest/gtest.h>

#include "AgentFixture.hpp"
#include "knowteam/servicerobots/agent/WorldModel.hpp"

namespace knowteam::servicerobots::agent::test {
namespace {

TEST(Sighting, TextRoundTrip) {
  const Sighting seen{1003, CupColour::Yellow, Cell{12, 5}};
  EXPECT_EQ(sightingText(seen), "cupAt(1003,yellow,12,5).");
  const auto back = parseSighting(sightingText(seen));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->cupId, 1003);
  EXPECT_EQ(back->colour, CupColour::Yellow);
  EXPECT_EQ(back->cell, seen.cell);
  EXPECT_FALSE(parseSighting("gone(7).")->cell);
  EXPECT_FALSE(parseSighting("cupAt(1,green,1,1)."));
  EXPECT_FALSE(parseSighting("cupAt(1,red,1,1). extra"));
  EXPECT_FALSE(parseSighting("likely(kitchen,1)."));
}

TEST(WorldModel, RemembersCupsAndForgetsThemWhenTheirCellIsSeenEmpty) {
  const World world = smallWorld();
  WorldModel model(world.map());
  Perception p;
  p.agentId = 1;
  p.position = {2, 5};
  p.visibleCells = {{2, 5}, {2, 4}, {2, 3}, {2, 2}};
  p.cups = {{1000, CupColour::Red, {2, 2}}};
  auto changes = model.addPerception({}, 1, p);
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].cell, (std::optional<Cell>{Cell{2, 2}}));
  ASSERT_TRUE(model.cup(1000));
  EXPECT_EQ(model.lastSeen({2, 3}), std::optional<std::uint64_t>(1));
  EXPECT_FALSE(model.lastSeen({9, 1}));
  // Seen again where it was: nothing new to tell.
  EXPECT_TRUE(model.addPerception({}, 2, p).empty());
  // Out of sight it stays believed.
  p.visibleCells = {{2, 5}};
  p.cups.clear();
  EXPECT_TRUE(model.addPerception({}, 3, p).empty());
  EXPECT_TRUE(model.cup(1000));
  // Its cell in sight, the cup not there: gone.
  p.visibleCells = {{2, 5}, {2, 2}};
  changes = model.addPerception({}, 4, p);
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_FALSE(changes[0].cell);
  EXPECT_FALSE(model.cup(1000));
  EXPECT_EQ(model.perceptions().size(), 4u);
}

TEST(WorldModel, TeammatesInformsAndBoundedBuffers) {
  const World world = smallWorld();
  WorldModel model(world.map());
  for (int i = 0; i < 100; ++i) {
    dialogue::SpeechAct act;
    act.performative = dialogue::Performative::Inform;
    act.content =
        dialogue::Program{"cupAt(1001,blue,8," + std::to_string(1 + i % 3) + ").\n", false};
    model.addSpeechAct({}, act);
    model.tell(*parseSighting(
                   std::get<dialogue::Program>(act.content)
                       .text.substr(0, std::get<dialogue::Program>(act.content).text.size() - 1)),
               static_cast<std::uint64_t>(i));
  }
  EXPECT_LE(model.speechActs().size(), model.speechActs().capacity());
  ASSERT_TRUE(model.cup(1001));
  EXPECT_TRUE(model.cup(1001)->told);
  EXPECT_EQ(model.cup(1001)->cell, (Cell{8, 1 + 99 % 3}));
  model.tell(*parseSighting("gone(1001)."), 100);
  EXPECT_FALSE(model.cup(1001));
  // Told cups age; the robot's own sightings do not.
  model.tell(*parseSighting("cupAt(1001,blue,8,2)."), 100);
  model.forgetToldBefore(100);
  EXPECT_TRUE(model.cup(1001));
  model.forgetToldBefore(101);
  EXPECT_FALSE(model.cup(1001));
}

}  // namespace
}  // namespace knowteam::servicerobots::agent::test
