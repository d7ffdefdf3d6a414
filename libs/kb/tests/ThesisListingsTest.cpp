// Every listing of thesis §4.3.1–4.3.3, §7.1–7.3 and Listing 8.2, with its documented result.
#include <gtest/gtest.h>

#include "TestSupport.hpp"
#include "knowteam/core/Error.hpp"

using namespace knowteam;
using namespace knowteam::kb;
using knowteam::kb::test::answerSets;
using knowteam::kb::test::strings;
using knowteam::kb::test::sym;

namespace {

using Sets = std::vector<std::string>;

Sets solveBase(const char* program) {
  KnowledgeBase kb;
  kb.add("base", {}, program);
  kb.ground("base");
  return answerSets(kb.solve());
}

constexpr const char* kListing71 = R"(#program tasks.
task(t1).
type(t1, search).
task(t2).
type(t2, transport).
task(t3).
can(X, move) :- can(X, transport).
-can(X, transport) :- -can(X, move).

#program robots.
robot(sr1).
can(sr1, move).
robot(sr2).
can(sr2, transport).
robot(sr3).
-can(sr3, move).

#program query.
{ assign(X,R) : robot(R) } = 1 :- task(X).
{ assign(X,R) : task(X) } = 1 :- robot(R).
:- assign(X,R), type(X, transport), -can(R, transport).
:- assign(X,R), type(X, search), -can(R, move).
)";

void loadListing71(KnowledgeBase& kb) {
  kb.add("base", {}, kListing71, "listing7.1.lp");
  kb.ground({{"tasks", {}}, {"robots", {}}, {"query", {}}});
}

// Listing 7.4, each answer set sorted.
const Sets kListing74{
    "-can(sr3,move) -can(sr3,transport) assign(t1,sr1) assign(t2,sr2) assign(t3,sr3) "
    "can(sr1,move) can(sr2,move) can(sr2,transport) robot(sr1) robot(sr2) robot(sr3) task(t1) "
    "task(t2) task(t3) type(t1,search) type(t2,transport)",
    "-can(sr3,move) -can(sr3,transport) assign(t1,sr2) assign(t2,sr1) assign(t3,sr3) "
    "can(sr1,move) can(sr2,move) can(sr2,transport) robot(sr1) robot(sr2) robot(sr3) task(t1) "
    "task(t2) task(t3) type(t1,search) type(t2,transport)"};

}  // namespace

TEST(ThesisListings, Listing41AtomsRule2IsNotAFactButUnsafe) {
  KnowledgeBase kb;
  try {
    kb.add("base", {},
           "serviceRobot(leonardo).\ncup(X).\ntime(123).\n"
           "holds(color(cup,blue),time(123)).\n",
           "listing4.1.lp");
    FAIL() << "cup(X) is not a fact; clingo refuses it as unsafe";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 2u);
    EXPECT_NE(std::string(e.what()).find("unsafe"), std::string::npos) << e.what();
  }
  EXPECT_EQ(solveBase("serviceRobot(leonardo). time(123). holds(color(cup,blue),time(123))."),
            Sets{"holds(color(cup,blue),time(123)) serviceRobot(leonardo) time(123)"});
}

TEST(ThesisListings, Listing42FactsAreRulesWithATrueBody) {
  EXPECT_EQ(solveBase("serviceRobot(leonardo) :- #true."), Sets{"serviceRobot(leonardo)"});
  EXPECT_EQ(solveBase("serviceRobot(leonardo)."), Sets{"serviceRobot(leonardo)"});
}

TEST(ThesisListings, Listing43NormalRulesDeduceTheKitchen) {
  EXPECT_EQ(solveBase("room(r1). room(r2). oven(aeroFryerDelux). contains(r2,aeroFryerDelux).\n"
                      "kitchen(X) :- room(X), oven(Y), contains(X,Y)."),
            Sets{"contains(r2,aeroFryerDelux) kitchen(r2) oven(aeroFryerDelux) room(r1) room(r2)"});
}

TEST(ThesisListings, Listing44IntegrityConstraint) {
  EXPECT_EQ(solveBase("kitchen(r2). bathroom(r1). :- kitchen(X), bathroom(X)."),
            Sets{"bathroom(r1) kitchen(r2)"});
  EXPECT_TRUE(solveBase("kitchen(r2). bathroom(r2). :- kitchen(X), bathroom(X).").empty());
}

