#include <gtest/gtest.h>

#include <set>
#include <thread>

#include "KbState.hpp"
#include "ProblemBuilder.hpp"
#include "TransportWorld.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/solvers/asp/AspConstraint.hpp"
#include "knowteam/solvers/asp/AspSolver.hpp"

using namespace knowteam;
using namespace knowteam::solvers::asp;
using namespace knowteam::solvers::asp::testing;

namespace {

class OtherConstraint : public engine::Constraint {};

// The composed problem of Figure 3.10 for X_Heavy: CleanUp's runtime condition, the Transport
// plantype's and TransportHeavy's, all on one variable (XHeavy bound to X through the plantype).
struct AspSolverTest : ::testing::Test {
  AspSolverTest() {
    loadTransportWorld(kb);
    kb.solve();
    x = build.variable("X");
    build.text("runtime condition 'Objects' of CleanUp", "object(X)", {{"X", x}});
    build.text("runtime condition 'Transportable' of Transport", "weight(Y,W), W < 10", {{"Y", x}});
    build.text("runtime condition 'HasHandle' of TransportHeavy", "hasHandle(XHeavy)",
               {{"XHeavy", x}});
    build.query(x);
  }

  std::string chosen() {
    const auto solution = solver.getSolution(build.problem());
    EXPECT_TRUE(solution.found) << solution.message;
    if (!solution.found || !solution.values[0]) {
      return "";
    }
    return solution.values[0]->asSymbol().value_or("<not a symbol>");
  }

  kb::KnowledgeBase kb;
  AspSolver solver{kb};
  ProblemBuilder build{solver};
  engine::SolverVariable* x = nullptr;
};

}  // namespace

TEST_F(AspSolverTest, ComposedTransportProblemPicksOnlyObjectsWithAHandle) {
  EXPECT_TRUE(solver.existsSolution(build.problem()));
  const std::set<std::string> withHandle{"cup", "box", "vase"};
  EXPECT_TRUE(withHandle.contains(chosen()));
  // Take the handles away one by one: the choice follows, and book (no handle) is never chosen.
  setHandle(kb, "cup", false);
  setHandle(kb, "box", false);
  EXPECT_EQ(chosen(), "vase");
  setHandle(kb, "vase", false);
  setHandle(kb, "book", true);
  EXPECT_EQ(chosen(), "book");
}

TEST_F(AspSolverTest, NoSolutionWhenNoObjectHasAHandle) {
  for (const char* o : {"cup", "box", "vase"}) {
    setHandle(kb, o, false);
  }
  EXPECT_FALSE(solver.existsSolution(build.problem()));
  const auto solution = solver.getSolution(build.problem());
  EXPECT_FALSE(solution.found);
  EXPECT_FALSE(solution.values[0].has_value());
  EXPECT_NE(solution.message.find("TransportHeavy"), std::string::npos) << solution.message;
  // The knowledge base itself stays satisfiable: the query never made it inconsistent.
  EXPECT_TRUE(kb.solve().satisfiable);
}

TEST_F(AspSolverTest, OptimisationPicksTheLightestOrHeaviest) {
  build.text("utility of Transport", "object(X)\n#minimize { W,X : weight(X,W) }.", {{"X", x}});
  EXPECT_EQ(chosen(), "cup");
  EXPECT_EQ(solver.getSolution(build.problem()).utility, -2.0);

  ProblemBuilder heavy(solver);
  auto* y = heavy.variable("X");
  heavy.text("runtime condition 'HasHandle' of TransportHeavy",
             "hasHandle(XHeavy)\n#maximize { W,XHeavy : weight(XHeavy,W) }.", {{"XHeavy", y}});
  heavy.query(y);
  const auto solution = solver.getSolution(heavy.problem());
  ASSERT_TRUE(solution.found);
  EXPECT_EQ(solution.values[0]->asSymbol(), "box");
  EXPECT_EQ(solution.utility, 9.0);
}

TEST_F(AspSolverTest, ValuesComeBackTyped) {
  ProblemBuilder typed(solver);
  auto* object = typed.variable("O");
  auto* weight = typed.variable("W");
  auto* label = typed.variable("L");
  typed.text("labelled", "label(O,L), weight(O,W), O = cup",
             {{"O", object}, {"W", weight}, {"L", label}});
  const auto solution = solver.getSolution(typed.problem());
  ASSERT_TRUE(solution.found) << solution.message;
  EXPECT_EQ(solution.values[0], engine::SolverValue::symbol("cup"));
  EXPECT_EQ(solution.values[1], engine::SolverValue::integer(2));
  EXPECT_EQ(solution.values[2], engine::SolverValue::symbol("Blue cup"));
  EXPECT_EQ(solution.values[2]->kind(), engine::SolverValue::Kind::Symbol);
  EXPECT_EQ(solution.values[1]->kind(), engine::SolverValue::Kind::Integer);
}

