// The CSP solver through the engine's solver interface (CspEngineSolver on a composed
// ConstraintProblem: parts read, text parsed, values wrapped) against CspSolver called directly
// on the same problem, in the same run.
//   build/bin/bench/csp_engine [OUTDIR]      (make bench)
//
// Both get the same options and seeds, so they walk the same restarts; the ratio is the cost of
// composing the problem from its parts on every query.
#include <cmath>
#include <cstdio>
#include <deque>
#include <memory>

#include "BenchTable.hpp"
#include "knowteam/solvers/csp/CspConstraint.hpp"
#include "knowteam/solvers/csp/CspEngineSolver.hpp"

using namespace knowteam;
using namespace knowteam::solvers::csp;

namespace {

constexpr int kSeeds = 20;  // queries per measurement, seeds 1..20

// A ConstraintProblem as the engine composes it, with its conditions and quantifiers.
struct Composed {
  std::deque<engine::model::Condition> conditions;
  std::deque<engine::model::Quantifier> quantifiers;
  engine::ConstraintProblem problem;

  engine::SolverVariable* variable(engine::Solver& solver, engine::VariableDescription d) {
    d.index = problem.variables.size();
    problem.variables.push_back(solver.createVariable(d));
    return problem.variables.back().get();
  }
  engine::ConstraintPart& part(const std::string& plugin, const std::string& text) {
    auto& c = conditions.emplace_back();
    c.name = "C" + std::to_string(conditions.size());
    c.pluginName = plugin;
    c.conditionString = text;
    auto& p = problem.parts.emplace_back();
    p.condition = &c;
    p.origin = "runtime condition '" + c.name + "' of Bench";
    return p;
  }
};

// Agents choose positions in [0, 10]^2 at least 3 m apart: one CspConstraint over a quantifier.
void agentsApart(int agents, engine::Solver& solver, Composed& out, Problem& direct) {
  auto& q = out.quantifiers.emplace_back();
  q.sorts = {"x", "y"};
  auto& part = out.part("DefaultPlugin", "");
  auto& quantified = part.quantified.emplace_back();
  quantified.quantifier = &q;
  std::vector<Term> xs, ys;
  for (int a = 0; a < agents; ++a) {
    engine::ConstraintPart::AgentVariables av{AgentId(static_cast<std::uint64_t>(a + 1)), {}};
    for (const auto& sort : q.sorts) {
      engine::VariableDescription d;
      d.name = sort + "@" + av.agent.toString();
      d.quantifier = &q;
      d.sort = sort;
      d.agent = av.agent;
      av.sorts.push_back(out.variable(solver, d));
    }
    quantified.agents.push_back(std::move(av));
    xs.push_back(direct.addVariable("x" + std::to_string(a), {0, 10}));
    ys.push_back(direct.addVariable("y" + std::to_string(a), {0, 10}));
  }
  for (int i = 0; i < agents; ++i) {
    for (int j = i + 1; j < agents; ++j) {
      direct.require(pow(xs[i] - xs[j], 2.0) + pow(ys[i] - ys[j], 2.0) >= 9.0);
    }
  }
  part.code = std::make_shared<CspConstraint>([](CspBuilder& b, const engine::ConstraintPart& p) {
    const auto& copies = p.quantified.front().agents;
    for (const auto& c : copies) {
      b.domain(c.sorts[0], {0, 10});
      b.domain(c.sorts[1], {0, 10});
    }
    for (std::size_t i = 0; i < copies.size(); ++i) {
      for (std::size_t j = i + 1; j < copies.size(); ++j) {
        b.require(pow(b.term(copies[i].sorts[0]) - b.term(copies[j].sorts[0]), 2.0) +
                      pow(b.term(copies[i].sorts[1]) - b.term(copies[j].sorts[1]), 2.0) >=
                  9.0);
      }
    }
  });
}

// Two circles meet, as CSP text in two parts (parsed on every query).
void circlesText(engine::Solver& solver, Composed& out, Problem& direct) {
  auto* x = out.variable(solver, {0, "x", nullptr, {}, nullptr, {}, {}});
  auto* y = out.variable(solver, {0, "y", nullptr, {}, nullptr, {}, {}});
  out.part("CSP", "x in [-10, 10]; y in [-10, 10]; x*x + y*y == 4");
  out.part("CSP", "(x - 3)^2 + y^2 == 4; maximise y");
  for (auto& p : out.problem.parts) {
    p.names = {{"x", x}, {"y", y}};
    p.variables = {x, y};
  }
  const Term tx = direct.addVariable("x", {-10, 10}), ty = direct.addVariable("y", {-10, 10});
  direct.require(equal(tx * tx + ty * ty, 4.0));
  direct.require(equal(pow(tx - 3.0, 2.0) + pow(ty, 2.0), 4.0));  // as the text reads
  direct.maximise(ty);
}

CspOptions options(int seed) {
  CspOptions o;
  o.seed = static_cast<std::uint64_t>(seed);
  o.maxRestarts = 20;
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  bench::Table table("csp_engine");
  const auto row = [&](const std::string& name, const auto& build) {
    Composed composed;
    Problem direct;
    CspEngineSolver probe;
    build(probe, composed, direct);
    int viaEngine = 0, viaDirect = 0;
    const double engineNs = bench::measure(
        [&] {
          viaEngine = 0;
          for (int s = 1; s <= kSeeds; ++s) {
            CspEngineOptions o;
            o.csp = options(s);
            viaEngine += CspEngineSolver(o).getSolution(composed.problem).found ? 1 : 0;
          }
        },
        kSeeds);
    const double directNs = bench::measure(
        [&] {
          viaDirect = 0;
          for (int s = 1; s <= kSeeds; ++s) {
            viaDirect += CspSolver(options(s)).solve(direct).satisfied ? 1 : 0;
          }
        },
        kSeeds);
    std::printf("%s: solved %d/%d through the engine interface, %d/%d directly\n", name.c_str(),
                viaEngine, kSeeds, viaDirect, kSeeds);
    table.add({name + " via CspEngineSolver", "CspSolver directly", engineNs, directNs});
  };
  row("5 agents 3 m apart (CspConstraint)",
      [](engine::Solver& s, Composed& c, Problem& d) { agentsApart(5, s, c, d); });
  row("8 agents 3 m apart (CspConstraint)",
      [](engine::Solver& s, Composed& c, Problem& d) { agentsApart(8, s, c, d); });
  row("two circles, max y (CSP text)",
      [](engine::Solver& s, Composed& c, Problem& d) { circlesText(s, c, d); });
  table.report(bench::outputDir(argc, argv));
  return 0;
}
