#include <gtest/gtest.h>

#include <algorithm>

#include "knowteam/core/Error.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"

using namespace knowteam;
using namespace knowteam::kb;

namespace {
std::vector<std::string> atoms(const Model& m) {
  std::vector<std::string> out;
  for (auto s : m.symbols) {
    out.push_back(s.to_string());
  }
  std::sort(out.begin(), out.end());
  return out;
}
}  // namespace

TEST(KnowledgeBase, EnumeratesAllAnswerSets) {
  KnowledgeBase kb;
  kb.add("base", {}, "a :- not b. b :- not a. c :- a.");
  kb.ground("base");
  const auto result = kb.solve();
  EXPECT_TRUE(result.satisfiable);
  EXPECT_TRUE(result.exhausted);
  ASSERT_EQ(result.models.size(), 2u);
  std::vector<std::vector<std::string>> sets{atoms(result.models[0]), atoms(result.models[1])};
  std::sort(sets.begin(), sets.end());
  EXPECT_EQ(sets[0], (std::vector<std::string>{"a", "c"}));
  EXPECT_EQ(sets[1], (std::vector<std::string>{"b"}));
}

TEST(KnowledgeBase, StopsAtTheModelLimit) {
  KnowledgeBase kb;
  kb.add("base", {}, "{ p(1..5) }.");
  kb.ground("base");
  EXPECT_EQ(kb.solve(3).models.size(), 3u);
}

TEST(KnowledgeBase, SectionsWithParametersAreGroundedWithArguments) {
  KnowledgeBase kb;
  kb.add("step", {"t"}, "at(t).");
  kb.ground("step", {Clingo::Number(4)});
  const auto result = kb.solve();
  ASSERT_EQ(result.models.size(), 1u);
  EXPECT_EQ(atoms(result.models[0]), (std::vector<std::string>{"at(4)"}));
}

TEST(KnowledgeBase, SyntaxErrorSaysWhereAndChangesNothing) {
  KnowledgeBase kb;
  kb.add("base", {}, "a.");
  try {
    kb.add("base", {}, "b(X :- a.", "teach.lp");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("teach.lp"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("syntax error"), std::string::npos) << e.what();
  }
  kb.ground("base");
  const auto result = kb.solve();
  ASSERT_EQ(result.models.size(), 1u);
  EXPECT_EQ(atoms(result.models[0]), (std::vector<std::string>{"a"}));
}

TEST(KnowledgeBase, ReportsOptimisationCosts) {
  KnowledgeBase kb({"--opt-mode=optN"});
  kb.add("base", {}, "1 { p(1..3) } 1. #minimize { X : p(X) }.");
  kb.ground("base");
  const auto result = kb.solve();
  ASSERT_FALSE(result.models.empty());
  const auto& best = result.models.back();
  EXPECT_TRUE(best.optimal);
  EXPECT_EQ(best.costs, (std::vector<std::int64_t>{1}));
  EXPECT_EQ(atoms(best), (std::vector<std::string>{"p(1)"}));
}
