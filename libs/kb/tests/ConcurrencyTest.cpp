#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "TestSupport.hpp"

using namespace knowteam;
using namespace knowteam::kb;
using knowteam::kb::test::answerSets;
using knowteam::kb::test::strings;
using knowteam::kb::test::sym;

// Eight threads at once add, ground, flip externals, solve, filter and run extension queries on
// one knowledge base; every answer they see must be one the program allows.
TEST(KnowledgeBaseConcurrency, EightThreadsQueryOneKnowledgeBase) {
  KnowledgeBase kb;
  kb.add("base", {}, "#external on(1..8). p(X) :- on(X).");
  kb.ground("base");
  constexpr int kThreads = 8;
  constexpr int kRounds = 40;
  std::atomic<int> failures{0};
  std::vector<std::thread> threads;
  for (int t = 1; t <= kThreads; ++t) {
    threads.emplace_back([&, t] {
      const auto mine = Clingo::Function("on", {Clingo::Number(t)});
      for (int round = 0; round < kRounds; ++round) {
        kb.assignExternal(mine, Clingo::TruthValue::True);
        kb.add("mine" + std::to_string(t), {"r"}, "seen(" + std::to_string(t) + ",r).");
        kb.ground("mine" + std::to_string(t), {Clingo::Number(round)});
        const auto result = kb.solve();
        if (result.models.size() != 1) {
          ++failures;
        }
        const auto id = kb.extend("mark(X) :- p(X).", FilterQuery::parse("mark(wildcard)"));
        kb.solve();
        const auto marked = kb.extensionAnswer(id);
        // Every mark(X) the query derives comes from a p(X) of the same solve.
        if (marked.perModel.size() != 1) {
          ++failures;
        }
        kb.unregister(id);
        const auto seen =
            kb.filter(FilterQuery::parse("seen(" + std::to_string(t) + ", wildcard)"));
        if (seen.perModel.size() != 1) {
          ++failures;
        }
      }
    });
  }
  for (auto& thread : threads) {
    thread.join();
  }
  EXPECT_EQ(failures.load(), 0);
  const auto result = kb.solve();
  ASSERT_EQ(result.models.size(), 1u);
  EXPECT_EQ(kb.filter(FilterQuery::parse("seen(wildcard, wildcard)")).inAll.size(),
            static_cast<std::size_t>(kThreads * kRounds));
  EXPECT_EQ(kb.filter(FilterQuery::parse("p(wildcard)")).inAll.size(),
            static_cast<std::size_t>(kThreads));
  EXPECT_TRUE(kb.registeredQueries().empty());
}

// A subscriber may call the knowledge base from its callback (it runs on the worker thread).
TEST(KnowledgeBaseConcurrency, CallbacksMayCallTheKnowledgeBase) {
  KnowledgeBase kb;
  kb.add("base", {}, "#external alarm. siren :- alarm.");
  kb.ground("base");
  std::vector<std::string> seen;
  kb.registerFilter(FilterQuery::parse("siren"), Lifetime{}, [&](const QueryUpdate& u) {
    seen.push_back(std::to_string(u.added.size()) + "/" +
                   std::to_string(kb.statistics().solveCalls));
  });
  kb.solve();
  kb.assignExternal(sym("alarm"), Clingo::TruthValue::True);
  kb.solve();
  EXPECT_EQ(seen, (std::vector<std::string>{"1/2"}));
}
