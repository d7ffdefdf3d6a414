// Plan success semantics (thesis Figure 3.5), binding at start, threads, snapshots, rule log.
#include <atomic>
#include <future>

#include "EngineFixture.hpp"

namespace knowteam::engine::testing {
namespace {

using nlohmann::json;

// Master: S(plan Sub). Sub: one entry point (successRequired or not) into Z0; with a success
// state, Z0 --IsSet done--> Z1(success).
class Figure35 : public EngineFixture {
 protected:
  PlanStatus subStatusAfter(bool required, bool successState, bool done) {
    plans.plan(1000, "Master", true);
    plans.ep(1000, 3000, 2000);
    plans.state(1000, 2000, "S", "State", {1001});
    plans.plan(1001, "Sub");
    plans.ep(1001, 3001, 2010, kTaskT, 0, 10, required);
    plans.state(1001, 2010, "Z0");
    if (successState) {
      plans.state(1001, 2011, "Z1", "Success");
      plans.transition(
          1001, 4010, 2010, 2011, kIsSet,
          json::array({{{"childKey", "key"}, {"parentKey", nullptr}, {"value", "done"}}}));
    }
    start();
    steps(3);
    if (done) {
      engine->world().set("done", true);
      steps(2);
    }
    return root().children.at(0).status;
  }
};

TEST_F(Figure35, Plan1NoSuccessStateNotRequiredIsAlwaysSuccessful) {
  EXPECT_EQ(subStatusAfter(false, false, true), PlanStatus::Success);
}

TEST_F(Figure35, Plan2SuccessStateRequiredSucceedsWhenTheStateIsReached) {
  EXPECT_EQ(subStatusAfter(true, true, false), PlanStatus::Running);
}

TEST_F(Figure35, Plan2SuccessStateRequiredAfterReachingIt) {
  EXPECT_EQ(subStatusAfter(true, true, true), PlanStatus::Success) << log();
  EXPECT_TRUE(find(Rule::TSuccess, "plan succeeded"));
}

TEST_F(Figure35, Plan3NoSuccessStateButRequiredNeverSucceeds) {
  EXPECT_EQ(subStatusAfter(true, false, true), PlanStatus::Running);
}

TEST_F(Figure35, Plan4SuccessStateNotRequiredIsAlwaysSuccessful) {
  EXPECT_EQ(subStatusAfter(false, true, false), PlanStatus::Success);
}

TEST_F(EngineFixture, ParentReactsToChildSuccessWithAnyChildSuccess) {
  plans.plan(1000, "Master", true);
  plans.ep(1000, 3000, 2000);
  plans.state(1000, 2000, "S", "State", {1001});
  plans.state(1000, 2001, "Next");
  plans.transition(1000, 4000, 2000, 2001, kAnyChildSuccess);
  plans.plan(1001, "Sub");
  plans.ep(1001, 3001, 2010, kTaskT, 0, 10, true);
  plans.state(1001, 2010, "Z0", "State", {5000});
  plans.state(1001, 2011, "Z1", "Success");
  plans.transition(1001, 4010, 2010, 2011, kAnyChildSuccess);
  plans.behaviour(5000, "Succeed");
  start();
  steps(4);
  EXPECT_TRUE(find(Rule::Trans, "Z0 -> Z1")) << log();
  EXPECT_TRUE(find(Rule::Trans, "S -> Next")) << log();
}

TEST_F(EngineFixture, MissingImplementationsAreReportedAllAtOnce) {
  plans.plan(1000, "Master", true, json{{"id", 6000}, {"name", "NobodyKnowsMe"}});
  plans.ep(1000, 3000, 2000);
  plans.state(1000, 2000, "S", "State", {5000, 5001});
  plans.state(1000, 2001, "T");
  plans.transition(1000, 4000, 2000, 2001, kIsSet);
  plans.behaviour(5000, "Dance");
  plans.behaviour(5001, "Sing");
  model = plans.load();
  EngineOptions options;
  options.masterPlan = "Master";
  try {
    Engine e(*model, registry, clock, options);
    FAIL() << "expected MissingImplementationError";
  } catch (const MissingImplementationError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("3 element(s) without an implementation"), std::string::npos) << what;
    EXPECT_NE(what.find("behaviour 'Dance' (5000"), std::string::npos) << what;
    EXPECT_NE(what.find("behaviour 'Sing' (5001"), std::string::npos) << what;
    EXPECT_NE(what.find("precondition 'NobodyKnowsMe' (6000"), std::string::npos) << what;
  }
  // With fallbacks the same program runs.
  options.defaultBehaviour = "Idle";
  options.defaultCondition = "AlwaysFalse";
  Engine e(*model, registry, clock, options);
  e.step();
  EXPECT_EQ(e.snapshot().root->children.size(), 0u);  // precondition false: NExpand
}

TEST_F(EngineFixture, UnknownMasterPlanOrRoleIsAnInputError) {
  plans.plan(1000, "Master", true);
  plans.ep(1000, 3000, 2000);
  plans.state(1000, 2000, "S");
  model = plans.load();
  EngineOptions options;
  options.masterPlan = "Nope";
  EXPECT_THROW(Engine(*model, registry, clock, options), InputError);
  options.masterPlan = "Master";
  options.role = "Goalie";
  EXPECT_THROW(Engine(*model, registry, clock, options), InputError);
}

// Signals a promise on its first run, on its own thread.
class Signal final : public Behaviour {
 public:
  explicit Signal(std::promise<std::thread::id>* p) : promise_(p) {}
  void run(BehaviourContext& c) override {
    if (c.runs() == 0) {
      c.succeed();
      promise_->set_value(std::this_thread::get_id());
    }
  }

