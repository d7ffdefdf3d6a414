// One test or more per rule of thesis §3.4.2, on small hand-made plans.
#include "EngineFixture.hpp"

namespace knowteam::engine::testing {
namespace {

using nlohmann::json;

// Master: Start(behaviour B) --IsSet go--> Done(success).
class SimplePlan : public EngineFixture {
 protected:
  void build(const std::string& behaviour, int frequency = 0, json pre = nullptr,
             json runtime = nullptr) {
    plans.plan(1000, "Master", true);
    plans.ep(1000, 3000, 2000);
    plans.state(1000, 2000, "Start", "State", {5000});
    plans.state(1000, 2001, "Done", "Success");
    plans.transition(1000, 4000, 2000, 2001, kIsSet,
                     json::array({{{"childKey", "key"}, {"parentKey", nullptr}, {"value", "go"}}}));
    plans.behaviour(5000, behaviour, frequency, pre, runtime);
  }
};

TEST_F(SimplePlan, InitAllocatesTheMasterPlanAndStartsTheBehaviour) {
  build("Idle", 10);
  start();
  steps(1);
  const auto r = rules();
  ASSERT_GE(r.size(), 4u) << log();
  EXPECT_EQ(r[0], Rule::Init);
  EXPECT_EQ(r[1], Rule::RoleAlloc);
  EXPECT_EQ(r[2], Rule::Alloc);  // the master plan's task
  EXPECT_EQ(r[3], Rule::Alloc);  // the state's behaviour
  const auto& tree = root();
  EXPECT_EQ(tree.name, "Master");
  EXPECT_EQ(tree.stateName, "Start");
  EXPECT_EQ(tree.task, "T");
  ASSERT_EQ(tree.children.size(), 1u);
  EXPECT_EQ(tree.children[0].name, "Idle");
  EXPECT_EQ(tree.children[0].status, PlanStatus::Running);
}

TEST_F(SimplePlan, BSuccessStopsASucceededBehaviour) {
  build("Succeed");
  start();
  steps(2);
  ASSERT_TRUE(find(Rule::BSuccess, "Succeed succeeded")) << log();
  EXPECT_EQ(root().children[0].status, PlanStatus::Success);
  EXPECT_FALSE(applied(Rule::Trans));
}

TEST_F(SimplePlan, TransAndTSuccessWhenTheConditionHolds) {
  build("Idle");
  start();
  steps(3);
  EXPECT_FALSE(applied(Rule::Trans));
  engine->world().set("go", true);
  steps(1);
  ASSERT_TRUE(find(Rule::Trans, "Start -> Done")) << log();
  ASSERT_TRUE(find(Rule::TSuccess, "task T succeeded")) << log();
  EXPECT_EQ(root().stateName, "Done");
  EXPECT_TRUE(root().children.empty());
}

TEST_F(SimplePlan, APreconditionKeepsABehaviourFromStarting) {
  build("Succeed", 0, isSet(6000, "ready"));
  start();
  steps(5);
  EXPECT_EQ(root().children[0].status, PlanStatus::Waiting) << log();
  EXPECT_FALSE(applied(Rule::BSuccess));
  engine->world().set("ready", true);
  steps(2);
  EXPECT_TRUE(find(Rule::Alloc, "start behaviour Succeed")) << log();
  EXPECT_TRUE(applied(Rule::BSuccess));
}

TEST_F(SimplePlan, AFalseRuntimeConditionAbortsTheBehaviour) {
  build("Idle", 10, nullptr, isSet(6001, "ok"));
  start();
  engine->world().set("ok", true);
  steps(3);
  EXPECT_FALSE(applied(Rule::BAbort));
  engine->world().erase("ok");
  steps(1);
  ASSERT_TRUE(find(Rule::BAbort, "runtime condition IsSet of Idle does not hold")) << log();
}

TEST_F(SimplePlan, BAbortAndBRedoRestartAFailingBehaviour) {
  build("Fail");
  EngineOptions options;
  options.behaviourRetries = 2;
  start(options);
  steps(3);
  EXPECT_GE(count(Rule::BAbort), 2u) << log();
  EXPECT_TRUE(find(Rule::BRedo, "restart behaviour Fail (fail count 1)")) << log();
  EXPECT_TRUE(find(Rule::BRedo, "restart behaviour Fail (fail count 2)")) << log();
}

TEST_F(SimplePlan, BPropHandsTheFailureToThePlan) {
  build("Fail");
  EngineOptions options;
  options.behaviourRetries = 0;
  start(options);
  steps(3);
  ASSERT_TRUE(find(Rule::BProp, "goes up to Master")) << log();
  // The master plan has no parent: the failure ends in PTopFail and a fresh start.
  EXPECT_TRUE(applied(Rule::PTopFail)) << log();
  EXPECT_GE(count(Rule::Init), 2u);
}

TEST_F(SimplePlan, BehaviourParametersComeFromTheConfiguration) {
  plans.plan(1000, "Master", true);
  plans.ep(1000, 3000, 2000);
  plans.state(1000, 2000, "Start", "State", {5000}, json{{"seconds", 0.5}});
  plans.state(1000, 2001, "Done", "Success");
  plans.transition(1000, 4000, 2000, 2001, kAnyChildSuccess);
  plans.behaviour(5000, "RunFor", 10);
  start();
  steps(3);  // 0.2 s of simulated time
  EXPECT_FALSE(applied(Rule::Trans)) << log();
  EXPECT_EQ(root().children[0].parameters["seconds"], 0.5);
  steps(5);
  EXPECT_TRUE(find(Rule::Trans, "Start -> Done")) << log();
}

// Master: S(plan Sub) ; Sub: A --AnyChildFailure--> F(failure) ; A uses Fail.
class FailingSubPlan : public EngineFixture {
 protected:
  void SetUp() override {
    plans.plan(1000, "Master", true);
    plans.ep(1000, 3000, 2000);
    plans.state(1000, 2000, "S", "State", {1001});
    plans.plan(1001, "Sub");
    plans.ep(1001, 3001, 2010);
    plans.state(1001, 2010, "A", "State", {5000});
    plans.behaviour(5000, "Fail");
  }
};

TEST_F(FailingSubPlan, RepairEscalatesBRedoBPropPRedoPReplacePPropPTopFail) {
  start();
  steps(40);
  const std::vector<Rule> order = {Rule::BRedo,    Rule::BProp, Rule::PRedo,
                                   Rule::PReplace, Rule::PProp, Rule::PTopFail};
  const auto r = rules();
  auto it = r.begin();
  for (const auto rule : order) {
    it = std::find(it, r.end(), rule);
    ASSERT_NE(it, r.end()) << "missing " << toString(rule) << " in order\n" << log();
  }
  // The first PReplace happens at fail count 2, the first PProp at 3 (one redo, one replace).
  EXPECT_TRUE(find(Rule::PRedo, "fail count 1")) << log();
  EXPECT_TRUE(find(Rule::PReplace, "fail count 2")) << log();
  EXPECT_TRUE(find(Rule::PProp, "its fail count 1")) << log();
}

// Thesis §3.4.2: PRedo comes before PAbort. The first time the agent reaches a failure state it
// restarts its task without aborting the plan; the next time PAbort aborts and PReplace follows.
TEST_F(FailingSubPlan, PRedoOnAFailureStateBeforePAbort) {
  plans.state(1001, 2011, "F", "Failure");
  plans.transition(1001, 4010, 2010, 2011, kAnyChildFailure);
  EngineOptions options;
  options.behaviourRetries = 0;
  start(options);
  steps(12);
  ASSERT_TRUE(find(Rule::Trans, "A -> F")) << log();
  const auto redo =
      find(Rule::PRedo, "reached failure state F: restart task T in A (fail count 1)");
  ASSERT_TRUE(redo) << log();
  const auto abort = find(Rule::PAbort, "reached failure state F");
  ASSERT_TRUE(abort) << log();
  EXPECT_GT(abort->iteration, redo->iteration) << log();
  EXPECT_TRUE(find(Rule::PAbort, "fail count 2")) << log();
  const auto replace = find(Rule::PReplace, "fail count 2");
  ASSERT_TRUE(replace) << log();
  EXPECT_GE(replace->iteration, abort->iteration);
}

TEST_F(FailingSubPlan, RetryCountsAreConfigurable) {
  EngineOptions options;
  options.behaviourRetries = 0;
  options.planRedoRetries = 3;
  options.planReplaceRetries = 0;
  start(options);
  steps(40);
  EXPECT_FALSE(applied(Rule::BRedo));
  EXPECT_FALSE(applied(Rule::PReplace)) << log();
  EXPECT_TRUE(find(Rule::PRedo, "fail count 3")) << log();
  EXPECT_FALSE(find(Rule::PRedo, "fail count 4")) << log();
  EXPECT_TRUE(applied(Rule::PProp));
}

TEST_F(EngineFixture, APlanRuntimeConditionFalseAborts) {
  plans.plan(1000, "Master", true);
  plans.ep(1000, 3000, 2000);
  plans.state(1000, 2000, "S", "State", {1001});
  plans.plan(1001, "Sub", false, nullptr, isSet(6000, "ok"));
  plans.ep(1001, 3001, 2010);
  plans.state(1001, 2010, "A", "State", {5000});
  plans.behaviour(5000, "Idle", 10);
  start();
  engine->world().set("ok", true);
  steps(2);
  EXPECT_FALSE(applied(Rule::PAbort));
  engine->world().erase("ok");
  steps(1);
  ASSERT_TRUE(find(Rule::PAbort, "runtime condition IsSet does not hold")) << log();
}

TEST_F(EngineFixture, NExpandWhenNoTaskIsAllowed) {
  plans.role({{kTaskT, 1.0}, {kTaskU, -1.0}});
  plans.plan(1000, "Master", true);
  plans.ep(1000, 3000, 2000);
  plans.state(1000, 2000, "S", "State", {1001});
  plans.plan(1001, "Forbidden");
  plans.ep(1001, 3001, 2010, kTaskU);
  plans.state(1001, 2010, "A");
  start();
  steps(2);
  // Alloc looks down the branch: the master plan's task is no valid choice, because its state's
  // plan has none for this agent.
  ASSERT_TRUE(find(Rule::Alloc, "no task of Master is valid")) << log();
  ASSERT_TRUE(applied(Rule::NExpand)) << log();
  EXPECT_TRUE(applied(Rule::PTopFail));
}

TEST_F(EngineFixture, NExpandWhenOneAgentCannotMeetTheMinimumCardinality) {
  plans.plan(1000, "Master", true);
  plans.ep(1000, 3000, 2000);
  plans.state(1000, 2000, "S", "State", {1001});
  plans.plan(1001, "Lift");  // thesis Figure 3.9: two robots needed
  plans.ep(1001, 3001, 2010, kTaskT, 1, 1);
  plans.ep(1001, 3002, 2011, kTaskU, 1, 1);
  plans.state(1001, 2010, "Left");
  plans.state(1001, 2011, "Right");
  start();
  steps(1);
  EXPECT_TRUE(applied(Rule::NExpand)) << log();
}

// Master: S(plantype Alternatives = {A (task T), B (task U)}).
class PlanTypeChoice : public EngineFixture {
 protected:
  void build(json preB = nullptr) {
    plans.plan(1000, "Master", true);
    plans.ep(1000, 3000, 2000);
    plans.state(1000, 2000, "S", "State", {6000});
    plans.planType(6000, "Alternatives", {1001, 1002});
    plans.plan(1001, "A");
    plans.ep(1001, 3001, 2010, kTaskT);
    plans.state(1001, 2010, "InA");
    plans.plan(1002, "B", false, preB);
    plans.ep(1002, 3002, 2020, kTaskU);
    plans.state(1002, 2020, "InB");
  }
};

TEST_F(PlanTypeChoice, TheAlternativeWithTheHigherUtilityIsChosen) {
  plans.role({{kTaskT, 0.2}, {kTaskU, 0.9}});
  build();
  start();
  steps(1);
  ASSERT_EQ(root().children.size(), 1u) << log();
  EXPECT_EQ(root().children[0].name, "B");
  EXPECT_EQ(root().children[0].planTypeName, "Alternatives");
}

TEST_F(PlanTypeChoice, APreconditionExcludesAnAlternative) {
  plans.role({{kTaskT, 0.2}, {kTaskU, 0.9}});
  build(isSet(6100, "bAllowed"));
  start();
  steps(1);
  EXPECT_EQ(root().children[0].name, "A") << log();
}

class PreferB final : public UtilityFunction {
 public:
  double evaluate(const UtilityContext& c) override { return c.world.has("preferB") ? 5.0 : 0.0; }
};

TEST_F(PlanTypeChoice, AdaptSwitchesWhenAnotherAlternativeBecomesBetter) {
  plans.role({{kTaskT, 0.6}, {kTaskU, 0.5}});
  build();
  registry.addUtility("B", [] { return std::make_unique<PreferB>(); });
  EngineOptions options;
  options.adaptPeriod = 1s;
  start(options);
  steps(3);
  EXPECT_EQ(root().children[0].name, "A");
  engine->world().set("preferB", true);
  steps(12);
  ASSERT_TRUE(find(Rule::Adapt, "A[T] -> B[U]")) << log();
  EXPECT_EQ(root().children[0].name, "B");
}

TEST_F(EngineFixture, STransPassesASynchronisedTransition) {
  plans.plan(1000, "Master", true);
  plans.ep(1000, 3000, 2000);
  plans.state(1000, 2000, "Grab");
  plans.state(1000, 2001, "Lift");
  plans.transition(1000, 4000, 2000, 2001, kAlwaysTrue, json::array(), 7000);
  plans.sync(1000, 7000, {4000});
  start();
  steps(2);
  ASSERT_TRUE(find(Rule::STrans, "Grab -> Lift")) << log();
  EXPECT_FALSE(applied(Rule::Trans));
}

class SwitchingRoles final : public RoleAllocator {
 public:
  std::map<AgentId, const model::Role*> allocate(const model::Model& m,
                                                 const std::vector<AgentProfile>& team) override {
    const auto& roles = m.roleSets().front()->roles;
    std::map<AgentId, const model::Role*> out;
    for (const auto& a : team) {
      out[a.id] = &roles[calls_ % roles.size()];
    }
    ++calls_;
    return out;
  }
  bool decidesForTeam() const override { return true; }

