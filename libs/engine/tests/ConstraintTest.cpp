// General ALICA (thesis §3.2): variables, bindings through states and plantypes, constraint
// stores of the running plans, agent-quantified variables, and the general solver interface
// (§6.2) with solvers registered at runtime. The solvers here are the test's own implementations
// of the interface: what they see is what the engine composed.
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>

#include "AskingBehaviour.hpp"
#include "EngineFixture.hpp"
#include "PlanSet.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/engine/team/TeamHarness.hpp"

namespace knowteam::engine::testing {
namespace {

using namespace std::chrono_literals;

// Records every problem it is given and answers with one value per variable: a symbol made of
// `prefix` and the variable's index (or the number of the agent for an agent variable).
class RecordingSolver : public Solver {
 public:
  explicit RecordingSolver(std::string prefix = "v") : prefix_(std::move(prefix)) {}
  bool existsSolution(const ConstraintProblem& problem) override {
    record(problem);
    return !problem.parts.empty();
  }
  Solution getSolution(const ConstraintProblem& problem) override {
    record(problem);
    Solution s;
    s.found = true;
    for (const auto& v : problem.variables) {
      const auto& d = v->description();
      s.values.push_back(d.agent ? SolverValue::integer(static_cast<std::int64_t>(d.agent->value()))
                                 : SolverValue::symbol(prefix_ + std::to_string(d.index)));
    }
    return s;
  }
  ConstraintProblem last() {
    std::lock_guard lock(mutex_);
    return last_;
  }
  std::vector<std::string> lastTexts() {
    std::vector<std::string> out;
    for (const auto& p : last().parts) {
      out.push_back(p.condition->conditionString);
    }
    return out;
  }
  int calls() {
    std::lock_guard lock(mutex_);
    return calls_;
  }

