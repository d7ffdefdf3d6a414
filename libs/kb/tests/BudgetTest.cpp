#include <gtest/gtest.h>

#include "TestSupport.hpp"

using namespace knowteam;
using namespace knowteam::kb;
using knowteam::kb::test::answerSets;
using knowteam::kb::test::sym;

namespace {

Budget rules(std::uint64_t n) {
  Budget b;
  b.groundRules = n;
  return b;
}

// Every model of `program`, searched for at most `limit`.
SolveResult allModels(const char* program, std::chrono::milliseconds limit) {
  KnowledgeBase kb;
  kb.add("base", {}, program);
  kb.ground("base");
  SolveOptions options;
  options.models = 0;
  options.timeLimit = limit;
  auto result = kb.solve(options);
  // The next solve is not affected by a stopped one.
  SolveOptions one;
  one.models = 1;
  const auto next = kb.solve(one);
  EXPECT_FALSE(next.interrupted);
  EXPECT_EQ(next.models.size(), 1u);
  return result;
}

Lesson lesson(const std::string& text, const Budget& budget) {
  Lesson l;
  l.section = "lesson1";
  l.guard = sym("g");
  l.text = "#external g.\n" + text;
  l.origin = "lesson";
  l.budget = budget;
  return l;
}

}  // namespace

TEST(Budget, AnExtensionQueryOverItsGroundingBudgetIsStoppedAndChangesNothing) {
  KnowledgeBase kb;
  kb.add("base", {}, "cup(c1).");
  kb.ground("base");
  const auto before = answerSets(kb.solve());
  try {
    kb.extend("big(X,Y) :- X=1..1500, Y=1..1500.", {}, Lifetime::untilUnregistered(), {}, "q",
              rules(10'000));
    FAIL() << "2,250,000 atoms are over a budget of 10,000";
  } catch (const BudgetExceeded& e) {
    EXPECT_NE(std::string(e.what()).find("more than 10000"), std::string::npos) << e.what();
  }
  EXPECT_EQ(answerSets(kb.solve()), before);
  EXPECT_TRUE(kb.registeredQueries().empty());
  EXPECT_LT(kb.statistics().atoms, 100u);
  // Within its budget the same kind of query goes through.
  const auto id =
      kb.extend("small(X) :- X=1..10.", {}, Lifetime::untilUnregistered(), {}, "q", rules(10'000));
  kb.solve();
  EXPECT_EQ(kb.extensionAnswer(id).inAll.size(), 10u);
}

TEST(Budget, ALessonOverItsBudgetIsRefusedAndChangesNothing) {
  KnowledgeBase kb;
  kb.add("base", {}, "cup(c1).");
  kb.ground("base");
  const auto before = answerSets(kb.solve());
  EXPECT_THROW(kb.teach(lesson("big(X,Y) :- X=1..1500, Y=1..1500, g.", rules(10'000))),
               BudgetExceeded);
  EXPECT_EQ(answerSets(kb.solve()), before);
  EXPECT_TRUE(kb.lessons().empty());
}

TEST(Budget, ALessonThatGroundsEverythingAnewCountsOnlyWhatItAdds) {
  KnowledgeBase kb;
  kb.add("base", {}, "item(1..5000). big(X) :- item(X), not small(X).");
  kb.ground("base");
  // small/1 is read by the base's rule: the whole program is grounded anew, 10,000 rules and
  // atoms more than the lesson's own, and still within the lesson's budget of 100.
  const auto outcome = kb.teach(lesson("small(1) :- g.", rules(100)));
  EXPECT_TRUE(outcome.accepted) << outcome.reason;
  EXPECT_EQ(kb.statistics().oneStepGroundings, 1u);
}

TEST(Budget, ASolveOverItsTimeLimitIsInterruptedWithTheModelsFoundSoFar) {
  const auto result = allModels("{ bit(1..40) }.", std::chrono::milliseconds(30));
  EXPECT_TRUE(result.interrupted);
  EXPECT_TRUE(result.satisfiable);
  EXPECT_FALSE(result.exhausted);
  EXPECT_FALSE(result.models.empty());
}

TEST(Budget, ASolveWithinItsTimeLimitIsComplete) {
  const auto result = allModels("{ bit(1..3) }.", std::chrono::milliseconds(5000));
  EXPECT_FALSE(result.interrupted);
  EXPECT_TRUE(result.exhausted);
  EXPECT_EQ(result.models.size(), 8u);
}
