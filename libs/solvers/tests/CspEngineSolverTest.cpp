#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "ProblemBuilder.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/solvers/csp/CspConstraint.hpp"
#include "knowteam/solvers/csp/CspEngineSolver.hpp"

using namespace knowteam;
using namespace knowteam::solvers::csp;
using knowteam::solvers::testing::ProblemBuilder;

namespace {

double valueOf(const engine::Solution& s, const engine::SolverVariable* v) {
  const auto& value = s.values.at(v->description().index);
  EXPECT_TRUE(value.has_value());
  EXPECT_EQ(value->kind(), engine::SolverValue::Kind::Real);
  return value ? value->number().value_or(NAN) : NAN;
}

}  // namespace

TEST(CspEngineSolver, TextGivesDomainsFormulasAndSummedUtilities) {
  CspEngineSolver solver;
  ProblemBuilder b(solver);
  auto* x = b.variable("x");
  auto* y = b.variable("y");
  b.textPart("CSP", "x in [0, 10]; y in [0, 2 * 5];\n x + y <= 8; maximise x", {x, y});
  b.textPart("CSP", "x in [-1, 4]; maximise y", {x});  // only x by name: y is not this part's
  b.problem.parts.back().names["y"] = y;
  ASSERT_TRUE(solver.existsSolution(b.problem));
  const auto s = solver.getSolution(b.problem);
  ASSERT_TRUE(s.found) << s.message;
  EXPECT_GE(valueOf(s, x), 0.0);
  EXPECT_LE(valueOf(s, x), 4.0);
  EXPECT_LE(valueOf(s, x) + valueOf(s, y), 8.0 + 1e-9);
  ASSERT_TRUE(s.utility.has_value());
  EXPECT_GT(*s.utility, 7.9);  // x + y pushed up to the line x + y = 8
}

TEST(CspEngineSolver, VariablesWithoutADomainGetTheDefaultOne) {
  CspEngineOptions options;
  options.defaultDomain = {-3.0, 3.0};
  CspEngineSolver solver(options);
  ProblemBuilder b(solver);
  auto* x = b.variable("x");
  b.textPart("csp", "x >= 2.5", {x});
  const auto s = solver.getSolution(b.problem);
  ASSERT_TRUE(s.found) << s.message;
  EXPECT_GE(valueOf(s, x), 2.5);
  EXPECT_LE(valueOf(s, x), 3.0);

  b.textPart("CSP", "x >= 3.5", {x});  // outside the default domain
  EXPECT_FALSE(solver.existsSolution(b.problem));
  EXPECT_FALSE(solver.getSolution(b.problem).found);
}

TEST(CspEngineSolver, DomainsOfDifferentPartsThatDoNotMeetGiveNoSolution) {
  CspEngineSolver solver;
  ProblemBuilder b(solver);
  auto* x = b.variable("x");
  b.textPart("CSP", "x in [0, 1]", {x});
  b.textPart("CSP", "x in [2, 3]", {x});
  EXPECT_FALSE(solver.existsSolution(b.problem));
  const auto s = solver.getSolution(b.problem);
  EXPECT_FALSE(s.found);
  EXPECT_NE(s.message.find("'x'"), std::string::npos) << s.message;
}

TEST(CspEngineSolver, ThreeAgentsChoosePositionsAtLeastDApartInASquare) {
  constexpr double kDistance = 4.0;
  CspEngineSolver solver;
  ProblemBuilder b(solver);
  const std::vector<AgentId> agents{AgentId(1), AgentId(2), AgentId(3)};
  const auto* q = b.quantifier({"x", "y"}, agents);
  auto apart =
      std::make_shared<CspConstraint>([](CspBuilder& c, const engine::ConstraintPart& part) {
        const auto& copies = part.quantified.at(0).agents;
        for (const auto& a : copies) {
          c.domain(a.sorts[0], {0.0, 10.0});
          c.domain(a.sorts[1], {0.0, 10.0});
        }
        for (std::size_t i = 0; i < copies.size(); ++i) {
          for (std::size_t j = i + 1; j < copies.size(); ++j) {
            const Term dx = c.term(copies[i].sorts[0]) - c.term(copies[j].sorts[0]);
            const Term dy = c.term(copies[i].sorts[1]) - c.term(copies[j].sorts[1]);
            c.require(dx * dx + dy * dy >= kDistance * kDistance);
          }
        }
      });
  b.codePart(apart, {}, {q});
  const auto s = solver.getSolution(b.problem);
  ASSERT_TRUE(s.found) << s.message;
  const auto& copies = b.problem.parts.front().quantified.front().agents;
  ASSERT_EQ(copies.size(), 3U);
  for (std::size_t i = 0; i < copies.size(); ++i) {
    const double xi = valueOf(s, copies[i].sorts[0]), yi = valueOf(s, copies[i].sorts[1]);
    EXPECT_GE(xi, 0.0);
    EXPECT_LE(xi, 10.0);
    EXPECT_GE(yi, 0.0);
    EXPECT_LE(yi, 10.0);
    for (std::size_t j = i + 1; j < copies.size(); ++j) {
      const double dx = xi - valueOf(s, copies[j].sorts[0]);
      const double dy = yi - valueOf(s, copies[j].sorts[1]);
      EXPECT_GE(std::hypot(dx, dy), kDistance - 1e-6) << i << " " << j;
    }
  }
  // The same problem gives the same answer (seeded).
  const auto again = solver.getSolution(b.problem);
  EXPECT_EQ(again.values, s.values);
}

