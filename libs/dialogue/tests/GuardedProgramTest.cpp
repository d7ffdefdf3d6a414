#include <gtest/gtest.h>

#include "knowteam/core/Error.hpp"
#include "knowteam/dialogue/AccessPolicy.hpp"
#include "knowteam/dialogue/GuardedProgram.hpp"

using namespace knowteam;
using namespace knowteam::dialogue;

TEST(GuardedProgram, EveryRuleAndWeakConstraintGetsTheGuard) {
  const auto g = guardProgram("a. b(X) :- c(X). -d(1). :- e. :~ f. [1@0] { g(1..2) }.",
                              Clingo::Function("informed", {Clingo::String("1-2")}), "t");
  EXPECT_EQ(g.text.rfind("#external informed(\"1-2\").", 0), 0u) << g.text;
  std::size_t guards = 0;
  for (auto pos = g.text.find("informed(\"1-2\")"); pos != std::string::npos;
       pos = g.text.find("informed(\"1-2\")", pos + 1)) {
    ++guards;
  }
  EXPECT_EQ(guards, 7u) << g.text;  // declaration + 6 statements
  std::vector<std::string> heads;
  for (const auto& s : g.heads) {
    heads.push_back(toString(s));
  }
  EXPECT_EQ(heads, (std::vector<std::string>{"a/0", "b/1", "-d/1", "g/1"}));
}

TEST(GuardedProgram, SyntaxErrorsNameTheOrigin) {
  try {
    guardProgram("ok.\nbad( :- x.\nfine.", Clingo::Id("g"), "inform 9 from alice");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("inform 9 from alice:2:"), std::string::npos) << e.what();
  }
}

TEST(GuardedProgram, TheConsoleMayDeclareExternalsAndShow) {
  const auto guard = Clingo::Function("kt_console", {Clingo::Number(0)});
  EXPECT_THROW(guardProgram("#external busy(r1). p :- busy(r1).", guard, "t"), InputError);
  const auto g = guardProgram("#external busy(r1). p :- busy(r1). #show p/0.", guard, "t",
                              GuardOptions{true, true});
  EXPECT_NE(g.text.find("#external busy(r1)."), std::string::npos) << g.text;
  EXPECT_NE(g.text.find("kt_console(0)"), g.text.rfind("kt_console(0)")) << g.text;
  EXPECT_NE(g.text.find("#show p/0."), std::string::npos) << g.text;
  EXPECT_THROW(guardProgram("#program other.", guard, "t", GuardOptions{true, true}), InputError);
}

namespace {

// "kind predicate at origin:line:column" for every mention, in order.
std::vector<std::string> mentionsOf(const std::string& rules) {
  std::vector<std::string> out;
  for (const auto& m : guardProgram(rules, Clingo::Id("informed"), "t").mentions) {
    out.push_back(std::string(toString(m.statement)) + " " + toString(m.predicate) + " at " +
                  m.where.toString());
  }
  return out;
}

}  // namespace

TEST(GuardedProgram, EveryStatementListsThePredicatesItMentionsWithItsKindAndPlace) {
  EXPECT_EQ(mentionsOf("a.\n"
                       "b(X) :- c(X), not -d(X).\n"
                       ":- e.\n"
                       ":~ f(X). [X@1]\n"
                       "#minimize{ 1 : g; 2 : h }."),
            (std::vector<std::string>{"fact a/0 at t:1:1", "rule b/1 at t:2:1", "rule c/1 at t:2:1",
                                      "rule -d/1 at t:2:1", "constraint e/0 at t:3:1",
                                      "weak constraint f/1 at t:4:1",
                                      "#minimize/#maximize element g/0 at t:5:12",
                                      "#minimize/#maximize element h/0 at t:5:19"}));
}

TEST(GuardedProgram, HeadsAndBodiesMentionEveryAtomOfTheirConditionsAndAggregates) {
  EXPECT_EQ(mentionsOf("{ p(X) : q(X) } :- r : s; #sum{ X : t(X), not u } > 1; 1 { v : w }."),
            (std::vector<std::string>{"rule p/1 at t:1:1", "rule q/1 at t:1:1", "rule r/0 at t:1:1",
                                      "rule s/0 at t:1:1", "rule t/1 at t:1:1", "rule u/0 at t:1:1",
                                      "rule v/0 at t:1:1", "rule w/0 at t:1:1"}));
  EXPECT_EQ(
      mentionsOf("a ; -b : c. #count{ X : d(X) : e(X) } = 1."),
      (std::vector<std::string>{"rule -b/0 at t:1:1", "rule c/0 at t:1:1", "rule a/0 at t:1:1",
                                "rule d/1 at t:1:13", "rule e/1 at t:1:13"}))
      << "clingo's parser puts conditional disjunction elements first";
}

TEST(GuardedProgram, TheGuardTermsComparisonsAndArithmeticAreNoMentions) {
  EXPECT_EQ(mentionsOf("p(f(x), N) :- q(M), N = M + 1, N < 5, N = 1..3, #true."),
            (std::vector<std::string>{"rule p/2 at t:1:1", "rule q/1 at t:1:1"}));
  EXPECT_TRUE(mentionsOf(":- #false.").empty());
}

TEST(GuardedProgram, TheoryAtomsAndCspLiteralsCannotBeTaught) {
  for (const char* text :
       {"ok.\n&diff{ x } <= 3.", "ok.\na :- $x $< 3.", "ok.\na :- #disjoint { a : $x }."}) {
    try {
      guardProgram(text, Clingo::Id("g"), "inform 9 from alice");
      ADD_FAILURE() << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("inform 9 from alice:2:"), std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("cannot be taught"), std::string::npos) << e.what();
    }
  }
}
