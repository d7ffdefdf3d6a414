#include <gtest/gtest.h>

#include <set>
#include <sstream>

#include "knowteam/core/Error.hpp"
#include "knowteam/kb/ExtensionRewriter.hpp"

using namespace knowteam;
using namespace knowteam::kb;

namespace {

// Thesis Listing 7.8 (the task assignment example) plus the query rule of Listing 7.6.
constexpr const char* kListing78 = R"(
task(t1).
type(t1, search).
task(t2).
type(t2, transport).
task(t3).
can(X, move) :- can(X, transport).
-can(X, transport) :- -can(X, move).
robot(sr1).
can(sr1, move).
robot(sr2).
can(sr2, transport).
robot(sr3).
-can(sr3, move).
{ assign(X,R) : robot(R) } = 1 :- task(X).
{ assign(X,R) : task(X) } = 1 :- robot(R).
:- assign(X,R), type(X, transport), -can(R, transport).
:- assign(X,R), type(X, search), -can(R, move).
filteredTask(X) :- task(X), type(X, search).
)";

std::set<std::string> lines(const std::string& text) {
  std::set<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    out.insert(line);
  }
  return out;
}

}  // namespace

// Listing 7.9, in clingo's own printing (the thesis's typos fixed: `-query1(can(..))` is
// `query1(-can(..))`, parentheses balanced).
TEST(ExtensionRewriter, Listing79) {
  const auto rewritten = rewriteExtensionQuery(kListing78, 1);
  EXPECT_EQ(rewritten.section, "query1");
  EXPECT_EQ(rewritten.guard.to_string(), "extQuery1");
  const std::set<std::string> expected{
      "#program query1.",
      "#external extQuery1. [false]",
      // query rule
      "query1(filteredTask(X)) :- query1(task(X)); query1(type(X,search)); extQuery1.",
      // encapsulated facts
      "query1(task(t1)) :- extQuery1.",
      "query1(type(t1,search)) :- extQuery1.",
      "query1(task(t2)) :- extQuery1.",
      "query1(type(t2,transport)) :- extQuery1.",
      "query1(task(t3)) :- extQuery1.",
      "query1(robot(sr1)) :- extQuery1.",
      "query1(can(sr1,move)) :- extQuery1.",
      "query1(robot(sr2)) :- extQuery1.",
      "query1(can(sr2,transport)) :- extQuery1.",
      "query1(robot(sr3)) :- extQuery1.",
      "query1(-can(sr3,move)) :- extQuery1.",
      // encapsulated rules
      "query1(can(X,move)) :- query1(can(X,transport)); extQuery1.",
      "query1(-can(X,transport)) :- query1(-can(X,move)); extQuery1.",
      "1 = { query1(assign(X,R)) : query1(robot(R)) } :- query1(task(X)); extQuery1.",
      "1 = { query1(assign(X,R)) : query1(task(X)) } :- query1(robot(R)); extQuery1.",
      "#false :- query1(assign(X,R)); query1(type(X,transport)); query1(-can(R,transport)); "
      "extQuery1.",
      "#false :- query1(assign(X,R)); query1(type(X,search)); query1(-can(R,move)); extQuery1.",
      // knowledge base capturing rules, one per head signature
      "query1(-can(X1,X2)) :- -can(X1,X2); extQuery1.",
      "query1(assign(X1,X2)) :- assign(X1,X2); extQuery1.",
      "query1(can(X1,X2)) :- can(X1,X2); extQuery1.",
      "query1(filteredTask(X1)) :- filteredTask(X1); extQuery1.",
      "query1(robot(X1)) :- robot(X1); extQuery1.",
      "query1(task(X1)) :- task(X1); extQuery1.",
      "query1(type(X1,X2)) :- type(X1,X2); extQuery1.",
  };
  EXPECT_EQ(lines(rewritten.text()), expected) << rewritten.text();
  EXPECT_EQ(rewritten.heads.size(), 7u);  // linear blow-up: one capturing rule per signature
}