TEST(ThesisListings, Listing45DefaultNegation) {
  EXPECT_EQ(solveBase("room(r1). room(r2). window(w1). contains(r1,w1).\n"
                      "is(X,dark) :- room(X), not contains(X,Y), window(Y)."),
            Sets{"contains(r1,w1) is(r2,dark) room(r1) room(r2) window(w1)"});
}

TEST(ThesisListings, Listing46ClassicalNegationMakesItUnsatisfiable) {
  EXPECT_TRUE(solveBase("room(r1). window(w1). -is(r1,dark).\n"
                        "is(X,dark) :- room(X), not contains(X,Y), window(Y).")
                  .empty());
}

TEST(ThesisListings, Listing47ConditionalLiteralNeedsNoWindowToExist) {
  // r1 has no window at all: the condition holds vacuously, r1 is dark, and -is(r1,dark)
  // contradicts it.
  EXPECT_TRUE(solveBase("room(r1). -is(r1,dark).\n"
                        "is(X,dark) :- room(X), not contains(X,Y): window(Y).")
                  .empty());
  EXPECT_EQ(solveBase("room(r1).\nis(X,dark) :- room(X), not contains(X,Y): window(Y)."),
            Sets{"is(r1,dark) room(r1)"});
}

TEST(ThesisListings, Listing48AggregateDeducesTheDarkApartment) {
  KnowledgeBase kb;
  kb.add("base", {}, R"(room(r1;r2;r3;r4).
window(w1;w2;w3).
contains(r2,w3).
contains(r3,w2).
contains(r3,w1).
is(X,dark) :- room(X), not contains(X,Y): window(Y).
darkApartment :- 1 < #count { X : is(X,dark), room(X) }.)");
  kb.ground("base");
  kb.solve();
  EXPECT_EQ(kb.truthValue(sym("darkApartment")), Truth::True);
  EXPECT_EQ(strings(kb.filter(FilterQuery::parse("is(wildcard, dark)")).inAll),
            (std::vector<std::string>{"is(r1,dark)", "is(r4,dark)"}));
}

TEST(ThesisListings, Listing49OptimisationFindsA1AndA3) {
  KnowledgeBase kb;
  kb.add("base", {}, R"({apartment(a1); apartment(a2); apartment(a3)} = 1.
room(r1;r2;r3;r4;r5;r6;r7).
contains(a1,r1). contains(a1,r2). contains(a2,r3). contains(a2,r4). contains(a2,r5).
contains(a3,r6). contains(a3,r7).
is(r1,dark). is(r3,dark). is(r5,dark). is(r7,dark).
darkness(X,Z) :- #count{ Y : contains(X,Y), is(Y,dark) } = Z;
  apartment(X).
#minimize{ Z@2, X : darkness(X,Z), apartment(X) }.)");
  kb.ground("base");
  const auto result = kb.solve();
  ASSERT_EQ(result.models.size(), 2u);
  for (const auto& m : result.models) {
    EXPECT_TRUE(m.optimal);
    EXPECT_EQ(m.costs, (std::vector<std::int64_t>{1}));
  }
  EXPECT_EQ(strings(kb.filter(FilterQuery::parse("apartment(wildcard)")).inSome),
            (std::vector<std::string>{"apartment(a1)", "apartment(a3)"}));
  SolveOptions one;
  one.models = 1;
  const auto best = kb.solve(one);
  ASSERT_EQ(best.models.size(), 1u);
  EXPECT_TRUE(best.models[0].optimal);
  EXPECT_EQ(best.models[0].costs, (std::vector<std::int64_t>{1}));
  SolveOptions all;
  all.optimalOnly = false;  // also the models clingo found on its way to the optimum
  EXPECT_GE(kb.solve(all).models.size(), 1u);
}

TEST(ThesisListings, Listing410AFactAddedLaterReachesTheEarlierRule) {
  // In the thesis, clingo grounds the rule once, when -mobile(leonardo) is unknown, so adding it
  // later makes the program unsatisfiable. The knowledge base means the live program grounded in
  // one step, whatever the order: the rule sees the later fact and leonardo is not mobile.
  KnowledgeBase kb;
  kb.add("base", {}, "robot(leonardo).\nmobile(X) :- robot(X), not -mobile(X).");
  kb.ground("base");
  EXPECT_EQ(answerSets(kb.solve()), Sets{"mobile(leonardo) robot(leonardo)"});
  kb.add("later", {}, "-mobile(leonardo).");
  kb.ground("later");
  EXPECT_EQ(answerSets(kb.solve()), Sets{"-mobile(leonardo) robot(leonardo)"});
}

TEST(ThesisListings, Listing411SectionsAreGroundedPerInstance) {
  KnowledgeBase kb;
  kb.add("base", {}, R"(#program robot(n).
robot(n).
mobile(n) :- robot(n), not -mobile(n).

#program room(n).
room(n).
is(n,dark) :- room(n), not contains(n,X) : window(X).)");
  kb.ground({{"robot", {sym("leonardo")}}, {"robot", {sym("raphael")}}, {"room", {sym("r1")}}});
  EXPECT_EQ(answerSets(kb.solve()),
            Sets{"is(r1,dark) mobile(leonardo) mobile(raphael) robot(leonardo) robot(raphael) "
                 "room(r1)"});
}

TEST(ThesisListings, Listing412ExternalsKeepTheDefaultRevisable) {
  KnowledgeBase kb;
  kb.add("robot", {"n"},
         "#external -mobile(n).\nrobot(n).\nmobile(n) :- robot(n), not -mobile(n).");
  kb.ground("robot", {sym("leonardo")});
  EXPECT_EQ(answerSets(kb.solve()), Sets{"mobile(leonardo) robot(leonardo)"});
  kb.assignExternal(sym("-mobile(leonardo)"), Clingo::TruthValue::True);
  EXPECT_EQ(answerSets(kb.solve()), Sets{"-mobile(leonardo) robot(leonardo)"});
  kb.assignExternal(sym("-mobile(leonardo)"), Clingo::TruthValue::Free);
  EXPECT_EQ(answerSets(kb.solve()),
            (Sets{"-mobile(leonardo) robot(leonardo)", "mobile(leonardo) robot(leonardo)"}));
  kb.releaseExternal(sym("-mobile(leonardo)"));
  EXPECT_EQ(answerSets(kb.solve()), Sets{"mobile(leonardo) robot(leonardo)"});
}

TEST(ThesisListings, Listing71YieldsExactlyTheAnswerSetsOfListing74) {
  KnowledgeBase kb;
  loadListing71(kb);
  EXPECT_EQ(answerSets(kb.solve()), kListing74);
  // Listing 7.3: the interpretation by a filter query.
  const auto answer = kb.filter(FilterQuery::parse("assign(wildcard, wildcard)"));
  std::vector<std::vector<std::string>> perModel;
  for (const auto& m : answer.perModel) {
    perModel.push_back(strings(m));
  }
  std::sort(perModel.begin(), perModel.end());
  EXPECT_EQ(perModel, (std::vector<std::vector<std::string>>{
                          {"assign(t1,sr1)", "assign(t2,sr2)", "assign(t3,sr3)"},
                          {"assign(t1,sr2)", "assign(t2,sr1)", "assign(t3,sr3)"}}));
  EXPECT_EQ(kb.truthValue(sym("assign(t3,sr3)")), Truth::True);
  EXPECT_EQ(kb.truthValue(sym("assign(t1,sr1)")), Truth::Unknown);
  EXPECT_EQ(kb.truthValue(sym("can(sr3,transport)")), Truth::False);
}

TEST(ThesisListings, Listing75FilterOnAKnowledgeBaseModel) {
  KnowledgeBase kb;
  kb.add("base", {}, "a(1). b(1). c(2). d(3). a(b(3)). a(b(3),b(b(2))). b(1,a(b(3))).");
  kb.ground("base");
  kb.solve();
  EXPECT_EQ(strings(kb.filter(FilterQuery::parse("a(wildcard) b(wildcard) b(1, wildcard)")).inAll),
            (std::vector<std::string>{"a(1)", "a(b(3))", "b(1)", "b(1,a(b(3)))"}));
}

TEST(ThesisListings, Listing76And77ExtensionQueryFiltersSearchTasks) {
  KnowledgeBase kb;
  loadListing71(kb);
  const auto id = kb.extend("filteredTask(X) :- task(X), type(X, search).",
                            FilterQuery::parse("filteredTask(wildcard)"));
  EXPECT_EQ(id, 1u);
  EXPECT_EQ(answerSets(kb.solve()), kListing74);  // the base's answer sets are untouched
  EXPECT_EQ(strings(kb.extensionAnswer(id).inAll), (std::vector<std::string>{"filteredTask(t1)"}));
}

TEST(ThesisListings, Listing78ExtensionQueryAddsTypeT3SearchTemporarily) {
  KnowledgeBase kb;
  loadListing71(kb);
  const auto id = kb.extend("type(t3, search).\nfilteredTask(X) :- task(X), type(X, search).",
                            FilterQuery::parse("filteredTask(wildcard)"));
  EXPECT_EQ(answerSets(kb.solve()), kListing74);
  const auto answer = kb.extensionAnswer(id);
  ASSERT_EQ(answer.perModel.size(), 2u);
  EXPECT_EQ(strings(answer.inAll),
            (std::vector<std::string>{"filteredTask(t1)", "filteredTask(t3)"}));
  // The base itself never learnt that t3 is a search task.
  EXPECT_EQ(kb.truthValue(sym("type(t3,search)")), Truth::Unknown);

  kb.setQueryActive(id, false);
  EXPECT_EQ(answerSets(kb.solve()), kListing74);
  EXPECT_TRUE(kb.extensionAnswer(id).inSome.empty());
  kb.setQueryActive(id, true);
  kb.solve();
  EXPECT_EQ(strings(kb.extensionAnswer(id).inAll),
            (std::vector<std::string>{"filteredTask(t1)", "filteredTask(t3)"}));
  kb.unregister(id);
  EXPECT_EQ(answerSets(kb.solve()), kListing74);
  EXPECT_THROW(kb.extensionAnswer(id), StateError);
}

TEST(ThesisListings, Listing79WholeExampleAsExtensionQuery) {
  KnowledgeBase kb;
  loadListing71(kb);
  std::string query = kListing71;
  for (const char* section : {"#program tasks.", "#program robots.", "#program query."}) {
    query.erase(query.find(section), std::string(section).size());
  }
  query += "filteredTask(X) :- task(X), type(X, search).\n";
  const auto id =
      kb.extend(query, FilterQuery::parse("filteredTask(wildcard) assign(wildcard, sr3)"));
  const auto result = kb.solve();
  EXPECT_TRUE(result.satisfiable);
  const auto answer = kb.extensionAnswer(id);
  ASSERT_FALSE(answer.perModel.empty());
  // Inside the query, sr3 still cannot move (encapsulated -can(sr3,move)), so it does t3 there
  // too; what the base knew is captured as well.
  EXPECT_EQ(strings(answer.inAll),
            (std::vector<std::string>{"assign(t3,sr3)", "filteredTask(t1)"}));
  EXPECT_NE(kb.extensionProgram(id).find("query1(-can(X1,X2)) :- -can(X1,X2); extQuery1."),
            std::string::npos);
}

TEST(ThesisListings, Listing82ThreeKindsOfKnowledge) {
  KnowledgeBase kb;
  kb.add("commonsenseKnowledge", {}, "cs_AtLocation(cup,table,4).");
  kb.add("sensorKnowledge", {}, "#external is(blueCup,cup).\n#external is(kitchenTable,table).");
  kb.add("situationalKnowledge", {"n", "m"}, R"(#external -atLocation(n,m).
atLocation(n,m,W):- not -atLocation(n,m),is(n,cup),is(m,table),
    cs_AtLocation(cup,table,W).)");
  kb.ground({{"commonsenseKnowledge", {}}, {"sensorKnowledge", {}}});
  kb.ground("situationalKnowledge", {sym("blueCup"), sym("kitchenTable")});
  const auto where = FilterQuery::parse("atLocation(blueCup, wildcard, wildcard)");
  kb.solve();
  EXPECT_TRUE(kb.filter(where).inSome.empty());  // no object has been seen yet
  kb.assignExternal(sym("is(blueCup,cup)"), Clingo::TruthValue::True);
  kb.assignExternal(sym("is(kitchenTable,table)"), Clingo::TruthValue::True);
  kb.solve();
  EXPECT_EQ(strings(kb.filter(where).inAll),
            (std::vector<std::string>{"atLocation(blueCup,kitchenTable,4)"}));
  kb.assignExternal(sym("-atLocation(blueCup,kitchenTable)"), Clingo::TruthValue::True);
  kb.solve();
  EXPECT_TRUE(kb.filter(where).inSome.empty());  // the exception holds
}
