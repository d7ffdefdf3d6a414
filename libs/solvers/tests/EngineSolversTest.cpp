// The CSP and simple solvers registered with a real Engine: behaviours ask through
// BehaviourContext::solve, the engine composes the problem from the running plans.
#include <gtest/gtest.h>

#include <cmath>
#include <mutex>

#include "AskingBehaviour.hpp"
#include "EngineFixture.hpp"
#include "PlanSet.hpp"
#include "knowteam/engine/team/TeamHarness.hpp"
#include "knowteam/solvers/csp/CspConstraint.hpp"
#include "knowteam/solvers/csp/CspEngineSolver.hpp"
#include "knowteam/solvers/simple/SimpleSolver.hpp"

namespace knowteam::engine::testing {
namespace {

using namespace std::chrono_literals;
using solvers::csp::CspBuilder;
using solvers::csp::CspConstraint;
using solvers::csp::CspEngineSolver;
using solvers::simple::SimpleSolver;

json constraint(long id, const std::string& name, const std::string& plugin,
                const std::string& text, std::vector<long> variables,
                json quantifiers = json::array()) {
  return {{"id", id},
          {"name", name},
          {"conditionString", text},
          {"pluginName", plugin},
          {"variables", variables},
          {"quantifiers", quantifiers}};
}

// Plan Place (variable X, runtime condition `where`) whose state S runs the behaviour Ask.
class PlaceX : public EngineFixture {
 protected:
  void build(const std::string& plugin, const std::string& text) {
    plans.behaviour(600, "Ask", 10);
    auto& place =
        plans.plan(100, "Place", true, nullptr, constraint(150, "Where", plugin, text, {1001}));
    place["variables"] = {{{"id", 1001}, {"name", "X"}, {"variableType", "double"}}};
    plans.ep(100, 101, 110);
    plans.state(100, 110, "S", "State", {600});
    registry.addBehaviour("Ask", [this] { return std::make_unique<AskingBehaviour>(asker); });
    EngineOptions o;
    o.masterPlan = "Place";
    o.defaultCondition = "AlwaysTrue";
    start(o);
  }
  Asker asker;
};

TEST_F(PlaceX, ABehaviourAsksTheCspSolver) {
  asker.solver = "csp";
  asker.variables = {"X"};
  build("CSP", "X in [0, 10]; X >= 7; maximise -X");
  engine->registerSolver("csp", std::make_shared<CspEngineSolver>());
  steps(4);
  const auto r = asker.get();
  ASSERT_TRUE(r.found) << r.error << "\n" << log();
  ASSERT_TRUE(r.number("X").has_value());
  EXPECT_NEAR(*r.number("X"), 7.0, 1e-3);
  EXPECT_EQ(r.constraintParts, 1U);
}

TEST_F(PlaceX, ACspTextErrorIsTheAnswerAndNamesTheCondition) {
  asker.solver = "csp";
  asker.variables = {"X"};
  build("CSP", "X in [0, 10]; X >=");
  engine->registerSolver("csp", std::make_shared<CspEngineSolver>());
  steps(4);
  const auto r = asker.get();
  EXPECT_FALSE(r.found);
  EXPECT_NE(r.error.find("'Where' (150)"), std::string::npos) << r.error;
}

// The same plan answered by the simple solver, then by the CSP solver registered at runtime under
// the same name: nothing in the engine changes.
TEST_F(PlaceX, ASolverIsSwappedWithoutRecompilingTheEngine) {
  asker.solver = "pick";
  asker.variables = {"X"};
  build("Simple", "X in {4, 2.5}");
  engine->registerSolver("pick", std::make_shared<SimpleSolver>());
  steps(4);
  auto r = asker.get();
  ASSERT_TRUE(r.found) << r.error;
  EXPECT_EQ(r.values.at("X"), SolverValue::integer(4));  // the simple solver: first value

  engine->registerSolver("pick", std::make_shared<CspEngineSolver>());
  steps(2);
  r = asker.get();
  ASSERT_TRUE(r.found) << r.error;
  EXPECT_EQ(r.values.at("X").kind(), SolverValue::Kind::Real);  // the CSP solver now
  EXPECT_NEAR(*r.number("X"), 4.0, 1e-5);                       // seeded with the previous answer
}

// Three agents in plan Spread, X and Y quantified over its agents: a CspConstraint keeps every
// two at least 4 apart inside [0, 10]^2; each agent's answer has everyone's position.
TEST(CspThroughTheEngine, ThreeAgentsChoosePositionsAtLeastDApart) {
  constexpr double kDistance = 4.0;
  PlanSet plans;
  plans.behaviour(600, "Place", 10);
  auto& master = plans.plan(
      100, "Spread", true, nullptr,
      constraint(
          150, "Apart", "DefaultPlugin", "", {},
          json::array(
              {{{"id", 151}, {"quantifierType", "all"}, {"scope", 100}, {"sorts", {"X", "Y"}}}})));
  master["variables"] = json::array();
  plans.ep(100, 101, 110, kTaskT, 0, 10);
  plans.state(100, 110, "S", "State", {600});
  auto model = plans.load();
  ASSERT_NE(model, nullptr);

  auto apart = [] {
    return std::make_shared<CspConstraint>([](CspBuilder& b, const ConstraintPart& part) {
      const auto& agents = part.quantified.at(0).agents;
      for (const auto& a : agents) {
        b.domain(a.sorts[0], {0.0, 10.0});
        b.domain(a.sorts[1], {0.0, 10.0});
      }
      for (std::size_t i = 0; i < agents.size(); ++i) {
        for (std::size_t j = i + 1; j < agents.size(); ++j) {
          const auto dx = b.term(agents[i].sorts[0]) - b.term(agents[j].sorts[0]);
          const auto dy = b.term(agents[i].sorts[1]) - b.term(agents[j].sorts[1]);
          b.require(dx * dx + dy * dy >= kDistance * kDistance);
        }
      }
    });
  };
  std::map<AgentId, std::unique_ptr<Asker>> askers;
  std::vector<std::unique_ptr<ImplementationRegistry>> registries;
  TeamHarness harness(*model, ImplementationRegistry::withStandardLibrary(), 7);
  auto solver = std::make_shared<CspEngineSolver>();
  for (int i = 1; i <= 3; ++i) {
    auto& asker = askers[AgentId(i)];
    asker = std::make_unique<Asker>();
    asker->solver = "csp";
    asker->variables = {"X", "Y"};
    auto registry =
        std::make_unique<ImplementationRegistry>(ImplementationRegistry::withStandardLibrary());
    registry->addBehaviour("Place",
                           [a = asker.get()] { return std::make_unique<AskingBehaviour>(*a); });
    registry->addConstraint("Apart", apart);
    EngineOptions o;
    o.agent = AgentId(i);
    o.masterPlan = "Spread";
    o.defaultCondition = "AlwaysTrue";
    harness.add(AgentId(i), o, *model, *registry).registerSolver("csp", solver);
    registries.push_back(std::move(registry));
  }
  ASSERT_TRUE(harness.runUntil(
      [&] {
        for (auto& [id, a] : askers) {
          const auto r = a->get();
          if (!r.found || r.agentValues.count("X") == 0 || r.agentValues.at("X").size() != 3) {
            return false;
          }
        }
        return true;
      },
      5s));
  for (auto& [id, a] : askers) {
    const auto r = a->get();
    const auto& xs = r.agentValues.at("X");
    const auto& ys = r.agentValues.at("Y");
    ASSERT_EQ(ys.size(), 3U);
    EXPECT_EQ(r.values.at("X"), xs.at(id));  // its own copy
    for (const auto& [i, xi] : xs) {
      EXPECT_GE(*xi.number(), 0.0);
      EXPECT_LE(*xi.number(), 10.0);
      for (const auto& [j, xj] : xs) {
        if (i < j) {
          const double d =
              std::hypot(*xi.number() - *xj.number(), *ys.at(i).number() - *ys.at(j).number());
          EXPECT_GE(d, kDistance - 1e-6) << "agents " << i << " and " << j;
        }
      }
    }
  }
}

// Consensus (thesis §6.2): three agents with differently seeded CSP solvers first find different
// values for the free variable X; with every teammate's shared value as a seed (the biggest
// cluster, the lowest agent id among equals) they settle on one value.
TEST(CspThroughTheEngine, TeammatesSettleOnOneValueThroughSharedSeeds) {
  PlanSet plans;
  plans.behaviour(600, "Ask", 10);
  auto& meet = plans.plan(100, "Meet", true, nullptr,
                          constraint(150, "Where", "CSP", "X in [0, 10]; X * X >= 4", {1001}));
  meet["variables"] = {{{"id", 1001}, {"name", "X"}, {"variableType", "double"}}};
  plans.ep(100, 101, 110, kTaskT, 0, 10);
  plans.state(100, 110, "S", "State", {600});
  auto model = plans.load();
  ASSERT_NE(model, nullptr);

  std::map<AgentId, std::unique_ptr<Asker>> askers;
  std::vector<std::unique_ptr<ImplementationRegistry>> registries;
  std::map<AgentId, std::vector<double>> answers;  // every distinct answer of each agent
  TeamHarness harness(*model, ImplementationRegistry::withStandardLibrary(), 11);
  for (int i = 1; i <= 3; ++i) {
    auto& asker = askers[AgentId(i)];
    asker = std::make_unique<Asker>();
    asker->solver = "csp";
    asker->variables = {"X"};
    auto registry =
        std::make_unique<ImplementationRegistry>(ImplementationRegistry::withStandardLibrary());
    registry->addBehaviour("Ask",
                           [a = asker.get()] { return std::make_unique<AskingBehaviour>(*a); });
    solvers::csp::CspEngineOptions options;
    options.csp.seed = static_cast<std::uint64_t>(100 + i);
    EngineOptions o;
    o.agent = AgentId(i);
    o.masterPlan = "Meet";
    o.defaultCondition = "AlwaysTrue";
    harness.add(AgentId(i), o, *model, *registry)
        .registerSolver("csp", std::make_shared<CspEngineSolver>(options));
    registries.push_back(std::move(registry));
  }
  const auto agreed = [&] {
    std::optional<double> first;
    for (auto& [id, a] : askers) {
      const auto r = a->get();
      if (!r.found) {
        return false;
      }
      auto& seen = answers[id];
      if (seen.empty() || seen.back() != *r.number("X")) {
        seen.push_back(*r.number("X"));
      }
      if (first && std::abs(*first - *r.number("X")) > 1e-9) {
        return false;
      }
      first = r.number("X");
    }
    return true;
  };
  ASSERT_TRUE(harness.runUntil(agreed, 10s));
  // They did not start out agreeing: the agreed value is agent 1's first answer.
  const double value = *askers.at(AgentId(1))->get().number("X");
  EXPECT_GE(value, 2.0);
  EXPECT_NE(answers.at(AgentId(2)).front(), answers.at(AgentId(1)).front());
  EXPECT_NEAR(answers.at(AgentId(1)).front(), value, 1e-9);
}

}  // namespace
}  // namespace knowteam::engine::testing