TEST(CspEngineSolver, TextDomainOfASortBoundsEveryAgentsCopy) {
  CspEngineSolver solver;
  ProblemBuilder b(solver);
  const auto* q = b.quantifier({"x"}, {AgentId(1), AgentId(2)});
  b.textPart("CSP", "x in [5, 6]", {}, {q});
  const auto s = solver.getSolution(b.problem);
  ASSERT_TRUE(s.found) << s.message;
  for (const auto& v : b.problem.variables) {
    EXPECT_GE(valueOf(s, v.get()), 5.0);
    EXPECT_LE(valueOf(s, v.get()), 6.0);
  }
}

TEST(CspEngineSolver, APartOfAnotherFormalismNamesItsOrigin) {
  CspEngineSolver solver;
  ProblemBuilder b(solver);
  auto* x = b.variable("x");
  b.textPart("ASP", "holds(x).", {x}, {}, "runtime condition 'HasHandle' (7) of TransportHeavy");
  try {
    solver.getSolution(b.problem);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'HasHandle' (7) of TransportHeavy"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("'ASP'"), std::string::npos) << e.what();
  }
}

TEST(CspEngineSolver, CodeForAnotherSolverNamesItsOrigin) {
  struct OtherConstraint : engine::Constraint {};
  CspEngineSolver solver;
  ProblemBuilder b(solver);
  auto* x = b.variable("x");
  b.codePart(std::make_shared<OtherConstraint>(), {x}, {}, "precondition 'Near' (9) of Drive");
  try {
    solver.existsSolution(b.problem);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("precondition 'Near' (9) of Drive"), std::string::npos)
        << e.what();
  }
}

TEST(CspEngineSolver, AParseErrorNamesOriginLineAndColumn) {
  CspEngineSolver solver;
  ProblemBuilder b(solver);
  auto* x = b.variable("x");
  b.textPart("CSP", "x in [0, 1];\n  x +* 2 <= 3", {x}, {}, "runtime condition 'R' (3) of P");
  try {
    solver.getSolution(b.problem);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "runtime condition 'R' (3) of P");
    EXPECT_EQ(e.where().line, 2U) << e.what();
    EXPECT_EQ(e.where().column, 6U) << e.what();
  }
}

TEST(CspEngineSolver, UnknownNamesAndBadDomainsAreInputErrors) {
  CspEngineSolver solver;
  for (const std::string text :
       {"z in [0, 1]", "x in [0 1]", "x in [2, 1]", "x <= z", "maximise", "x in [0, y]"}) {
    ProblemBuilder b(solver);
    auto* x = b.variable("x");
    b.textPart("CSP", text, {x}, {}, "origin O");
    try {
      solver.getSolution(b.problem);
      ADD_FAILURE() << "no error for " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("origin O"), std::string::npos) << e.what();
    }
  }
}

TEST(CspEngineSolver, ACspConstraintUsingAForeignVariableNamesItsOrigin) {
  CspEngineSolver solver;
  ProblemBuilder other(solver);
  auto* foreign = other.variable("f");
  ProblemBuilder b(solver);
  b.variable("x");
  b.codePart(
      std::make_shared<CspConstraint>([foreign](CspBuilder& c, const engine::ConstraintPart&) {
        c.require(c.term(foreign) >= 0.0);
      }),
      {}, {}, "origin Foreign");
  EXPECT_THROW(
      {
        try {
          solver.getSolution(b.problem);
        } catch (const InputError& e) {
          EXPECT_NE(std::string(e.what()).find("origin Foreign"), std::string::npos) << e.what();
          throw;
        }
      },
      InputError);
}

TEST(CspEngineSolver, ReadsTheSimpleSolversFiniteDomainsOfNumbers) {
  CspEngineSolver solver;
  ProblemBuilder b(solver);
  auto* x = b.variable("x");
  b.textPart("Simple", "x in {1, 2.5, 4}", {x});
  b.textPart("CSP", "x >= 2", {x});
  const auto s = solver.getSolution(b.problem);
  ASSERT_TRUE(s.found) << s.message;
  const double v = valueOf(s, x);
  EXPECT_TRUE(std::abs(v - 2.5) < 1e-5 || std::abs(v - 4.0) < 1e-5) << v;

  b.textPart("Simple", "x in {1, cup}", {x}, {}, "origin Symbols");
  EXPECT_THROW(solver.getSolution(b.problem), InputError);
}

TEST(CspEngineSolver, BehaviourThreadsMayAskAtOnce) {
  CspEngineSolver solver;
  ProblemBuilder b(solver);
  auto* x = b.variable("x");
  auto* y = b.variable("y");
  b.textPart("CSP", "x in [0, 10]; y in [0, 10]; (x - 3)^2 + (y - 4)^2 <= 1; maximise x", {x, y});
  const auto expected = solver.getSolution(b.problem).values;
  std::vector<std::vector<std::optional<engine::SolverValue>>> got(2);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < got.size(); ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < 10; ++i) {
        got[t] = solver.getSolution(b.problem).values;
      }
    });
  }
  for (auto& t : threads) {
    t.join();
  }
  for (const auto& g : got) {
    EXPECT_EQ(g, expected);
  }
}
