// End to end: an engine with the ASP solver registered answers a behaviour's query from the
// composed constraints of CleanUp, the Transport plantype and TransportHeavy (thesis Figure 3.10),
// with the plans' ASP conditions bound to AspConditions on the same knowledge base.
#include <gtest/gtest.h>

#include <set>

#include "PlanSet.hpp"
#include "TransportWorld.hpp"
#include "knowteam/core/SimulatedClock.hpp"
#include "knowteam/engine/runtime/Engine.hpp"
#include "knowteam/solvers/asp/AspCondition.hpp"
#include "knowteam/solvers/asp/AspSolver.hpp"

using namespace knowteam;
using namespace knowteam::engine;
using namespace std::chrono_literals;
using engine::testing::json;
using engine::testing::PlanSet;

namespace {

// Asks for XHeavy at every run and keeps the answers.
class Pick final : public Behaviour {
 public:
  explicit Pick(std::vector<QueryResult>* answers) : answers_(answers) {}
  void run(BehaviourContext& context) override {
    answers_->push_back(context.solve({"asp", {"XHeavy"}}));
  }

 private:
  std::vector<QueryResult>* answers_;
};

json aspCondition(long id, const std::string& name, const std::string& text, long variable) {
  return {{"id", id},
          {"name", name},
          {"conditionString", text},
          {"pluginName", "ASP"},
          {"variables", json::array({variable})}};
}

struct AspEngineTest : ::testing::Test {
  // CleanUp (X, "object(X)") -> state Carry: plantype Transport (Y), X bound to Y -> plan
  // TransportHeavy (XHeavy, "hasHandle(XHeavy)"), Y bound to XHeavy -> behaviour Pick.
  void SetUp() override {
    solvers::asp::testing::loadTransportWorld(kb);
    auto& cleanUp = plans.plan(1000, "CleanUp", true, nullptr,
                               aspCondition(1002, "Objects", "object(X)", 1001));
    cleanUp["variables"] = json::array({{{"id", 1001}, {"name", "X"}}});
    plans.ep(1000, 1010, 1020);
    plans.state(1000, 1020, "Carry", "State", {3000});
    plans.stateJson(1000, 1020)["variableBindings"] =
        json::array({{{"id", 1030}, {"variable", 1001}, {"subPlan", 3000}, {"subVariable", 3001}}});

    plans.planType(3000, "Transport", {2000});
    plans.planTypeJson(3000)["variables"] = json::array({{{"id", 3001}, {"name", "Y"}}});
    plans.planTypeJson(3000)["variableBindings"] =
        json::array({{{"id", 3010}, {"variable", 3001}, {"subPlan", 2000}, {"subVariable", 2001}}});

    auto& heavy = plans.plan(2000, "TransportHeavy", false, nullptr,
                             aspCondition(2002, "HasHandle", "hasHandle(XHeavy)", 2001));
    heavy["variables"] = json::array({{{"id", 2001}, {"name", "XHeavy"}}});
    plans.ep(2000, 2010, 2020);
    plans.state(2000, 2020, "Lift", "State", {5000});
    plans.behaviour(5000, "Pick", 10);
    registry.addBehaviour("Pick", [this] { return std::make_unique<Pick>(&answers); });

    model = plans.load();
    ASSERT_NE(model, nullptr);
    solvers::asp::registerAspConditions(registry, *model, kb);
    EngineOptions options;
    options.masterPlan = "CleanUp";
    engine = std::make_unique<Engine>(*model, registry, clock, options);
    engine->registerSolver("asp", std::make_shared<solvers::asp::AspSolver>(kb));
    kb.solve();  // the conditions answer from the first solve after they are registered
  }

  void step() {
    engine->step();
    clock.advance(100ms);
  }

  kb::KnowledgeBase kb;
  PlanSet plans;
  std::unique_ptr<model::Model> model;
  SimulatedClock clock;
  ImplementationRegistry registry = ImplementationRegistry::withStandardLibrary();
  std::unique_ptr<Engine> engine;
  std::vector<QueryResult> answers;
};

}  // namespace

TEST_F(AspEngineTest, BehaviourGetsOnlyObjectsWithAHandle) {
  for (int i = 0; i < 5 && answers.empty(); ++i) {
    step();
  }
  ASSERT_FALSE(answers.empty());
  const auto& first = answers.back();
  ASSERT_TRUE(first.found) << first.error;
  EXPECT_EQ(first.constraintParts, 2u);  // CleanUp's and TransportHeavy's runtime conditions
  const std::set<std::string> withHandle{"cup", "box", "vase"};
  EXPECT_TRUE(withHandle.contains(first.symbol("XHeavy").value_or("?")))
      << first.symbol("XHeavy").value_or("?");

  // Only the vase keeps its handle: the next run's answer follows the knowledge base.
  solvers::asp::testing::setHandle(kb, "cup", false);
  solvers::asp::testing::setHandle(kb, "box", false);
  kb.solve();
  const auto before = answers.size();
  for (int i = 0; i < 5 && answers.size() == before; ++i) {
    step();
  }
  ASSERT_GT(answers.size(), before);
  ASSERT_TRUE(answers.back().found) << answers.back().error;
  EXPECT_EQ(answers.back().symbol("XHeavy"), "vase");
  // The two AspConditions and the solver's one query, kept off for the next run.
  EXPECT_EQ(kb.registeredQueries().size(), 3u);
}