 private:
  void record(const ConstraintProblem& problem) {
    std::lock_guard lock(mutex_);
    last_.self = problem.self;
    last_.parts = problem.parts;
    last_.variables = problem.variables;
    last_.queried = problem.queried;
    last_.teamValues = problem.teamValues;
    last_.previous = problem.previous;
    ++calls_;
  }
  std::string prefix_;
  std::mutex mutex_;
  ConstraintProblem last_;
  int calls_ = 0;
};

json variable(long id, const std::string& name) {
  return {{"id", id}, {"name", name}, {"variableType", "object"}};
}
json binding(long id, long var, long subPlan, long subVar) {
  return {{"id", id}, {"variable", var}, {"subPlan", subPlan}, {"subVariable", subVar}};
}
// A condition whose constraint is `text` for the test's formalism, over `variables`.
json constraint(long id, const std::string& name, const std::string& text,
                std::vector<long> variables, json quantifiers = json::array()) {
  return {{"id", id},
          {"name", name},
          {"conditionString", text},
          {"pluginName", "Test"},
          {"variables", variables},
          {"quantifiers", quantifiers}};
}

// Thesis Figure 3.10. CleanUp (XCleanUp; runtime "object(XCleanUp)") -> state Z1 runs the
// Transport plantype (XTransport, bound to XCleanUp) and, beside it, Observe (XObserve, bound to
// XCleanUp; runtime "observed(XObserve)": a sibling branch). Transport's plans: TransportHeavy
// (XHeavy; runtime "hasHandle(XHeavy)") and TransportLight (precondition AlwaysFalse, so the
// heavy one runs). TransportHeavy: H0 -> H1 through a transition whose precondition constrains
// "near(XHeavy)"; H1 runs Grab (XGrab, bound to XHeavy; precondition "reachable(XGrab)").
class Figure310 : public EngineFixture {
 protected:
  void SetUp() override {
    plans.behaviour(600, "Grab", 10, constraint(6050, "GrabPre", "reachable(XGrab)", {6001}));
    plans.behaviourJson(600)["variables"] = {variable(6001, "XGrab")};
    plans.behaviour(700, "Watch", 10);
    plans.behaviour(710, "Wait", 10);

    auto& clean = plans.plan(100, "CleanUp", true, nullptr,
                             constraint(1050, "InHouse", "object(XCleanUp)", {1001}));
    clean["variables"] = {variable(1001, "XCleanUp")};
    plans.ep(100, 101, 110);
    plans.state(100, 110, "Z1", "State", {300, 500});
    plans.stateJson(100, 110)["variableBindings"] = {binding(120, 1001, 300, 3001),
                                                     binding(121, 1001, 500, 5001)};

    plans.planType(300, "Transport", {400, 450});
    plans.planTypeJson(300)["variables"] = {variable(3001, "XTransport")};
    plans.planTypeJson(300)["variableBindings"] = {binding(320, 3001, 400, 4001),
                                                   binding(321, 3001, 450, 4501)};

    auto& heavy = plans.plan(400, "TransportHeavy", false, nullptr,
                             constraint(4050, "HasHandle", "hasHandle(XHeavy)", {4001}));
    heavy["variables"] = {variable(4001, "XHeavy")};
    plans.ep(400, 401, 410);
    plans.state(400, 410, "H0", "State", {710});
    plans.state(400, 411, "H1", "State", {600});
    plans.stateJson(400, 411)["variableBindings"] = {binding(420, 4001, 600, 6001)};
    heavy["transitions"].push_back(
        {{"id", 430},
         {"inState", 410},
         {"outState", 411},
         {"condition", kIsSet},
         {"preCondition", constraint(4060, "Near", "near(XHeavy)", {4001})},
         {"synchronisation", nullptr},
         {"keyMapping",
          {{"input", json::array({{{"childKey", "key"}, {"parentKey", nullptr}, {"value", "go"}}})},
           {"output", json::array()}}}});

    auto& light = plans.plan(450, "TransportLight", false, {{"id", 4551}, {"name", "AlwaysFalse"}});
    light["variables"] = {variable(4501, "XLight")};
    plans.ep(450, 451, 460);
    plans.state(450, 460, "L0", "State", {710});

    auto& observe = plans.plan(500, "Observe", false, nullptr,
                               constraint(5050, "Observed", "observed(XObserve)", {5001}));
    observe["variables"] = {variable(5001, "XObserve")};
    plans.ep(500, 501, 510);
    plans.state(500, 510, "O0", "State", {700});

    registry.addBehaviour("Grab", [this] { return std::make_unique<AskingBehaviour>(grab); });
    registry.addBehaviour("Watch", [this] { return std::make_unique<AskingBehaviour>(watch); });
    registry.addBehaviour("Wait", [this] { return std::make_unique<AskingBehaviour>(idle); });
  }
  void start(BehaviourThreading threading = BehaviourThreading::Inline) {
    EngineOptions o;
    o.threading = threading;
    o.masterPlan = "CleanUp";
    o.defaultCondition = "AlwaysTrue";  // the constraints' guards hold
    EngineFixture::start(o);
    if (go) {
      engine->world().set("go", true);  // H0 -> H1
    }
  }
  void startWith(std::shared_ptr<Solver> solver) {
    start();
    engine->registerSolver("test", std::move(solver));
    engine->registerSolver("sibling", sibling);
  }
  std::shared_ptr<RecordingSolver> sibling = std::make_shared<RecordingSolver>();
  bool go = true;
  Asker grab{"test", {"XGrab"}};
  Asker watch{"sibling", {"XObserve"}};
  Asker idle{"none", {}};
};

TEST_F(Figure310, TheQueryOfGrabCollectsItsPathAndNothingFromTheSiblingBranch) {
  auto solver = std::make_shared<RecordingSolver>();
  startWith(solver);
  steps(4);
  ASSERT_GT(grab.answered, 0) << log();
  const auto result = grab.get();
  ASSERT_TRUE(result.found) << result.error;
  // Grab's precondition, the transition it came through, TransportHeavy and CleanUp; Observe's
  // constraint binds the same XCleanUp but lies in a sibling branch.
  EXPECT_EQ(solver->lastTexts(), (std::vector<std::string>{"reachable(XGrab)", "hasHandle(XHeavy)",
                                                           "near(XHeavy)", "object(XCleanUp)"}));
  EXPECT_EQ(result.constraintParts, 4u);
  // One variable: XGrab, XHeavy, XTransport and XCleanUp are bound into one, named by the top.
  const auto problem = solver->last();
  ASSERT_EQ(problem.variables.size(), 1u);
  const auto& d = problem.variables[0]->description();
  EXPECT_EQ(d.name, "XCleanUp");
  std::vector<std::string> aliases;
  for (const auto* v : d.aliases) {
    aliases.push_back(v->name);
  }
  EXPECT_EQ(aliases, (std::vector<std::string>{"XCleanUp", "XTransport", "XHeavy", "XGrab"}));
  for (const auto& part : problem.parts) {
    ASSERT_EQ(part.variables.size(), 1u);
    EXPECT_EQ(part.variables[0], problem.variables[0].get());  // each by its own name
  }
  EXPECT_EQ(problem.parts[0].names.count("XGrab"), 1u);
  EXPECT_EQ(problem.parts[3].names.count("XCleanUp"), 1u);
  EXPECT_EQ(problem.parts[1].planPath, "CleanUp/TransportHeavy");
  EXPECT_EQ(result.symbol("XGrab"), "v0");
}

TEST_F(Figure310, TheSiblingsQuerySeesCleanUpButNotTransport) {
  auto solver = std::make_shared<RecordingSolver>();
  startWith(solver);
  steps(4);
  ASSERT_GT(watch.answered, 0) << log();
  ASSERT_TRUE(watch.get().found) << watch.get().error;
  EXPECT_EQ(sibling->lastTexts(),
            (std::vector<std::string>{"observed(XObserve)", "object(XCleanUp)"}));
}

TEST_F(Figure310, ATransitionsConstraintIsActiveOnlyOnceItWasPassed) {
  // Before the transition, H0's Wait does not see near(XHeavy); Grab, after it, does.
  go = false;
  Asker wait{"test", {"XHeavy"}};
  registry.addBehaviour("Wait", [&wait] { return std::make_unique<AskingBehaviour>(wait); });
  auto solver = std::make_shared<RecordingSolver>();
  startWith(solver);
  for (int i = 0; i < 10 && wait.answered == 0; ++i) {
    engine->step();  // H0 is entered and Wait asks; the transition is taken in a later iteration
  }
  ASSERT_GT(wait.answered, 0) << log();
  EXPECT_EQ(solver->lastTexts(),
            (std::vector<std::string>{"hasHandle(XHeavy)", "object(XCleanUp)"}));
  EXPECT_EQ(grab.answered, 0);
  engine->world().set("go", true);
  for (int i = 0; i < 10 && grab.answered == 0; ++i) {
    engine->step();
  }
  ASSERT_GT(grab.answered, 0) << log();
  EXPECT_EQ(solver->lastTexts(), (std::vector<std::string>{"reachable(XGrab)", "hasHandle(XHeavy)",
                                                           "near(XHeavy)", "object(XCleanUp)"}));
}

TEST_F(Figure310, ErrorsAreAnswersAndChangeNothing) {
  auto solver = std::make_shared<RecordingSolver>();
  start();
  // No solver under that name yet.
  steps(3);
  ASSERT_GT(grab.answered, 0);
  EXPECT_FALSE(grab.get().found);
  EXPECT_NE(grab.get().error.find("no solver 'test'"), std::string::npos) << grab.get().error;
  engine->registerSolver("test", solver);
  // An unknown variable.
  grab.variables = {"XNowhere"};
  steps(1);
  EXPECT_NE(grab.get().error.find("no variable 'XNowhere'"), std::string::npos) << grab.get().error;
  // A solver that cannot read a constraint: its message comes back; the engine runs on.
  class Refusing : public Solver {
   public:
    bool existsSolution(const ConstraintProblem&) override { return false; }
    Solution getSolution(const ConstraintProblem& p) override {
      throw InputError("cannot read the constraint of " + p.parts.at(0).origin);
    }
  };
  engine->registerSolver("test", std::make_shared<Refusing>());
  grab.variables = {"XGrab"};
  steps(1);
  EXPECT_FALSE(grab.get().found);
  EXPECT_NE(grab.get().error.find("precondition condition 'GrabPre' (6050) of Grab"),
            std::string::npos)
      << grab.get().error;
  EXPECT_EQ(root().children.size(), 2u);  // still running both branches
}

TEST_F(Figure310, ASolverIsSwappedAtRuntimeWithoutTouchingTheEngine) {
  watch.solver = "none";  // only Grab's answers are kept for XCleanUp's binding class
  auto first = std::make_shared<RecordingSolver>("first");
  auto second = std::make_shared<RecordingSolver>("second");
  startWith(first);
  steps(4);
  EXPECT_EQ(grab.get().symbol("XGrab"), "first0");
  engine->registerSolver("test", second);
  steps(1);
  EXPECT_EQ(grab.get().symbol("XGrab"), "second0");
  EXPECT_GT(second->calls(), 0);
  // The previous answer is the next problem's seed.
  EXPECT_EQ(second->last().previous.at(0), SolverValue::symbol("first0"));
}

// Behaviours on their own threads compose between the engine's iterations; stopping them (here:
// destroying the engine) while they ask never blocks.
TEST_F(Figure310, BehavioursOnTheirOwnThreadsAskBetweenIterations) {
  auto solver = std::make_shared<RecordingSolver>();
  start(BehaviourThreading::Threads);
  engine->registerSolver("test", solver);
  engine->registerSolver("sibling", sibling);
  for (int i = 0; i < 2000 && (grab.answered == 0 || watch.answered == 0); ++i) {
    engine->step();
    clock.advance(10ms);  // the behaviours run at 10 Hz on the simulated clock
    std::this_thread::yield();
  }
  ASSERT_GT(grab.answered, 0) << log();
  ASSERT_TRUE(grab.get().found) << grab.get().error;
  EXPECT_EQ(grab.get().constraintParts, 4u);
  for (int i = 0; i < 20; ++i) {  // more iterations while they keep asking
    engine->step();
    clock.advance(10ms);
  }
  engine.reset();
  SUCCEED();
}

// A C++ constraint (the Default plugin's code) travels to the solver in the part.
struct Near : Constraint {
  double distance = 2.0;
};

TEST_F(Figure310, ACppConstraintReachesTheSolver) {
  registry.addConstraint("GrabPre", [] { return std::make_shared<Near>(); });
  auto solver = std::make_shared<RecordingSolver>();
  startWith(solver);
  steps(4);
  const auto problem = solver->last();
  ASSERT_FALSE(problem.parts.empty());
  const auto* near = dynamic_cast<const Near*>(problem.parts[0].code.get());
  ASSERT_NE(near, nullptr);
  EXPECT_EQ(near->distance, 2.0);
}

// Agent-quantified variables: Spread quantifies XPos over every agent in the plan; three agents
// each get their own copy, and each agent's query returns its own and everyone's.
TEST(QuantifiedVariables, OneValuePerAgentInTheScope) {
  PlanSet plans;
  plans.behaviour(600, "Place", 10);
  auto& master = plans.plan(
      100, "Spread", true, nullptr,
      constraint(
          150, "ApartPairwise", "apart(XPos)", {},
          json::array(
              {{{"id", 151}, {"quantifierType", "all"}, {"scope", 100}, {"sorts", {"XPos"}}}})));
  master["variables"] = json::array();
  plans.ep(100, 101, 110, kTaskT, 0, 10);
  plans.state(100, 110, "S", "State", {600});
  auto model = plans.load();
  ASSERT_NE(model, nullptr);

  std::map<AgentId, std::unique_ptr<Asker>> askers;
  for (int i = 1; i <= 3; ++i) {
    askers[AgentId(i)] = std::make_unique<Asker>();
    askers[AgentId(i)]->solver = "test";
    askers[AgentId(i)]->variables = {"XPos"};
  }
  // One registry per agent: each agent's behaviour writes to its own asker.
  std::vector<std::unique_ptr<ImplementationRegistry>> registries;
  TeamHarness harness(*model, ImplementationRegistry::withStandardLibrary(), 7);
  auto solver = std::make_shared<RecordingSolver>();
  for (int i = 1; i <= 3; ++i) {
    auto registry =
        std::make_unique<ImplementationRegistry>(ImplementationRegistry::withStandardLibrary());
    auto* asker = askers[AgentId(i)].get();
    registry->addBehaviour("Place", [asker] { return std::make_unique<AskingBehaviour>(*asker); });
    EngineOptions o;
    o.agent = AgentId(i);
    o.masterPlan = "Spread";
    o.defaultCondition = "AlwaysTrue";
    auto& engine = harness.add(AgentId(i), o, *model, *registry);
    engine.registerSolver("test", solver);
    registries.push_back(std::move(registry));
  }
  ASSERT_TRUE(harness.runUntil(
      [&] {
        for (auto& [id, a] : askers) {
          if (a->get().agentValues["XPos"].size() != 3) {
            return false;
          }
        }
        return true;
      },
      5s));
  for (auto& [id, a] : askers) {
    const auto r = a->get();
    ASSERT_TRUE(r.found) << r.error;
    EXPECT_EQ(r.values.at("XPos"), SolverValue::integer(static_cast<std::int64_t>(id.value())));
    EXPECT_EQ(r.agentValues.at("XPos").size(), 3u);
  }
  // The part carries every agent's copy, in agent order.
  const auto problem = solver->last();
  ASSERT_EQ(problem.parts.size(), 1u);
  ASSERT_EQ(problem.parts[0].quantified.size(), 1u);
  const auto& agents = problem.parts[0].quantified[0].agents;
  ASSERT_EQ(agents.size(), 3u);
  EXPECT_EQ(agents[0].agent, AgentId(1));
  EXPECT_EQ(agents[2].sorts[0]->description().name, "XPos@3");
}

// Results are shared with the team (SolverResult): a teammate's next problem carries them.
TEST(SharedSolverResults, ATeammatesValuesReachTheNextProblem) {
  PlanSet plans;
  plans.behaviour(600, "Ask", 10);
  auto& master =
      plans.plan(100, "Meet", true, nullptr, constraint(150, "Where", "place(X)", {1001}));
  master["variables"] = {variable(1001, "X")};
  plans.ep(100, 101, 110, kTaskT, 0, 10);
  plans.state(100, 110, "S", "State", {600});
  auto model = plans.load();
  ASSERT_NE(model, nullptr);

  Asker one{"test", {"X"}};
  Asker two{"test", {"X"}};
  auto r1 = ImplementationRegistry::withStandardLibrary();
  r1.addBehaviour("Ask", [&] { return std::make_unique<AskingBehaviour>(one); });
  auto r2 = ImplementationRegistry::withStandardLibrary();
  r2.addBehaviour("Ask", [&] { return std::make_unique<AskingBehaviour>(two); });
  TeamHarness harness(*model, ImplementationRegistry::withStandardLibrary(), 3);
  auto s1 = std::make_shared<RecordingSolver>("one");
  auto s2 = std::make_shared<RecordingSolver>("two");
  EngineOptions o;
  o.masterPlan = "Meet";
  o.defaultCondition = "AlwaysTrue";
  o.agent = AgentId(1);
  harness.add(AgentId(1), o, *model, r1).registerSolver("test", s1);
  o.agent = AgentId(2);
  harness.add(AgentId(2), o, *model, r2).registerSolver("test", s2);
  ASSERT_TRUE(harness.runUntil(
      [&] {
        const auto p = s2->last();
        const auto it = p.teamValues.find(0);
        return it != p.teamValues.end() && !it->second.empty();
      },
      5s));
  const auto values = s2->last().teamValues.at(0);
  ASSERT_EQ(values.size(), 1u);
  EXPECT_EQ(values[0].agent, AgentId(1));
  EXPECT_EQ(values[0].value, SolverValue::symbol("one0"));
}

}  // namespace
}  // namespace knowteam::engine::testing
