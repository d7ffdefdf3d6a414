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