TEST_F(AspSolverTest, LocalVariablesOfDifferentPartsAreIndependent) {
  // Alone, label(X,L), object(L) is unsatisfiable; as two parts, L of one is not L of the other.
  build.text("labelled", "label(X,L)", {{"X", x}});
  build.text("some object", "object(L)", {});
  const auto value = chosen();
  EXPECT_TRUE(value == "cup" || value == "box") << value;
}

TEST_F(AspSolverTest, LeavesTheKnowledgeBaseAsItWas) {
  const auto before = stateOf(kb);
  {
    AspSolver uncached(kb, AspSolverOptions{.cachedQueries = 0});
    ASSERT_TRUE(uncached.getSolution(build.problem()).found);
    EXPECT_TRUE(uncached.existsSolution(build.problem()));
    EXPECT_TRUE(kb.registeredQueries().empty());  // registered and unregistered again
  }
  ASSERT_TRUE(solver.getSolution(build.problem()).found);
  EXPECT_TRUE(solver.existsSolution(build.problem()));
  const auto after = kb.statistics();
  EXPECT_EQ(after.extensionQueries, 1u);             // kept for the next query, but off
  EXPECT_EQ(after.externals, before.externals + 1);  // its guard, false
  EXPECT_EQ(modelsOf(kb.solve()), before.models);
}

// Which tuple clingo picks without optimisation may change from solve to solve (its heuristics
// learn); with a unique optimum the answer is fixed, so that is what this checks.
TEST_F(AspSolverTest, ARepeatedQueryReusesItsExtensionQuery) {
  build.text("utility", "object(X)\n#maximize { W,X : weight(X,W) }.", {{"X", x}});
  EXPECT_EQ(chosen(), "box");
  const auto sections = kb.statistics().sections;
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(chosen(), "box");
  }
  EXPECT_EQ(kb.statistics().extensionQueries, 1u);
  EXPECT_EQ(kb.statistics().sections, sections);
  // A solve of someone else in between, with the query off, does not confuse the next answer.
  kb.solve();
  EXPECT_EQ(chosen(), "box");
  setHandle(kb, "box", false);
  EXPECT_EQ(chosen(), "vase");  // externals reach the kept query
}

TEST_F(AspSolverTest, FactsGroundedAfterAKeptQueryReachTheNextOne) {
  ProblemBuilder heaviest(solver);
  auto* y = heaviest.variable("X");
  heaviest.text("heaviest", "hasHandle(X), weight(X,W)\n#maximize { W,X : weight(X,W) }.",
                {{"X", y}});
  heaviest.query(y);
  const auto pick = [&] {
    const auto solution = solver.getSolution(heaviest.problem());
    return solution.found ? solution.values[0]->toString() : "-";
  };
  EXPECT_EQ(pick(), "box");
  kb.add("learnt", {}, "hasHandle(jug). weight(jug,20).", "teach.lp");
  kb.ground("learnt");
  EXPECT_EQ(pick(), "jug");
  EXPECT_EQ(kb.statistics().extensionQueries, 1u);  // the stale one was replaced
}

TEST_F(AspSolverTest, KeepsAtMostTheConfiguredNumberOfQueries) {
  AspSolver small(kb, AspSolverOptions{.cachedQueries = 2});
  for (const char* bound : {"W < 3", "W < 5", "W < 10"}) {
    ProblemBuilder b(small);
    auto* y = b.variable("X");
    b.text("light", std::string("hasHandle(X), weight(X,W), ") + bound, {{"X", y}});
    b.query(y);
    EXPECT_TRUE(small.existsSolution(b.problem())) << bound;
  }
  EXPECT_EQ(kb.statistics().extensionQueries, 2u);
}

