#include <gtest/gtest.h>

#include <cmath>

#include "knowteam/core/Error.hpp"
#include "knowteam/solvers/csp/CspSolver.hpp"

using namespace knowteam;
using namespace knowteam::solvers::csp;

TEST(CspSolver, SolvesANonLinearEquation) {
  Problem p;
  const Term x = p.addVariable("x", {-10.0, 10.0});
  p.require(equal(x * x, 4.0) && x > 0.0);
  const auto r = CspSolver().solve(p);
  ASSERT_TRUE(r.satisfied);
  EXPECT_NEAR(r.values[0], 2.0, 1e-5);
  EXPECT_EQ(r.violation, 0.0);
}

TEST(CspSolver, AgentsChoosePositionsAtLeastADistanceApart) {
  constexpr int kAgents = 5;
  constexpr double kDistance = 3.0;
  Problem p;
  std::vector<Term> xs, ys;
  for (int i = 0; i < kAgents; ++i) {
    xs.push_back(p.addVariable("x" + std::to_string(i), {0.0, 10.0}));
    ys.push_back(p.addVariable("y" + std::to_string(i), {0.0, 10.0}));
  }
  for (int i = 0; i < kAgents; ++i) {
    for (int j = i + 1; j < kAgents; ++j) {
      p.require(pow(xs[i] - xs[j], 2.0) + pow(ys[i] - ys[j], 2.0) >= kDistance * kDistance);
    }
  }
  const auto r = CspSolver().solve(p);
  ASSERT_TRUE(r.satisfied);
  for (int i = 0; i < kAgents; ++i) {
    for (int j = i + 1; j < kAgents; ++j) {
      const double dx = r.values[2 * i] - r.values[2 * j];
      const double dy = r.values[2 * i + 1] - r.values[2 * j + 1];
      EXPECT_GE(std::hypot(dx, dy), kDistance - 1e-9) << i << "," << j;
    }
  }
}

TEST(CspSolver, MaximisesTheUtilityAmongSolutions) {
  Problem p;
  const Term x = p.addVariable("x", {-2.0, 2.0});
  const Term y = p.addVariable("y", {-2.0, 2.0});
  p.require(x * x + y * y <= 1.0);
  p.maximise(x + y);
  const auto r = CspSolver().solve(p);
  ASSERT_TRUE(r.satisfied);
  ASSERT_TRUE(r.utility.has_value());
  EXPECT_GT(*r.utility, std::sqrt(2.0) - 0.01);  // the optimum is sqrt(2) at (0.707, 0.707)
  EXPECT_LE(r.values[0] * r.values[0] + r.values[1] * r.values[1], 1.0);
}

TEST(CspSolver, HandlesDisjunctions) {
  Problem p;
  const Term x = p.addVariable("x", {-10.0, 10.0});
  p.require(((x < -5.0) || (x > 5.0)) && (x * x < 36.0));
  const auto r = CspSolver().solve(p);
  ASSERT_TRUE(r.satisfied);
  EXPECT_GT(std::fabs(r.values[0]), 5.0);
  EXPECT_LT(std::fabs(r.values[0]), 6.0);
}

TEST(CspSolver, ReportsNoSolutionWithinTheBudget) {
  Problem p;
  const Term x = p.addVariable("x", {-10.0, 10.0});
  p.require(x * x < -1.0);
  CspOptions options;
  options.maxEvaluations = 5000;
  const auto r = CspSolver(options).solve(p);
  EXPECT_FALSE(r.satisfied);
  EXPECT_GT(r.violation, 0.0);
  EXPECT_LE(r.evaluations, 5000u);
  EXPECT_EQ(r.values.size(), 1u);  // the least violating point found
  EXPECT_FALSE(CspSolver(options).existsSolution(p));
}

TEST(CspSolver, TriesSeedsFirst) {
  Problem p;
  const Term x = p.addVariable("x", {0.0, 100.0});
  p.require((x >= 41.0) && (x <= 42.0));
  const auto r = CspSolver().solve(p, {{41.5}});
  ASSERT_TRUE(r.satisfied);
  EXPECT_EQ(r.restarts, 1u);
  EXPECT_DOUBLE_EQ(r.values[0], 41.5);
}

TEST(CspSolver, IsDeterministicForASeed) {
  Problem p;
  const Term x = p.addVariable("x", {-10.0, 10.0});
  const Term y = p.addVariable("y", {-10.0, 10.0});
  p.require(equal(sin(x) + cos(y), 1.0) && equal(x * y, 2.0));
  CspOptions options;
  options.seed = 99;
  const auto a = CspSolver(options).solve(p);
  const auto b = CspSolver(options).solve(p);
  ASSERT_TRUE(a.satisfied);
  EXPECT_EQ(a.values, b.values);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_NEAR(std::sin(a.values[0]) + std::cos(a.values[1]), 1.0, 1e-5);
  EXPECT_NEAR(a.values[0] * a.values[1], 2.0, 1e-5);
}

namespace {
// A clock that moves 1 ms every time it is read: the solver's time budget is then a count of
// clock reads, which makes the test exact.
class TickingClock final : public Clock {
 public:
  TimePoint now() const override { return now_ += std::chrono::milliseconds(1); }
  bool sleepUntil(TimePoint, std::stop_token) override { return true; }
  Timer startTimer(TimePoint, Callback) override { return {}; }
  Timer startPeriodic(Duration, Callback) override { return {}; }

 private:
  mutable TimePoint now_{};
};
}  // namespace

TEST(CspSolver, StopsWhenTheTimeBudgetIsUsed) {
  TickingClock clock;
  Problem p;
  const Term x = p.addVariable("x", {-10.0, 10.0});
  p.require(x * x < -1.0);
  CspOptions options;
  options.clock = &clock;
  options.maxTime = std::chrono::milliseconds(50);
  options.maxEvaluations = 1000000;
  const auto r = CspSolver(options).solve(p);
  EXPECT_FALSE(r.satisfied);
  EXPECT_LT(r.evaluations, 100u);  // about one evaluation per clock read
}

TEST(CspSolver, RefusesEmptyDomains) {
  Problem p;
  EXPECT_THROW(p.addVariable("x", {1.0, 0.0}), InputError);
  EXPECT_THROW(p.addVariable("y", {0.0, INFINITY}), InputError);
  EXPECT_EQ(p.variableCount(), 0u);
}
