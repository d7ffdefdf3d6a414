#include <gtest/gtest.h>

#include <sstream>

#include "AgentFixture.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/servicerobots/agent/Experiment.hpp"
#include "knowteam/servicerobots/agent/SummaryPlot.hpp"

namespace knowteam::servicerobots::agent::test {
namespace {

ExperimentOptions smallExperiment(KnowledgeConfig config, std::uint64_t seed) {
  ExperimentOptions o;
  o.config = config;
  o.tasks = 6;
  o.seed = seed;
  o.robots = 2;
  o.map = smallMapDir() / "Small.tmx";
  o.commonsense = kitchenCommonsense();
  o.maxTicks = 30 * 60 * 10;
  return o;
}

TEST(Experiment, SameSeedSameResults) {
  const auto plans = loadTransportPlans();
  const auto a = runExperiment(smallExperiment(KnowledgeConfig::Shared, 7), *plans);
  const auto b = runExperiment(smallExperiment(KnowledgeConfig::Shared, 7), *plans);
  ASSERT_FALSE(a.hitTickLimit);
  ASSERT_EQ(a.tasks.size(), 6u);
  std::ostringstream ca, cb;
  writeCsv(ca, a.tasks);
  writeCsv(cb, b.tasks);
  EXPECT_EQ(ca.str(), cb.str());
  EXPECT_EQ(a.ticks, b.ticks);
  // The department's lesson and six Commands at least, and the robots' Informs and Queries.
  EXPECT_GT(a.speechActs, 2u + 6u);
  EXPECT_EQ(a.speechActs, b.speechActs);
  const auto c = runExperiment(smallExperiment(KnowledgeConfig::Shared, 8), *plans);
  std::ostringstream cc;
  writeCsv(cc, c.tasks);
  EXPECT_NE(ca.str(), cc.str());
}

TEST(Experiment, EveryConfigurationCompletesItsTasks) {
  const auto plans = loadTransportPlans();
  for (auto config : allKnowledgeConfigs()) {
    const auto r = runExperiment(smallExperiment(config, 3), *plans);
    EXPECT_FALSE(r.hitTickLimit) << toString(config);
    EXPECT_EQ(r.tasks.size(), 6u) << toString(config);
    for (const auto& t : r.tasks) {
      EXPECT_GT(t.seconds, 0.0);
      EXPECT_EQ(t.config, config);
      EXPECT_TRUE(t.robot == 1 || t.robot == 2);
    }
  }
}

TEST(Experiment, ThreeRobotsOnTheDepartmentMap) {
  const auto plans = loadTransportPlans();
  ExperimentOptions o;
  o.config = KnowledgeConfig::Shared;
  o.tasks = 5;
  o.seed = 2;
  o.map = departmentMap();
  o.commonsense = kitchenCommonsense();
  o.maxTicks = 30 * 60 * 10;
  const auto r = runExperiment(o, *plans);
  EXPECT_FALSE(r.hitTickLimit);
  ASSERT_EQ(r.tasks.size(), 5u);
  for (const auto& t : r.tasks)
    EXPECT_TRUE(t.robot >= 1 && t.robot <= 3);
}

TEST(Experiment, SummaryAndCsv) {
  const std::vector<TaskRecord> tasks = {{1, KnowledgeConfig::Human, 2.0, 1},
                                         {2, KnowledgeConfig::Human, 4.0, 2}};
  const auto s = summarise(tasks);
  EXPECT_EQ(s.count, 2u);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_NEAR(s.sd, 1.41421356, 1e-6);
  std::ostringstream out;
  writeCsv(out, tasks);
  EXPECT_EQ(out.str(), "task,config,seconds,robot\n1,human,2,1\n2,human,4,2\n");
  EXPECT_EQ(summarise({}).count, 0u);
}

TEST(Experiment, SummaryPlotHasABarPairPerConfiguration) {
  std::ostringstream svg;
  writeSummarySvg(svg, {{"sensors", 4.2, 5.1, 10.03, 8.52}, {"shared", 3.1, 2.5, 7.11, 4.25}});
  const std::string text = svg.str();
  std::size_t rects = 0;
  for (auto at = text.find("<rect"); at != std::string::npos; at = text.find("<rect", at + 1))
    ++rects;
  EXPECT_EQ(rects, 4u);
  EXPECT_NE(text.find(">sensors<"), std::string::npos);
  EXPECT_NE(text.find(">shared<"), std::string::npos);
  EXPECT_EQ(text.rfind("</svg>\n"), text.size() - 7);
}

TEST(Experiment, BadOptionsAreRefused) {
  const auto plans = loadTransportPlans();
  auto o = smallExperiment(KnowledgeConfig::Sensors, 1);
  o.robots = 0;
  EXPECT_THROW(runExperiment(o, *plans), InputError);
  o.robots = 1;
  o.map = smallMapDir() / "Missing.tmx";
  EXPECT_THROW(runExperiment(o, *plans), InputError);
}

TEST(Experiment, ConfigurationNames) {
  EXPECT_EQ(parseKnowledgeConfig("all"), KnowledgeConfig::Shared);
  EXPECT_EQ(parseKnowledgeConfig("commonsense"), KnowledgeConfig::Commonsense);
  EXPECT_FALSE(parseKnowledgeConfig("maybe"));
  for (auto c : allKnowledgeConfigs())
    EXPECT_EQ(parseKnowledgeConfig(toString(c)), c);
}

}  // namespace
}  // namespace knowteam::servicerobots::agent::test
