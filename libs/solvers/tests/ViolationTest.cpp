#include <gtest/gtest.h>

#include "knowteam/solvers/csp/Tape.hpp"
#include "knowteam/solvers/csp/Violation.hpp"

using namespace knowteam::solvers::csp;

namespace {
double v(const Formula& f, double x) {
  Tape tape(violation(f));
  return tape.value(std::vector<double>{x});
}
const Term x = Term::variable(0);
}  // namespace

TEST(Violation, IsZeroExactlyWhereEachComparisonHolds) {
  EXPECT_EQ(v(x <= 1.0, 1.0), 0.0);
  EXPECT_GT(v(x <= 1.0, 1.5), 0.0);
  EXPECT_GT(v(x < 1.0, 1.0), 0.0);
  EXPECT_EQ(v(x < 1.0, 0.5), 0.0);
  EXPECT_EQ(v(x >= 1.0, 1.0), 0.0);
  EXPECT_GT(v(x > 1.0, 1.0), 0.0);
  EXPECT_EQ(v(equal(x, 1.0), 1.0 + 1e-7), 0.0);
  EXPECT_GT(v(equal(x, 1.0), 1.01), 0.0);
  EXPECT_GT(v(notEqual(x, 1.0), 1.0), 0.0);
  EXPECT_EQ(v(notEqual(x, 1.0), 1.1), 0.0);
}

TEST(Violation, GrowsWithTheDistanceFromASolution) {
  EXPECT_LT(v(x <= 0.0, 1.0), v(x <= 0.0, 2.0));
}

TEST(Violation, ConnectivesAndNegation) {
  const Formula band = (x >= 1.0) && (x <= 2.0);
  EXPECT_EQ(v(band, 1.5), 0.0);
  EXPECT_GT(v(band, 3.0), 0.0);
  EXPECT_EQ(v(!band, 3.0), 0.0);  // De Morgan: x < 1 or x > 2
  EXPECT_GT(v(!band, 1.5), 0.0);
  const Formula either = (x <= -1.0) || (x >= 1.0);
  EXPECT_EQ(v(either, -2.0), 0.0);
  EXPECT_GT(v(either, 0.0), 0.0);
  EXPECT_EQ(v(implies(x > 0.0, x > 5.0), -1.0), 0.0);
  EXPECT_GT(v(implies(x > 0.0, x > 5.0), 1.0), 0.0);
  EXPECT_EQ(v(Formula::truth(true), 0.0), 0.0);
  EXPECT_GT(v(Formula::truth(false), 0.0), 0.0);
  EXPECT_EQ(v(!Formula::truth(false), 0.0), 0.0);
}