 private:
  std::promise<std::thread::id>* promise_;
};

TEST_F(EngineFixture, BehavioursRunOnTheirOwnThreads) {
  plans.plan(1000, "Master", true);
  plans.ep(1000, 3000, 2000);
  plans.state(1000, 2000, "S", "State", {5000});
  plans.behaviour(5000, "Signal", 30);
  std::promise<std::thread::id> ran;
  registry.addBehaviour("Signal", [&ran] { return std::make_unique<Signal>(&ran); });
  EngineOptions options;
  options.threading = BehaviourThreading::Threads;
  start(options);
  engine->step();
  auto future = ran.get_future();
  ASSERT_EQ(future.wait_for(std::chrono::seconds(10)), std::future_status::ready);
  EXPECT_NE(future.get(), std::this_thread::get_id());
  engine->step();
  EXPECT_TRUE(applied(Rule::BSuccess)) << log();
}

TEST_F(EngineFixture, BehavioursShareAPoolOfThreads) {
  plans.plan(1000, "Master", true);
  plans.ep(1000, 3000, 2000);
  plans.state(1000, 2000, "S", "State", {5000, 5000, 5000});
  plans.behaviour(5000, "Signal", 30);
  std::vector<std::promise<std::thread::id>> ran(3);
  std::atomic<std::size_t> next{0};
  registry.addBehaviour("Signal", [&] { return std::make_unique<Signal>(&ran[next++]); });
  EngineOptions options;
  options.threading = BehaviourThreading::Pool;
  options.poolThreads = 2;
  start(options);
  engine->step();
  for (auto& p : ran) {
    auto future = p.get_future();
    ASSERT_EQ(future.wait_for(std::chrono::seconds(10)), std::future_status::ready);
    EXPECT_NE(future.get(), std::this_thread::get_id());
  }
  engine->step();
  EXPECT_EQ(count(Rule::BSuccess), 3u) << log();
}

TEST_F(EngineFixture, PoolRunsBehavioursAtTheirFrequencyOnSimulatedTime) {
  plans.plan(1000, "Master", true);
  plans.ep(1000, 3000, 2000);
  plans.state(1000, 2000, "S", "State", {5000});
  plans.behaviour(5000, "RunFor", 10);
  EngineOptions options;
  options.threading = BehaviourThreading::Pool;
  options.poolThreads = 1;
  start(options);
  const TimePoint started = clock.now();
  engine->step();  // starts RunFor (1 s by default); its first run is due now
  // Moves time on until the pool has run the behaviour past its second (bounded).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!applied(Rule::BSuccess) && std::chrono::steady_clock::now() < deadline) {
    clock.advance(100ms);
    engine->step();
    std::this_thread::yield();
  }
  EXPECT_TRUE(applied(Rule::BSuccess)) << log();
  EXPECT_GE(clock.now() - started, std::chrono::seconds(1));
}

TEST_F(EngineFixture, PlaceholdersAreBoundByConfiguration) {
  plans.plan(1000, "Master", true);
  plans.ep(1000, 3000, 2000);
  plans.state(1000, 2000, "S", "State", {8000});
  plans.behaviour(5000, "Idle", 10);
  auto texts = plans.texts();
  texts.push_back({"Slot.plh", json{{"id", 8000}, {"name", "Slot"}}.dump()});
  auto result = io::PlanLoader().loadTexts(texts);
  ASSERT_TRUE(result.ok());
  EngineOptions options;
  options.masterPlan = "Master";
  EXPECT_THROW(Engine(*result.model, registry, clock, options), MissingImplementationError);
  options.placeholders["Slot"] = "Idle";
  Engine e(*result.model, registry, clock, options);
  e.step();
  EXPECT_EQ(e.snapshot().root->children.at(0).name, "Idle");
}

