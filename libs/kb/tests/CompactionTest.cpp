#include <gtest/gtest.h>

#include "TestSupport.hpp"

using namespace knowteam;
using namespace knowteam::kb;
using knowteam::kb::test::answerSets;
using knowteam::kb::test::strings;
using knowteam::kb::test::sym;

namespace {
void teach(KnowledgeBase& kb) {
  kb.add("base", {}, "#external on(1..3). lit(X) :- on(X). { pick(X) : lit(X) } 1.");
  kb.ground("base");
  kb.add("later", {"k"}, "lit(k) :- on(k).");  // the same atoms again, in a second step
  kb.assignExternal(sym("on(1)"), Clingo::TruthValue::True);
  kb.assignExternal(sym("on(2)"), Clingo::TruthValue::Free);
  kb.releaseExternal(sym("on(3)"));
}
}  // namespace

TEST(Compaction, ModelsQueriesAndExternalsAreTheSameAfterwards) {
  KnowledgeBaseOptions options;
  options.compactionThreshold = 0;  // only on demand
  KnowledgeBase kb(options);
  teach(kb);
  const auto kept = kb.extend("chosen(X) :- pick(X).", FilterQuery::parse("chosen(wildcard)"));
  const auto off = kb.extend("dark :- not lit(1).");
  kb.setQueryActive(off, false);
  for (int i = 0; i < 20; ++i) {
    kb.unregister(kb.extend("tmp(" + std::to_string(i) + ") :- lit(1)."));
  }
  EXPECT_EQ(kb.statistics().releasedSections, 20u);
  const auto before = answerSets(kb.solve());
  const auto chosenBefore = kb.extensionAnswer(kept).perModel;
  const auto atomsBefore = kb.statistics().atoms;

  kb.compact();
  const auto stats = kb.statistics();
  EXPECT_EQ(stats.releasedSections, 0u);
  EXPECT_EQ(stats.compactions, 1u);
  EXPECT_LT(stats.atoms, atomsBefore);  // the released sections' atoms are gone
  EXPECT_EQ(answerSets(kb.solve()), before);
  auto chosenAfter = kb.extensionAnswer(kept).perModel;
  auto sortedSets = [](std::vector<std::vector<Clingo::Symbol>> sets) {
    std::vector<std::vector<std::string>> out;
    for (const auto& s : sets) {
      out.push_back(strings(s));
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  EXPECT_EQ(sortedSets(chosenAfter), sortedSets(chosenBefore));
  EXPECT_TRUE(kb.extensionAnswer(off).inSome.empty());
  // The externals still hold their values and can be changed as before.
  kb.assignExternal(sym("on(2)"), Clingo::TruthValue::True);
  EXPECT_EQ(strings(kb.filter(FilterQuery::parse("lit(wildcard)")).inAll).size(), 1u);
  kb.solve();
  EXPECT_EQ(strings(kb.filter(FilterQuery::parse("lit(wildcard)")).inAll),
            (std::vector<std::string>{"lit(1)", "lit(2)"}));
  kb.setQueryActive(off, true);
  kb.solve();
  EXPECT_EQ(kb.extensionAnswer(off).inSome.size(), 0u);  // lit(1) holds, so no dark
}

TEST(Compaction, SectionNumbersAreReusedButQueryIdsAreNot) {
  KnowledgeBaseOptions options;
  options.compactionThreshold = 0;
  KnowledgeBase kb(options);
  kb.add("base", {}, "p.");
  kb.ground("base");
  const auto first = kb.extend("q :- p.");
  const auto second = kb.extend("r :- p.");
  EXPECT_NE(kb.extensionProgram(second).find("#program query2."), std::string::npos);
  kb.unregister(first);
  const auto third = kb.extend("s :- p.");
  // query1's section still exists in clingo until a rebuild, so the third query takes query3.
  EXPECT_NE(kb.extensionProgram(third).find("#program query3."), std::string::npos);
  kb.compact();
  const auto fourth = kb.extend("t :- p.");
  EXPECT_EQ(fourth, 4u);
  EXPECT_NE(kb.extensionProgram(fourth).find("#program query1."), std::string::npos);
  kb.solve();
  EXPECT_EQ(strings(kb.extensionAnswer(fourth).inAll), (std::vector<std::string>{"t"}));
  EXPECT_EQ(strings(kb.extensionAnswer(second).inAll), (std::vector<std::string>{"r"}));
  EXPECT_EQ(strings(kb.extensionAnswer(third).inAll), (std::vector<std::string>{"s"}));
}

TEST(Compaction, HappensAutomaticallyAtTheThreshold) {
  KnowledgeBaseOptions options;
  options.compactionThreshold = 10;
  KnowledgeBase kb(options);
  teach(kb);
  const auto before = answerSets(kb.solve());
  for (int i = 0; i < 25; ++i) {
    kb.unregister(kb.extend("tmp :- lit(1)."));
  }
  const auto stats = kb.statistics();
  EXPECT_EQ(stats.compactions, 2u);
  EXPECT_EQ(stats.releasedSections, 5u);
  EXPECT_EQ(answerSets(kb.solve()), before);
}
