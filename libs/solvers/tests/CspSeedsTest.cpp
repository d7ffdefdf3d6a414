#include <gtest/gtest.h>

#include "ProblemBuilder.hpp"
#include "knowteam/solvers/csp/CspEngineSolver.hpp"
#include "knowteam/solvers/csp/SeedClusters.hpp"

using namespace knowteam;
using namespace knowteam::solvers::csp;
using knowteam::solvers::testing::ProblemBuilder;

TEST(SeedClusters, SimilarVotesMergeAndTheBiggestClusterComesFirst) {
  const std::vector<SeedVote> votes{
      {AgentId(1), {{0, 3.0}}},  {AgentId(2), {{0, 7.0}, {1, 1.0}}},
      {AgentId(3), {{0, 7.05}}}, {AgentId(4), {{0, 6.95}, {1, 1.02}}},
      {AgentId(5), {{1, 9.0}}},  // nothing in common with the others' first variable
  };
  const auto clusters = clusterSeeds(votes, 0.1);
  ASSERT_EQ(clusters.size(), 3U);
  EXPECT_EQ(clusters[0].agents, (std::vector<AgentId>{AgentId(2), AgentId(3), AgentId(4)}));
  EXPECT_NEAR(clusters[0].values.at(0), 7.0, 1e-12);
  EXPECT_NEAR(clusters[0].values.at(1), 1.01, 1e-12);
  EXPECT_EQ(clusters[1].agents, (std::vector<AgentId>{AgentId(1)}));
  EXPECT_EQ(clusters[2].agents, (std::vector<AgentId>{AgentId(5)}));
}

namespace {

// x, y in [0, 10] outside the circle of radius 2: almost any point is a solution, so a seed that
// is one is returned as it is, and the seeds decide the answer.
struct Scene {
  CspEngineSolver solver;
  ProblemBuilder b{solver, AgentId(1)};
  engine::SolverVariable* x = b.variable("x");
  engine::SolverVariable* y = b.variable("y");

  Scene() { b.textPart("CSP", "x in [0, 10]; y in [0, 10]; x*x + y*y >= 4", {x, y}); }

  void shares(AgentId agent, double vx, double vy) {
    b.teamValue(x, agent, engine::SolverValue::real(vx));
    b.teamValue(y, agent, engine::SolverValue::real(vy));
  }
  std::pair<double, double> solve() {
    const auto s = solver.getSolution(b.problem);
    EXPECT_TRUE(s.found) << s.message;
    return {s.values[0]->number().value(), s.values[1]->number().value()};
  }
};

}  // namespace

TEST(CspEngineSolverSeeds, TheBiggestClusterOfTeammatesValuesWins) {
  Scene two;
  two.shares(AgentId(4), 3.0, 3.0);
  two.shares(AgentId(2), 7.0, 7.0);
  two.shares(AgentId(3), 7.04, 6.96);
  const auto [x2, y2] = two.solve();
  EXPECT_NEAR(x2, 7.02, 1e-9);
  EXPECT_NEAR(y2, 6.98, 1e-9);

  Scene other;  // the same but the majority is at (3, 3)
  other.shares(AgentId(2), 7.0, 7.0);
  other.shares(AgentId(3), 3.0, 3.0);
  other.shares(AgentId(4), 3.02, 3.0);
  const auto [x3, y3] = other.solve();
  EXPECT_NEAR(x3, 3.01, 1e-9);
  EXPECT_NEAR(y3, 3.0, 1e-9);
}

TEST(CspEngineSolverSeeds, ThePreviousSolutionVotesForThisAgent) {
  Scene scene;
  scene.b.problem.previous.insert_or_assign(0, engine::SolverValue::real(5.0));
  scene.b.problem.previous.insert_or_assign(1, engine::SolverValue::real(5.0));
  scene.shares(AgentId(2), 5.05, 5.0);
  scene.shares(AgentId(3), 9.0, 9.0);
  const auto [x, y] = scene.solve();
  EXPECT_NEAR(x, 5.025, 1e-9);
  EXPECT_NEAR(y, 5.0, 1e-9);
}

TEST(CspEngineSolverSeeds, WithoutSeedsTheAnswerDependsOnlyOnTheOptionsSeed) {
  Scene a, b;
  EXPECT_EQ(a.solve(), b.solve());
  Scene seeded;
  seeded.shares(AgentId(2), 8.0, 1.0);
  EXPECT_NE(seeded.solve(), a.solve());
  EXPECT_EQ(seeded.solve(), std::make_pair(8.0, 1.0));
}

TEST(SeedClusters, AmongEqualSizesTheLowestAgentIdComesFirst) {
  const std::vector<SeedVote> votes{
      {AgentId(3), {{0, 1.0}}},
      {AgentId(2), {{0, 5.0}}},
      {AgentId(4), {{0, 9.0}}},
  };
  const auto clusters = clusterSeeds(votes, 0.1);
  ASSERT_EQ(clusters.size(), 3U);
  EXPECT_EQ(clusters[0].agents, (std::vector<AgentId>{AgentId(2)}));
  EXPECT_EQ(clusters[1].agents, (std::vector<AgentId>{AgentId(3)}));
  EXPECT_EQ(clusters[2].agents, (std::vector<AgentId>{AgentId(4)}));
}
