#include <gtest/gtest.h>

#include <algorithm>

#include "TestSupport.hpp"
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

// ---- errors leave the knowledge base exactly as it was --------------------------------------

namespace {

using knowteam::kb::test::answerSets;
using knowteam::kb::test::sym;

// A knowledge base with sections, externals and an extension query, to compare before/after.
void populate(KnowledgeBase& kb) {
  kb.add("base", {}, "{ a; b }. c :- a.");
  kb.add("robot", {"n"}, "#external -mobile(n). robot(n). mobile(n) :- robot(n), not -mobile(n).");
  kb.ground("base");
  kb.ground("robot", {sym("leonardo")});
  kb.ground("robot", {sym("raphael")});
  kb.assignExternal(sym("-mobile(raphael)"), Clingo::TruthValue::True);
  kb.extend("fine(X) :- mobile(X).", FilterQuery::parse("fine(wildcard)"));
}

void expectUnchanged(KnowledgeBase& kb, const std::vector<std::string>& before) {
  EXPECT_EQ(answerSets(kb.solve()), before);
  // ... and still usable: more knowledge can be added and grounded.
  kb.add("more", {}, "d.");
  kb.ground("more");
  EXPECT_EQ(kb.solve().models.size(), before.size());
}

}  // namespace

TEST(KnowledgeBaseErrors, UnsafeVariableIsRefusedWithLineAndColumn) {
  KnowledgeBase kb;
  populate(kb);
  const auto before = answerSets(kb.solve());
  try {
    kb.add("base", {}, "ok.\np(X) :- not q(X).", "teach.lp");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "teach.lp");
    EXPECT_EQ(e.where().line, 2u);
    EXPECT_EQ(e.where().column, 1u);
    EXPECT_NE(std::string(e.what()).find("unsafe variables"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'X' is unsafe"), std::string::npos) << e.what();
  }
  expectUnchanged(kb, before);
}

TEST(KnowledgeBaseErrors, SyntaxErrorIsRefused) {
  KnowledgeBase kb;
  populate(kb);
  const auto before = answerSets(kb.solve());
  try {
    kb.add("robot", {"n"}, "robot(n) :- ,.", "teach.lp");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 1u);
    EXPECT_EQ(e.where().column, 13u);
    EXPECT_NE(std::string(e.what()).find("syntax error"), std::string::npos) << e.what();
  }
  expectUnchanged(kb, before);
}

TEST(KnowledgeBaseErrors, ADefinitionInALaterStepIsGroundedWithTheEarlierOneInOneStep) {
  // clingo alone refuses to define an atom again in a later step (the module property); the
  // knowledge base grounds the live program in one step instead, where two rules for `a` are fine.
  KnowledgeBase kb;
  populate(kb);
  const auto before = kb.statistics().groundCalls;
  kb.add("later", {}, "% a second definition of a\nx.\na :- x.", "later.lp");
  kb.ground("later");
  EXPECT_EQ(kb.statistics().groundCalls, before + 1);
  const auto models = answerSets(kb.solve());
  ASSERT_FALSE(models.empty());
  for (const auto& m : models) {
    EXPECT_NE(m.find("x"), std::string::npos) << m;
  }
}

TEST(KnowledgeBaseErrors, UnknownSectionsAndExternalsAreStateErrors) {
  KnowledgeBase kb;
  populate(kb);
  const auto before = answerSets(kb.solve());
  EXPECT_THROW(kb.ground("nowhere"), StateError);
  EXPECT_THROW(kb.ground("robot", {}), StateError);  // robot takes one parameter
  EXPECT_THROW(kb.assignExternal(sym("robot(leonardo)"), Clingo::TruthValue::True), StateError);
  EXPECT_THROW(kb.assignExternal(sym("-mobile(donatello)"), Clingo::TruthValue::True), StateError);
  EXPECT_THROW(kb.assignExternal(sym("extQuery1"), Clingo::TruthValue::False), StateError);
  EXPECT_THROW(kb.releaseExternal(sym("c")), StateError);
  EXPECT_THROW(kb.add("query7", {}, "x."), InputError);  // reserved for extension queries
  EXPECT_THROW(kb.add("Base", {}, "x."), InputError);
  EXPECT_THROW(kb.unregister(99), StateError);
  EXPECT_THROW(kb.configure("solve.no_such_key", "1"), InputError);
  EXPECT_THROW(kb.configure("solve.models", "many"), InputError);
  EXPECT_THROW(kb.extend("#external e."), InputError);
  EXPECT_THROW(kb.extend("p(X) :- not q(X)."), InputError);
  expectUnchanged(kb, before);
}

// ---- configuration, statistics, several knowledge bases --------------------------------------

TEST(KnowledgeBase, ConfigurationPresetsAndEntries) {
  KnowledgeBase kb({"--configuration=handy"});
  kb.configure("configuration", "trendy");
  kb.configure("solve.parallel_mode", "2");
  kb.add("base", {}, "{ p(1..4) } = 2.");
  kb.ground("base");
  EXPECT_EQ(kb.solve().models.size(), 6u);
  EXPECT_THROW(KnowledgeBase({"--no-such-option"}), InputError);
}

TEST(KnowledgeBase, StatisticsCountWhatIsThere) {
  KnowledgeBase kb;
  populate(kb);
  kb.registerFilter(FilterQuery::parse("c"));
  kb.solve();
  const auto s = kb.statistics();
  EXPECT_EQ(s.groundCalls, 3u);
  EXPECT_EQ(s.solveCalls, 1u);
  EXPECT_GT(s.atoms, 5u);
  EXPECT_GT(s.rules, 0u);
  EXPECT_EQ(s.externals, 3u);  // two -mobile externals and the query guard
  EXPECT_EQ(s.sections, 3u);   // base, robot/1, query1
  EXPECT_EQ(s.extensionQueries, 1u);
  EXPECT_EQ(s.filterQueries, 1u);
  EXPECT_GT(s.groundSeconds, 0.0);
  EXPECT_NE(s.toString().find("externals 3\n"), std::string::npos);
}

TEST(KnowledgeBase, SeveralKnowledgeBasesLiveInOneProcess) {
  KnowledgeBase leonardo;
  KnowledgeBase raphael;
  leonardo.add("base", {}, "name(leonardo).");
  raphael.add("base", {}, "name(raphael).");
  leonardo.ground("base");
  raphael.ground("base");
  EXPECT_EQ(answerSets(leonardo.solve()), std::vector<std::string>{"name(leonardo)"});
  EXPECT_EQ(answerSets(raphael.solve()), std::vector<std::string>{"name(raphael)"});
}

TEST(KnowledgeBase, SolvesUnderAssumptions) {
  KnowledgeBase kb;
  kb.add("base", {}, "{ a; b }.");
  kb.ground("base");
  SolveOptions options;
  options.assumptions = {{sym("a"), true}, {sym("b"), false}};
  EXPECT_EQ(answerSets(kb.solve(options)), std::vector<std::string>{"a"});
}
