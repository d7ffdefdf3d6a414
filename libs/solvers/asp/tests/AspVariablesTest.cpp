#include <gtest/gtest.h>

#include "AspVariables.hpp"
#include "knowteam/solvers/asp/AspText.hpp"

using namespace knowteam::solvers::asp;

TEST(AspVariables, RecognisesClingoVariables) {
  EXPECT_TRUE(isAspVariable("XHeavy"));
  EXPECT_TRUE(isAspVariable("_Y'"));
  EXPECT_FALSE(isAspVariable("_"));
  EXPECT_FALSE(isAspVariable("xHeavy"));
  EXPECT_FALSE(isAspVariable("X-1"));
  EXPECT_FALSE(isAspVariable(""));
}

TEST(AspVariables, RenamesOnlyVariableTokens) {
  const auto out = renameVariables(
      R"(label(X, "X is Xy"), Xy != x, #count { Z : p(Z, _) } > 1 % X here
)",
      [](std::string_view v) { return "<" + std::string(v) + ">"; });
  EXPECT_EQ(out, R"(label(<X>, "X is Xy"), <Xy> != x, #count { <Z> : p(<Z>, _) } > 1  
)");
}

TEST(AspVariables, ListsVariablesOnceInOrder) {
  EXPECT_EQ(variablesOf("weight(X,W), W > 2, p(X), q(Y1)"),
            (std::vector<std::string>{"X", "W", "Y1"}));
}

TEST(AspVariables, SplitsOutsideNesting) {
  EXPECT_EQ(splitOutside(R"(W,X : p(X;Y) ; 1 : q("a;b"))", ';'),
            (std::vector<std::string>{"W,X : p(X;Y) ", R"( 1 : q("a;b"))"}));
}

TEST(AspText, SeparatesBodyAndOptimisation) {
  const auto text =
      AspText::parse("object(X),\n  hasHandle(X).\n#minimize { W,X : weight(X,W) }.\n");
  EXPECT_EQ(text.body, "object(X),\nhasHandle(X)");
  EXPECT_EQ(text.optimisation, (std::vector<std::string>{"#minimize { W,X : weight(X,W) }."}));
}