TEST_F(EngineFixture, SnapshotAndRuleLogAreStructured) {
  plans.plan(1000, "Master", true);
  plans.ep(1000, 3000, 2000);
  plans.state(1000, 2000, "S", "State", {1001});
  plans.plan(1001, "Sub");
  plans.ep(1001, 3001, 2010);
  plans.state(1001, 2010, "A", "State", {5000}, json{{"speed", 2}});
  plans.behaviour(5000, "Idle", 10);
  start();
  steps(1);
  const auto s = engine->snapshot();
  const auto j = s.toJson();
  EXPECT_EQ(j["root"]["name"], "Master");
  EXPECT_EQ(j["root"]["state"]["name"], "S");
  EXPECT_EQ(j["root"]["children"][0]["name"], "Sub");
  EXPECT_EQ(j["root"]["children"][0]["task"], "T");
  EXPECT_EQ(j["root"]["children"][0]["children"][0]["kind"], "behaviour");
  EXPECT_EQ(j["root"]["children"][0]["children"][0]["parameters"]["speed"], 2);
  EXPECT_EQ(j["root"]["children"][0]["children"][0]["status"], "running");
  EXPECT_EQ(s.stateIds(), (std::vector<model::ElementId>{2000, 2010}));
  EXPECT_NE(s.toText().find("    behaviour Idle [running]"), std::string::npos) << s.toText();
  const auto entries = engine->ruleLog().entries();
  ASSERT_FALSE(entries.empty());
  const auto first = entries.front().toJson();
  EXPECT_EQ(first["rule"], "Init");
  EXPECT_EQ(first["iteration"], 1);
  EXPECT_EQ(first["node"], "Master");
}

// Records what the engine sends.
class RecordingChannel final : public TeamChannel {
 public:
  void send(const TeamMessage& m) override { sent.push_back(m); }
  void setReceiver(Receiver r) override { receiver = std::move(r); }
  std::vector<TeamMessage> sent;
  Receiver receiver;
};

TEST_F(EngineFixture, PlanTreeInfoGoesOutWhenTheTreeChanges) {
  plans.plan(1000, "Master", true);
  plans.ep(1000, 3000, 2000);
  plans.state(1000, 2000, "S");
  plans.state(1000, 2001, "Done", "Success");
  plans.transition(1000, 4000, 2000, 2001, kIsSet,
                   json::array({{{"childKey", "key"}, {"parentKey", nullptr}, {"value", "go"}}}));
  RecordingChannel channel;
  EngineSeams seams;
  seams.teamChannel = &channel;
  EngineOptions options;
  options.planTreeMaxInterval = std::chrono::seconds(10);  // only changes, no heartbeats
  start(options, seams);
  steps(3);
  engine->world().set("go", true);
  steps(2);
  std::vector<PlanTreeInfo> infos;
  for (const auto& m : channel.sent) {
    if (const auto* i = std::get_if<PlanTreeInfo>(&m)) {
      infos.push_back(*i);
    }
  }
  ASSERT_EQ(infos.size(), 2u);
  EXPECT_EQ(infos[0].stateIds, std::vector<model::ElementId>{2000});
  EXPECT_EQ(infos[1].stateIds, std::vector<model::ElementId>{2001});
  EXPECT_EQ(infos[1].succeededEntryPoints, std::vector<model::ElementId>{3000});
  channel.receiver(PlanTreeInfo{AgentId(2), {}, {}, {}});
  EXPECT_EQ(engine->receivedMessages(), 1u);
  engine.reset();  // the seams must outlive the engine
  EXPECT_FALSE(channel.receiver);
}

TEST_F(EngineFixture, RunsAtAFrequencyOnSimulatedTime) {
  plans.plan(1000, "Master", true);
  plans.ep(1000, 3000, 2000);
  plans.state(1000, 2000, "S");
  start();
  // Waits (bounded) until the engine thread has done `n` iterations.
  const auto waitForIteration = [this](std::uint64_t n) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (engine->iteration() < n && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::yield();
    }
    return engine->iteration();
  };
  engine->start(10.0);
  EXPECT_EQ(waitForIteration(1), 1u);
  clock.waitForSleepers(1);
  for (std::uint64_t i = 2; i <= 6; ++i) {
    clock.advance(100ms);
    EXPECT_EQ(waitForIteration(i), i);
    clock.waitForSleepers(1);
  }
  engine->stop();
  EXPECT_EQ(engine->iteration(), 6u);
}

}  // namespace
}  // namespace knowteam::engine::testing