 private:
  std::size_t calls_ = 0;
};

TEST_F(EngineFixture, RoleAllocWhenTheTeamChanges) {
  plans.role({{kTaskT, 1.0}});
  plans.plan(1000, "Master", true);
  plans.ep(1000, 3000, 2000);
  plans.state(1000, 2000, "S");
  SwitchingRoles roles;
  EngineSeams seams;
  seams.roleAllocator = &roles;
  start({}, seams);
  steps(3);
  EXPECT_EQ(count(Rule::RoleAlloc), 1u);
  engine->notifyTeamChanged();
  steps(1);
  EXPECT_EQ(count(Rule::RoleAlloc), 2u) << log();
  EXPECT_EQ(engine->snapshot().role, "R");
  engine.reset();  // before `roles`, which it uses
}

TEST_F(EngineFixture, AMasterPlanThatContainsAPlanTwiceRunsTwoInstances) {
  plans.plan(1000, "Master", true);
  plans.ep(1000, 3000, 2000);
  plans.state(1000, 2000, "S", "State", {1001, 1001});
  plans.plan(1001, "Sub");
  plans.ep(1001, 3001, 2010);
  plans.state(1001, 2010, "A", "State", {5000});
  plans.behaviour(5000, "Idle", 10);
  start();
  steps(1);
  ASSERT_EQ(root().children.size(), 2u);
  EXPECT_EQ(root().children[0].children[0].name, "Idle");
  EXPECT_EQ(root().children[1].children[0].name, "Idle");
}

}  // namespace
}  // namespace knowteam::engine::testing
