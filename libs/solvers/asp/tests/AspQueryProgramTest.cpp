#include <gtest/gtest.h>

#include "AspQueryProgram.hpp"
#include "ProblemBuilder.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"
#include "knowteam/solvers/asp/AspSolver.hpp"

using namespace knowteam;
using namespace knowteam::solvers::asp;
using knowteam::solvers::asp::testing::ProblemBuilder;

namespace {

struct Fixture : ::testing::Test {
  kb::KnowledgeBase kb;
  AspSolver solver{kb};
  ProblemBuilder build{solver};
};

using AspQueryProgramTest = Fixture;

}  // namespace

TEST_F(AspQueryProgramTest, JoinsThePartsIntoOneRuleOverProblemVariables) {
  auto* x = build.variable("X");
  build.text("CleanUp", "object(X)", {{"X", x}});
  build.text("TransportHeavy", "hasHandle(XHeavy)\n#maximize { W,XHeavy : weight(XHeavy,W) }.",
             {{"XHeavy", x}});
  const auto program = composeQuery(build.problem());
  EXPECT_EQ(program.rules,
            "knowteam_sol(KT_0) :-\n  object(KT_0),\n  hasHandle(KT_0).\n"
            "1 { knowteam_chosen(KT_0) : knowteam_sol(KT_0) } 1 :- knowteam_sol(_).\n"
            "#maximize { KT_L1_0_W,KT_0 : weight(KT_0,KT_L1_0_W), knowteam_chosen(KT_0) }.\n");
  EXPECT_EQ(program.tuple, (std::vector<std::size_t>{0}));
  EXPECT_TRUE(program.optimises);
  EXPECT_EQ(program.origins, "CleanUp; TransportHeavy");
}

TEST_F(AspQueryProgramTest, KeepsLocalVariablesOfPartsApart) {
  auto* x = build.variable("X");
  build.text("A", "label(X,L)", {{"X", x}});
  build.text("B", "object(L)", {});
  const auto program = composeQuery(build.problem());
  EXPECT_NE(program.rules.find("label(KT_0,KT_L0_0_L)"), std::string::npos) << program.rules;
  EXPECT_NE(program.rules.find("object(KT_L1_0_L)"), std::string::npos) << program.rules;
}

TEST_F(AspQueryProgramTest, ExpandsAQuantifiedSortOncePerAgent) {
  auto& q = build.quantifier({"X"});
  auto* a = build.agentVariable(q, "X", AgentId(1));
  auto* b = build.agentVariable(q, "X", AgentId(2));
  auto& part = build.text("Transport", "hasHandle(X), weight(X,W)");
  part.quantified.push_back({&q, {{AgentId(1), {a}}, {AgentId(2), {b}}}});
  const auto program = composeQuery(build.problem());
  EXPECT_NE(program.rules.find("hasHandle(KT_0), weight(KT_0,KT_L0_0_W),\n"
                               "  hasHandle(KT_1), weight(KT_1,KT_L0_1_W)"),
            std::string::npos)
      << program.rules;
  EXPECT_EQ(program.tuple, (std::vector<std::size_t>{0, 1}));
}

// The engine names the agent's own copy by the sort too; the text still means every copy.
TEST_F(AspQueryProgramTest, ASortNamedForTheOwnCopyStillStandsForEveryAgent) {
  auto& q = build.quantifier({"X"});
  auto* a = build.agentVariable(q, "X", AgentId(1));
  auto* b = build.agentVariable(q, "X", AgentId(2));
  auto& part = build.text("Transport", "hasHandle(X)", {{"X", a}});
  part.quantified.push_back({&q, {{AgentId(1), {a}}, {AgentId(2), {b}}}});
  const auto program = composeQuery(build.problem());
  EXPECT_NE(program.rules.find("hasHandle(KT_0),\n  hasHandle(KT_1)"), std::string::npos)
      << program.rules;
}

TEST_F(AspQueryProgramTest, RefusesWhatIsNoAspConstraint) {
  auto* x = build.variable("x");
  build.text("runtime condition 'Near' (7) of Approach", "near(x)", {{"x", x}});
  try {
    composeQuery(build.problem());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("runtime condition 'Near' (7) of Approach"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("'x' is no ASP variable"), std::string::npos) << e.what();
  }
}

TEST_F(AspQueryProgramTest, RefusesAnOptimisationVariableNoBodyBinds) {
  auto* x = build.variable("X");
  auto* y = build.variable("Y");
  build.text("A", "object(X)\n#minimize { W,Y : weight(Y,W) }.", {{"X", x}, {"Y", y}});
  EXPECT_THROW(composeQuery(build.problem()), InputError);
}

TEST_F(AspQueryProgramTest, RefusesABodyThatIsMoreThanOneConjunction) {
  auto* x = build.variable("X");
  build.text("runtime condition 'Two' (8) of Transport", "object(X). hasHandle(cup)", {{"X", x}});
  try {
    composeQuery(build.problem());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("(8) of Transport"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not one rule body"), std::string::npos) << e.what();
  }
  ProblemBuilder other(solver);
  other.text("utility", "object(X)\n#minimize { 1,X : object(X) }. p(X) :- object(X).",
             {{"X", other.variable("X")}});
  EXPECT_THROW(composeQuery(other.problem()), InputError);
}
