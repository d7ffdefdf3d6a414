#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "knowteam/wumpus/Experiment.hpp"
#include "knowteam/wumpus/Solvability.hpp"

namespace knowteam::wumpus {
namespace {

ExperimentOptions small() {
  ExperimentOptions o;
  o.sizes = {4};
  o.agents = {1, 2};
  o.worlds = 2;
  o.seed = 11;
  o.threads = 2;
  return o;
}

TEST(Experiment, ASmallRunIsDeterministicAndWritesCsvAndPlots) {
  std::size_t progressCalls = 0;
  auto o = small();
  o.progress = [&](std::size_t, std::size_t) { ++progressCalls; };
  const auto a = runExperiment(o);
  // 1 agent: only without sharing; 2 agents: both.
  ASSERT_EQ(a.size(), 6u);
  EXPECT_EQ(progressCalls, 6u);
  const auto b = runExperiment(small());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].worldSeed, b[i].worldSeed);
    EXPECT_EQ(a[i].actions, b[i].actions);
    EXPECT_EQ(a[i].leftWithGold, b[i].leftWithGold);
    const auto range = hazardsFor(4);
    EXPECT_GE(a[i].wumpi, range.minWumpi);
    EXPECT_LE(a[i].traps, range.maxTraps);
    // The world of a run can be made again on its own (wumpus_costs analyses these worlds).
    const auto w = experimentWorld(a[i].size, a[i].agents, a[i].world, o.seed);
    EXPECT_EQ(w.wumpi, a[i].wumpi);
    EXPECT_EQ(w.traps, a[i].traps);
    EXPECT_EQ(int(w.world.wumpi.size()), a[i].wumpi);
    EXPECT_EQ(int(w.world.spawns.size()), a[i].agents);
  }
  const auto dir = std::filesystem::temp_directory_path() / "knowteam-wumpus-experiment-test";
  std::filesystem::create_directories(dir);
  writeCsv(a, dir / "runs.csv");
  std::ifstream csv(dir / "runs.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(
      header.rfind(
          "world,seed,size,agents,sharing,wumpi,traps,kind,solved,left_with_gold,deaths,actions",
          0),
      0u);
  const auto summary = summarise(a);
  EXPECT_EQ(summary.size(), 3u);
  EXPECT_NE(summaryTable(summary).find("| 4x4 | 2 | on |"), std::string::npos);
  for (const auto& p : writePlots(summary, dir)) {
    std::ifstream svg(p);
    std::string first;
    std::getline(svg, first);
    EXPECT_EQ(first.rfind("<svg", 0), 0u) << p;
  }
  std::filesystem::remove_all(dir);
}

// Under the original simulator's placement every world of the thesis's experiment can be drawn
// (the fullest: 6x6, 7 wumpi, 5 traps, 5 ladders on caves without breeze and stench), and the
// runs play those worlds.
TEST(Experiment, OriginalPlacementDrawsEveryWorldOfTheExperiment) {
  for (int size : {5, 6}) {
    for (int agents = 1; agents <= 5; ++agents) {
      for (int index = 0; index < 100; ++index) {
        const auto thesis = experimentWorld(size, agents, index, 1);
        const auto original = experimentWorld(size, agents, index, 1, Placement::OriginalSimulator);
        ASSERT_EQ(int(original.world.spawns.size()), agents);
        EXPECT_EQ(original.wumpi, thesis.wumpi);  // the same hazards drawn, placed anew
        EXPECT_EQ(original.traps, thesis.traps);
        EXPECT_FALSE(original.world.wumpi.count(original.world.gold));
        for (const auto& s : original.world.spawns)
          EXPECT_FALSE(breezeAt(original.world, s.cell) || stenchAt(original.world, s.cell))
              << size << "x" << size << " agents " << agents << " world " << index;
      }
    }
  }
  auto o = small();
  o.agents = {2};
  o.sharing = {true};
  o.placement = Placement::OriginalSimulator;
  const auto rows = runExperiment(o);
  ASSERT_EQ(rows.size(), 2u);
  for (const auto& r : rows) {
    const auto w = experimentWorld(r.size, r.agents, r.world, o.seed, o.placement);
    EXPECT_EQ(int(w.world.wumpi.size()), r.wumpi);
    EXPECT_EQ(r.kind, toString(classify(w.world).world));
  }
}

}  // namespace
}  // namespace knowteam::wumpus
