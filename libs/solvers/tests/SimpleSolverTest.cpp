#include <gtest/gtest.h>

#include "ProblemBuilder.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/solvers/simple/SimpleSolver.hpp"

using namespace knowteam;
using knowteam::engine::SolverValue;
using knowteam::solvers::simple::SimpleSolver;
using knowteam::solvers::testing::ProblemBuilder;

namespace {

const SolverValue& valueOf(const engine::Solution& s, const engine::SolverVariable* v) {
  return s.values.at(v->description().index).value();
}

}  // namespace

TEST(SimpleSolver, ADomainIsTheIntersectionOverPartsAndItsFirstValueIsTaken) {
  SimpleSolver solver;
  ProblemBuilder b(solver);
  auto* x = b.variable("x");
  auto* n = b.variable("n");
  b.textPart("Simple", "x in {cup, plate, 3, 2.5}; n in {1, 2, 3}", {x, n});
  b.textPart("simple", "x in {2.5, plate}", {x});
  b.textPart("Simple", "n in {3.0, 2}", {n});
  ASSERT_TRUE(solver.existsSolution(b.problem));
  const auto s = solver.getSolution(b.problem);
  ASSERT_TRUE(s.found) << s.message;
  EXPECT_EQ(valueOf(s, x), SolverValue::symbol("plate"));  // in the first part's order
  EXPECT_EQ(valueOf(s, n), SolverValue::integer(2));
  EXPECT_FALSE(s.utility.has_value());
}

TEST(SimpleSolver, ValuesAreSymbolsIntegersAndReals) {
  SimpleSolver solver;
  ProblemBuilder b(solver);
  auto* a = b.variable("a");
  auto* i = b.variable("i");
  auto* r = b.variable("r");
  b.textPart("Simple", "a in {\"big box\"}; i in {-7}; r in {2.5e1}", {a, i, r});
  const auto s = solver.getSolution(b.problem);
  ASSERT_TRUE(s.found) << s.message;
  EXPECT_EQ(valueOf(s, a), SolverValue::symbol("big box"));
  EXPECT_EQ(valueOf(s, i), SolverValue::integer(-7));
  EXPECT_EQ(valueOf(s, r), SolverValue::real(25.0));
}

TEST(SimpleSolver, AgentsOfOneQuantifierPickDistinctValues) {
  SimpleSolver solver;
  ProblemBuilder b(solver, AgentId(2));
  const auto* q = b.quantifier({"item"}, {AgentId(3), AgentId(1), AgentId(2)});
  b.textPart("Simple", "item in {cup, plate}", {}, {q});
  const auto s = solver.getSolution(b.problem);
  ASSERT_TRUE(s.found) << s.message;
  // In agent id order: agent 1 cup, agent 2 plate, agent 3 (nothing left) the first value.
  const auto& copies = b.problem.parts.front().quantified.front().agents;
  EXPECT_EQ(valueOf(s, copies[1].sorts[0]), SolverValue::symbol("cup"));
  EXPECT_EQ(valueOf(s, copies[2].sorts[0]), SolverValue::symbol("plate"));
  EXPECT_EQ(valueOf(s, copies[0].sorts[0]), SolverValue::symbol("cup"));
}

TEST(SimpleSolver, AnAgentKeepsItsOwnPickWhenItIsStillFree) {
  SimpleSolver solver;
  ProblemBuilder b(solver, AgentId(1));
  const auto* q = b.quantifier({"item"}, {AgentId(1), AgentId(2)});
  b.textPart("Simple", "item in {cup, plate, fork}", {}, {q});
  const auto& copies = b.problem.parts.front().quantified.front().agents;
  b.teamValue(copies[1].sorts[0], AgentId(2), SolverValue::symbol("cup"));  // agent 2 has cup
  const auto s = solver.getSolution(b.problem);
  ASSERT_TRUE(s.found) << s.message;
  EXPECT_EQ(valueOf(s, copies[0].sorts[0]), SolverValue::symbol("cup"));  // 1 goes first
  EXPECT_EQ(valueOf(s, copies[1].sorts[0]), SolverValue::symbol("plate"));

  b.problem.previous.insert_or_assign(copies[0].sorts[0]->description().index,
                                      SolverValue::symbol("fork"));
  const auto kept = solver.getSolution(b.problem);
  EXPECT_EQ(valueOf(kept, copies[0].sorts[0]), SolverValue::symbol("fork"));
  EXPECT_EQ(valueOf(kept, copies[1].sorts[0]), SolverValue::symbol("cup"));
}