TEST(ExtensionRewriter, OnlyHeadSignaturesAreEncapsulated) {
  const auto r = rewriteExtensionQuery("filteredTask(X) :- task(X), type(X, search).", 2);
  EXPECT_EQ(lines(r.text()),
            (std::set<std::string>{"#program query2.", "#external extQuery2. [false]",
                                   "query2(filteredTask(X)) :- task(X); type(X,search); extQuery2.",
                                   "query2(filteredTask(X1)) :- filteredTask(X1); extQuery2."}));
}

TEST(ExtensionRewriter, ConditionalLiteralsAggregatesAndOptimisation) {
  const auto r = rewriteExtensionQuery(
      "is(X,dark) :- room(X), not contains(X,Y) : window(Y).\n"
      "darkApartment :- 1 < #count { X : is(X,dark), room(X) }.\n"
      "#minimize { 1@2,X : is(X,dark) }.\n"
      ":~ darkApartment. [3@1]\n"
      "a ; b :- not not darkApartment.\n"
      "contains(r9,w9).\n",
      3);
  const auto text = lines(r.text());
  EXPECT_TRUE(text.contains(
      "query3(is(X,dark)) :- room(X); not query3(contains(X,Y)) : window(Y); extQuery3."))
      << r.text();
  EXPECT_TRUE(text.contains(
      "query3(darkApartment) :- 1 < #count { X : query3(is(X,dark)), room(X) }; extQuery3."))
      << r.text();
  EXPECT_TRUE(text.contains(":~ query3(is(X,dark)); extQuery3. [1@2,X]")) << r.text();
  EXPECT_TRUE(text.contains(":~ query3(darkApartment); extQuery3. [3@1]")) << r.text();
  // clingo prints a disjunction's elements with their (empty) conditions
  EXPECT_TRUE(
      text.contains("query3(b) : ; query3(a) :  :- not not query3(darkApartment); extQuery3."))
      << r.text();
  EXPECT_TRUE(text.contains("query3(darkApartment) :- darkApartment; extQuery3.")) << r.text();
  EXPECT_TRUE(text.contains("query3(a) :- a; extQuery3.")) << r.text();
}

TEST(ExtensionRewriter, PoolsAndShowStatements) {
  const auto r = rewriteExtensionQuery("room(r1;r2).\n#show room/1.\n", 4);
  EXPECT_EQ(lines(r.text()),
            (std::set<std::string>{"#program query4.", "#external extQuery4. [false]",
                                   "(query4(room(r1));query4(room(r2))) :- extQuery4.",
                                   "query4(room(X1)) :- room(X1); extQuery4."}));
}

TEST(ExtensionRewriter, UnwrapsItsOwnAtomsOnly) {
  const auto r = rewriteExtensionQuery("p.", 5);
  EXPECT_EQ(r.unwrap(Clingo::parse_term("query5(-p(1))"))->to_string(), "-p(1)");
  EXPECT_FALSE(r.unwrap(Clingo::parse_term("query6(p)")).has_value());
  EXPECT_FALSE(r.unwrap(Clingo::parse_term("p")).has_value());
}

TEST(ExtensionRewriter, SyntaxErrorsCarryLineAndColumn) {
  try {
    rewriteExtensionQuery("p.\nq(X :- p.\n", 1, "ask.lp");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "ask.lp");
    EXPECT_EQ(e.where().line, 2u);
    EXPECT_EQ(e.where().column, 5u);
    EXPECT_NE(std::string(e.what()).find("syntax error"), std::string::npos) << e.what();
  }
}

TEST(ExtensionRewriter, RefusesWhatAQueryCannotHold) {
  for (const char* text :
       {"#external e.", "#program other.", "#const n = 3.", "#heuristic a. [1, true]"}) {
    EXPECT_THROW(rewriteExtensionQuery(text, 1), InputError) << text;
  }
}
