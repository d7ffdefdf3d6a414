#include <gtest/gtest.h>

#include <cmath>

#include "knowteam/core/Error.hpp"
#include "knowteam/solvers/csp/ExpressionParser.hpp"
#include "knowteam/solvers/csp/Tape.hpp"
#include "knowteam/solvers/csp/Violation.hpp"

using namespace knowteam;
using namespace knowteam::solvers::csp;

namespace {

const std::map<std::string, Term, std::less<>> kVars{{"x", Term::variable(0)},
                                                     {"y", Term::variable(1)}};

bool holds(std::string_view text, double x, double y) {
  Tape tape(violation(ExpressionParser(kVars).parseFormula(text)));
  return tape.value(std::vector<double>{x, y}) == 0.0;
}

double value(std::string_view text, double x, double y) {
  Tape tape(ExpressionParser(kVars).parseTerm(text));
  return tape.value(std::vector<double>{x, y});
}

std::string errorOf(std::string_view text) {
  try {
    ExpressionParser(kVars).parseFormula(text, "Serve.pml#1402");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(ExpressionParser, ArithmeticFollowsTheUsualPrecedence) {
  EXPECT_DOUBLE_EQ(value("1 + 2 * 3", 0, 0), 7.0);
  EXPECT_DOUBLE_EQ(value("(1 + 2) * 3", 0, 0), 9.0);
  EXPECT_DOUBLE_EQ(value("2 ^ 3 ^ 2", 0, 0), 512.0);  // right-associative
  EXPECT_DOUBLE_EQ(value("-x ^ 2", 3, 0), -9.0);
  EXPECT_DOUBLE_EQ(value("x - y - 1", 5, 2), 2.0);
  EXPECT_DOUBLE_EQ(value("x / y / 2", 8, 2), 2.0);
  EXPECT_DOUBLE_EQ(value("min(x, y) + max(x, y) + abs(-2) + pow(y, 2)", 1, 3), 15.0);
  EXPECT_NEAR(value("sin(x)^2 + cos(x)^2 + sqrt(4) + exp(0) + log(1)", 0.7, 0), 4.0, 1e-12);
  EXPECT_DOUBLE_EQ(value("1.5e2 + .5", 0, 0), 150.5);
}

TEST(ExpressionParser, FormulasWithComparisonsAndConnectives) {
  EXPECT_TRUE(holds("(x - 3)^2 + y^2 <= 4 && (x > 1 || y < -1)", 3, 0));
  EXPECT_FALSE(holds("(x - 3)^2 + y^2 <= 4 && (x > 1 || y < -1)", 0, 0));
  EXPECT_TRUE(holds("!(x > 1)", 0, 0));
  EXPECT_TRUE(holds("x != 1 && y == 2", 0, 2));
  EXPECT_TRUE(holds("true || x > 100", 0, 0));
  EXPECT_FALSE(holds("false", 0, 0));
  EXPECT_TRUE(holds("((x) + 1) >= 1", 0, 0));  // parentheses around a term, not a formula
  EXPECT_TRUE(holds("(x < 1) && ((y + 1) * 2 > 0)", 0, 0));
  EXPECT_TRUE(holds("x >= 0 && y >= 0 || x < -5", -6, -6));  // && binds tighter than ||
}

TEST(ExpressionParser, ErrorsSayWhatAndWhere) {
  EXPECT_EQ(errorOf("x <= z"), "Serve.pml#1402:1:6: unknown variable 'z'");
  EXPECT_EQ(errorOf("x + 1"), "Serve.pml#1402:1:6: expected a comparison (<, <=, >, >=, ==, !=)");
  EXPECT_EQ(errorOf("x <= 1 &&\n  y >"),
            "Serve.pml#1402:2:6: unexpected end, expected a number, a variable or '('");
  EXPECT_EQ(errorOf("sin(x, y) > 0"), "Serve.pml#1402:1:1: sin takes 1 argument, got 2");
  EXPECT_EQ(errorOf("foo(x) > 0"), "Serve.pml#1402:1:1: unknown function 'foo'");
  EXPECT_EQ(errorOf("x > 0 )"), "Serve.pml#1402:1:7: unexpected ')'");
  EXPECT_EQ(errorOf("(x > 0"), "Serve.pml#1402:1:7: expected ')'");
}

TEST(ExpressionParser, DeepNestingIsRefusedNotACrash) {
  const std::string deep = std::string(100000, '(') + "x" + std::string(100000, ')') + " > 0";
  EXPECT_NE(errorOf(deep).find("nesting deeper than"), std::string::npos);
  const std::string minus = std::string(100000, '-') + "x > 0";
  EXPECT_NE(errorOf(minus).find("nesting deeper than"), std::string::npos);
}