TEST_F(AspSolverTest, BadBodyNamesItsOriginAndChangesNothing) {
  const auto before = stateOf(kb);
  const auto expectRefused = [&](ProblemBuilder& bad, const std::string& origin,
                                 const std::string& what) {
    try {
      (void)solver.getSolution(bad.problem());
      ADD_FAILURE() << "expected InputError for " << origin;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(origin), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
    EXPECT_THROW((void)solver.existsSolution(bad.problem()), InputError);
    EXPECT_EQ(stateOf(kb), before);
  };

  ProblemBuilder syntax(solver);
  syntax.text("runtime condition 'Broken' (42) of TransportHeavy", "hasHandle(X",
              {{"X", syntax.variable("X")}});
  expectRefused(syntax, "runtime condition 'Broken' (42) of TransportHeavy", "cannot parse");

  ProblemBuilder lower(solver);
  lower.text("pre-condition 'Lower' (43) of Transport", "hasHandle(xHeavy)",
             {{"xHeavy", lower.variable("xHeavy")}});
  expectRefused(lower, "pre-condition 'Lower' (43) of Transport", "no ASP variable");

  ProblemBuilder plugin(solver);
  plugin.text("runtime condition 'Far' (44) of Drive", "x - 3", {{"X", plugin.variable("X")}},
              "CSP");
  expectRefused(plugin, "runtime condition 'Far' (44) of Drive", "plugin 'CSP'");

  ProblemBuilder code(solver);
  code.code("runtime condition 'Cpp' (45) of Drive", std::make_shared<OtherConstraint>());
  expectRefused(code, "runtime condition 'Cpp' (45) of Drive", "another solver");

  // Parses, but the joined rule is unsafe: the knowledge base refuses it and stays as it was.
  ProblemBuilder unsafe(solver);
  unsafe.text("runtime condition 'Unsafe' (46) of Drive", "not object(X)",
              {{"X", unsafe.variable("X")}});
  expectRefused(unsafe, "runtime condition 'Unsafe' (46) of Drive", "refused");
}

TEST_F(AspSolverTest, UnboundQueriedVariableIsNoSolution) {
  auto* free = build.variable("Free");
  build.query(free);
  const auto solution = solver.getSolution(build.problem());
  EXPECT_FALSE(solution.found);
  EXPECT_NE(solution.message.find("'Free'"), std::string::npos) << solution.message;
}

TEST_F(AspSolverTest, AspConstraintInCodeActsAsItsText) {
  ProblemBuilder coded(solver);
  auto* y = coded.variable("X");
  coded.code("runtime condition 'HasHandle' of TransportHeavy",
             std::make_shared<AspConstraint>(
                 AspText{"hasHandle(X), weight(X,W)", {"#maximize { W,X : weight(X,W) }."}}),
             {{"X", y}});
  coded.query(y);
  const auto solution = solver.getSolution(coded.problem());
  ASSERT_TRUE(solution.found) << solution.message;
  EXPECT_EQ(solution.values[0]->asSymbol(), "box");
}

// "For all agents in Transport": each agent gets its own copy of X; a C++ constraint built from
// the part's agents keeps their choices apart.
TEST_F(AspSolverTest, QuantifiedVariablesGiveOneValuePerAgent) {
  const auto two = [&](ProblemBuilder& b) {
    auto& q = b.quantifier({"X"});
    auto* a1 = b.agentVariable(q, "X", AgentId(1));
    auto* a2 = b.agentVariable(q, "X", AgentId(2));
    const engine::ConstraintPart::Quantified both{&q, {{AgentId(1), {a1}}, {AgentId(2), {a2}}}};
    b.text("runtime condition 'HasHandle' of TransportHeavy", "hasHandle(X)")
        .quantified.push_back(both);
    auto& apart = b.code("runtime condition 'Apart' of Transport",
                         std::make_shared<AspConstraint>([](const engine::ConstraintPart& part) {
                           AspText text;
                           const auto& agents = part.quantified.at(0).agents;
                           for (std::size_t i = 0; i < agents.size(); ++i) {
                             for (std::size_t j = i + 1; j < agents.size(); ++j) {
                               text.body += (text.body.empty() ? "" : ", ") +
                                            aspVariable(*agents[i].sorts[0]) +
                                            " != " + aspVariable(*agents[j].sorts[0]);
                             }
                           }
                           return text;
                         }));
    apart.quantified.push_back(both);
    b.query(a1);
    b.query(a2);
  };
  ProblemBuilder b(solver);
  two(b);
  const auto solution = solver.getSolution(b.problem());
  ASSERT_TRUE(solution.found) << solution.message;
  ASSERT_TRUE(solution.values[0] && solution.values[1]);
  const std::set<std::string> withHandle{"cup", "box", "vase"};
  const auto first = *solution.values[0]->asSymbol();
  const auto second = *solution.values[1]->asSymbol();
  EXPECT_NE(first, second);
  EXPECT_TRUE(withHandle.contains(first)) << first;
  EXPECT_TRUE(withHandle.contains(second)) << second;

  // One object with a handle is not enough for two agents that must choose different ones.
  setHandle(kb, "cup", false);
  setHandle(kb, "box", false);
  EXPECT_FALSE(solver.existsSolution(b.problem()));
}

// Behaviours query from their own threads: one solver serialises them, every answer is valid.
TEST_F(AspSolverTest, QueriesFromSeveralThreadsEachGetAValidAnswer) {
  const std::set<std::string> withHandle{"cup", "box", "vase"};
  std::vector<std::string> answers[3];
  {
    std::vector<std::jthread> threads;
    for (auto& out : answers) {
      threads.emplace_back([&] {
        for (int i = 0; i < 10; ++i) {
          const auto solution = solver.getSolution(build.problem());
          out.push_back(solution.found ? *solution.values[0]->asSymbol() : "-");
        }
      });
    }
  }
  for (const auto& out : answers) {
    ASSERT_EQ(out.size(), 10u);
    for (const auto& a : out) {
      EXPECT_TRUE(withHandle.contains(a)) << a;
    }
  }
  EXPECT_EQ(kb.statistics().extensionQueries, 1u);
}
