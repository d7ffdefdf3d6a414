#include <gtest/gtest.h>

#include "TestSupport.hpp"
#include "knowteam/core/Error.hpp"

using namespace knowteam;
using namespace knowteam::kb;
using knowteam::kb::test::strings;
using knowteam::kb::test::sym;

namespace {
struct Recorder {
  std::vector<QueryUpdate> updates;
  QueryCallback callback() {
    return [this](const QueryUpdate& u) { updates.push_back(u); };
  }
};
}  // namespace

TEST(QueryRegistry, SubscribersHearOfNewAndVanishedMatches) {
  KnowledgeBase kb;
  // (clingo 5.4.1 cannot pool an external's arguments: "Term::simplify must be called after
  // Term::unpool", so the externals get a condition instead)
  kb.add("base", {}, "thing(cup;plate;fork). #external seen(X) : thing(X). object(X) :- seen(X).");
  kb.ground("base");
  Recorder recorder;
  const auto id =
      kb.registerFilter(FilterQuery::parse("object(wildcard)"), Lifetime{}, recorder.callback());
  kb.solve();
  EXPECT_TRUE(recorder.updates.empty());  // nothing matches: nothing to tell
  kb.assignExternal(sym("seen(cup)"), Clingo::TruthValue::True);
  kb.assignExternal(sym("seen(plate)"), Clingo::TruthValue::True);
  kb.solve();
  ASSERT_EQ(recorder.updates.size(), 1u);
  EXPECT_EQ(recorder.updates[0].id, id);
  EXPECT_EQ(strings(recorder.updates[0].added),
            (std::vector<std::string>{"object(cup)", "object(plate)"}));
  kb.solve();
  EXPECT_EQ(recorder.updates.size(), 1u);  // no change, no notification
  kb.assignExternal(sym("seen(cup)"), Clingo::TruthValue::False);
  kb.assignExternal(sym("seen(fork)"), Clingo::TruthValue::True);
  kb.solve();
  ASSERT_EQ(recorder.updates.size(), 2u);
  EXPECT_EQ(strings(recorder.updates[1].added), (std::vector<std::string>{"object(fork)"}));
  EXPECT_EQ(strings(recorder.updates[1].removed), (std::vector<std::string>{"object(cup)"}));
  EXPECT_EQ(strings(recorder.updates[1].current),
            (std::vector<std::string>{"object(fork)", "object(plate)"}));
  EXPECT_EQ(recorder.updates[1].solveNumber, 4u);
  kb.unregister(id);
  kb.assignExternal(sym("seen(cup)"), Clingo::TruthValue::True);
  kb.solve();
  EXPECT_EQ(recorder.updates.size(), 2u);
}

TEST(QueryRegistry, LifetimeCountsSolves) {
  KnowledgeBase kb;
  kb.add("base", {}, "#external tick. t :- tick.");
  kb.ground("base");
  Recorder recorder;
  const auto id =
      kb.registerFilter(FilterQuery::parse("t"), Lifetime::forSolves(2), recorder.callback());
  kb.solve();
  EXPECT_EQ(kb.registeredQueries(), std::vector<QueryId>{id});
  kb.assignExternal(sym("tick"), Clingo::TruthValue::True);
  kb.solve();
  ASSERT_EQ(recorder.updates.size(), 1u);
  EXPECT_TRUE(recorder.updates[0].expired);
  EXPECT_TRUE(kb.registeredQueries().empty());
  EXPECT_THROW(kb.unregister(id), StateError);
}

TEST(QueryRegistry, ExtensionQueryNotifiesAndItsGuardIsFalseAfterItsLifetime) {
  KnowledgeBase kb;
  kb.add("base", {}, "#external seen(cup). cup :- seen(cup).");
  kb.ground("base");
  Recorder recorder;
  kb.extend("fetch :- cup.", {}, Lifetime::forSolves(3), recorder.callback());
  kb.solve();
  kb.assignExternal(sym("seen(cup)"), Clingo::TruthValue::True);
  kb.solve();
  ASSERT_EQ(recorder.updates.size(), 1u);
  // Only the query's own heads are its results; `cup` comes from the base and is not one.
  EXPECT_EQ(strings(recorder.updates[0].added), (std::vector<std::string>{"fetch"}));
  kb.solve();
  ASSERT_EQ(recorder.updates.size(), 2u);
  EXPECT_TRUE(recorder.updates[1].expired);
  EXPECT_TRUE(kb.registeredQueries().empty());
  kb.solve();
  EXPECT_EQ(kb.statistics().releasedSections, 1u);
}

TEST(QueryRegistry, LateSubscribersLearnTheCurrentMatches) {
  KnowledgeBase kb;
  kb.add("base", {}, "p(1).");
  kb.ground("base");
  const auto id = kb.registerFilter(FilterQuery::parse("p(wildcard)"));
  kb.solve();
  Recorder recorder;
  kb.subscribe(id, recorder.callback());
  kb.solve();
  ASSERT_EQ(recorder.updates.size(), 1u);
  EXPECT_EQ(strings(recorder.updates[0].added), (std::vector<std::string>{"p(1)"}));
  EXPECT_THROW(kb.subscribe(99, recorder.callback()), StateError);
  EXPECT_THROW(kb.registerFilter(FilterQuery{}), InputError);
}