TEST(SimpleSolver, AFreeVariableKeepsTheValueTheTeamShares) {
  SimpleSolver solver;
  ProblemBuilder b(solver, AgentId(1));
  auto* x = b.variable("x");
  b.textPart("Simple", "x in {a, b, c}", {x});
  b.problem.previous.insert_or_assign(0, SolverValue::symbol("a"));
  b.teamValue(x, AgentId(2), SolverValue::symbol("c"));
  b.teamValue(x, AgentId(3), SolverValue::symbol("b"));
  b.teamValue(x, AgentId(4), SolverValue::symbol("c"));
  b.teamValue(x, AgentId(5), SolverValue::symbol("z"));  // not in the domain: ignored
  EXPECT_EQ(valueOf(solver.getSolution(b.problem), x), SolverValue::symbol("c"));

  b.problem.teamValues.clear();  // alone: its previous value
  EXPECT_EQ(valueOf(solver.getSolution(b.problem), x), SolverValue::symbol("a"));
}

TEST(SimpleSolver, NoDomainOrAnEmptyIntersectionIsNoSolution) {
  SimpleSolver solver;
  {
    ProblemBuilder b(solver);
    auto* x = b.variable("x");
    b.textPart("Simple", "x in {a, b}", {x});
    b.textPart("Simple", "x in {c}", {x});
    EXPECT_FALSE(solver.existsSolution(b.problem));
    const auto s = solver.getSolution(b.problem);
    EXPECT_FALSE(s.found);
    EXPECT_NE(s.message.find("'x'"), std::string::npos) << s.message;
  }
  {
    ProblemBuilder b(solver);
    auto* x = b.variable("x");
    auto* y = b.variable("y");
    b.textPart("Simple", "x in {a}", {x, y});
    const auto s = solver.getSolution(b.problem);
    EXPECT_FALSE(s.found);
    EXPECT_NE(s.message.find("'y'"), std::string::npos) << s.message;
  }
  {
    ProblemBuilder b(solver);
    auto* x = b.variable("x");
    b.textPart("Simple", "x in {}", {x});
    EXPECT_FALSE(solver.existsSolution(b.problem));
  }
}

TEST(SimpleSolver, BadTextAnotherPluginOrCodeNameTheOrigin) {
  SimpleSolver solver;
  const std::vector<std::pair<std::string, std::string>> cases{
      {"Simple", "x in {a, }"}, {"Simple", "x = a"},    {"Simple", "y in {a}"},
      {"Simple", "x in {a b}"}, {"CSP", "x in [0, 1]"}, {"Simple", "x in {1.2.3}"},
  };
  for (const auto& [plugin, text] : cases) {
    ProblemBuilder b(solver);
    auto* x = b.variable("x");
    b.textPart(plugin, text, {x}, {}, "runtime condition 'Pick' (5) of Fetch");
    try {
      solver.getSolution(b.problem);
      ADD_FAILURE() << "no error for " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("'Pick' (5) of Fetch"), std::string::npos) << e.what();
    }
  }
  ProblemBuilder b(solver);
  auto* x = b.variable("x");
  b.textPart("Simple", "x in {a};\n x in {a, ?}", {x}, {}, "O");
  try {
    solver.getSolution(b.problem);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 2U);
    EXPECT_EQ(e.where().column, 11U) << e.what();
  }
  struct Code : engine::Constraint {};
  ProblemBuilder c(solver);
  c.codePart(std::make_shared<Code>(), {c.variable("x")}, {}, "code origin");
  EXPECT_THROW(solver.existsSolution(c.problem), InputError);
}
