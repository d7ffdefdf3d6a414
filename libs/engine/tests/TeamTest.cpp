// Teams of engines in one process (TeamHarness, SimulatedClock, seeded faults): discovery,
// allocation, joining and leaving agents, partitions, message loss, roles from capabilities,
// conflicts settled by authority, and synchronised transitions.
#include <gtest/gtest.h>

#include "PlanSet.hpp"
#include "knowteam/engine/runtime/StandardLibrary.hpp"
#include "knowteam/engine/team/TeamHarness.hpp"

namespace knowteam::engine::testing {
namespace {

using namespace std::chrono_literals;

constexpr long kTaskA = 20;
constexpr long kTaskB = 21;
constexpr long kTaskC = 22;

// Master: S(plan Work). Work: DoA (task A, exactly 1), DoB (task B, exactly 1), DoC (task C, 0
// to 10), each running Idle. One role R preferring A (0.9) to B (0.8) to C (0.1).
class Team : public ::testing::Test {
 protected:
  void SetUp() override {
    tasksAndRole();
    plans.behaviour(5000, "Idle");
    masterRunning(1001);
    plans.plan(1001, "Work");
    plans.ep(1001, 3010, 2010, kTaskA, 1, 1);
    plans.ep(1001, 3011, 2011, kTaskB, 1, 1);
    plans.ep(1001, 3012, 2012, kTaskC, 0, 10);
    plans.state(1001, 2010, "DoA", "State", {5000});
    plans.state(1001, 2011, "DoB", "State", {5000});
    plans.state(1001, 2012, "DoC", "State", {5000});
  }
  // Master: one task for everyone, its state S running plan `id`.
  void masterRunning(long id) {
    plans.plan(1000, "Master", true);
    plans.ep(1000, 3000, 2000, kTaskT, 0, 100);
    plans.state(1000, 2000, "S", "State", {id});
  }
  void tasksAndRole() {
    plans.task(kTaskA, "A");
    plans.task(kTaskB, "B");
    plans.task(kTaskC, "C");
    plans.roles(json::array({{{"id", 91},
                              {"name", "R"},
                              {"taskPriorities",
                               {{std::to_string(kTaskA), 0.9},
                                {std::to_string(kTaskB), 0.8},
                                {std::to_string(kTaskC), 0.1}}},
                              {"characteristics", json::array()}}}));
  }

  void start(LinkFaults faults = {}, std::uint64_t seed = 1) {
    harness.reset();  // a second start: the old team goes before the model it runs on
    model = plans.load();
    ASSERT_NE(model, nullptr);
    harness = std::make_unique<TeamHarness>(*model, registry, seed, faults);
    harness->setLogSink(sink);
  }
  static EngineOptions options() {
    EngineOptions o;
    o.masterPlan = "Master";
    return o;
  }
  void add(std::initializer_list<std::uint64_t> ids, EngineOptions o = options()) {
    for (const auto id : ids) {
      harness->add(AgentId(id), o);
    }
  }
  std::map<AgentId, std::string> tasks() const { return harness->tasksIn("Work"); }
  // Work is allocated validly to all `n` agents: one on A, one on B, the rest on C.
  bool settled(std::size_t n) const {
    const auto t = tasks();
    std::map<std::string, std::size_t> count;
    for (const auto& [id, task] : t) {
      ++count[task];
    }
    return t.size() == n && count["A"] == 1 && count["B"] == 1 && count["C"] == n - 2;
  }
  std::string show() const {
    std::string out;
    for (const auto& [id, task] : tasks()) {
      out += id.toString() + ":" + task + " ";
    }
    return out;
  }
  std::string log(AgentId id) {
    std::string out;
    for (const auto& a : harness->engine(id)->ruleLog().entries()) {
      out += a.toString() + "\n";
    }
    return out;
  }
  std::optional<RuleApplication> find(AgentId id, Rule rule, const std::string& text = {}) {
    for (const auto& a : harness->engine(id)->ruleLog().entries()) {
      if (a.rule == rule && a.detail.find(text) != std::string::npos) {
        return a;
      }
    }
    return std::nullopt;
  }
  // Runs `duration` more and checks that the allocation did not change meanwhile.
  void expectStableFor(Duration duration) {
    const auto before = tasks();
    harness->runFor(duration);
    EXPECT_EQ(tasks(), before) << show();
  }

  PlanSet plans;
  std::unique_ptr<model::Model> model;
  ImplementationRegistry registry = ImplementationRegistry::withStandardLibrary();
  std::shared_ptr<MemorySink> sink = std::make_shared<MemorySink>();
  std::unique_ptr<TeamHarness> harness;
};

TEST_F(Team, AgentsDiscoverEachOtherAndSplitTheTasks) {
  start();
  add({1, 2, 3});
  ASSERT_TRUE(harness->runUntil([&] { return settled(3); }, 5s)) << show();
  // Identical agents: the lowest id takes the best task, deterministically.
  EXPECT_EQ(tasks().at(AgentId(1)), "A");
  EXPECT_EQ(tasks().at(AgentId(2)), "B");
  EXPECT_EQ(tasks().at(AgentId(3)), "C");
  for (const auto id : {1, 2, 3}) {
    EXPECT_EQ(harness->engine(AgentId(id))->team().size(), 3u);
  }
  expectStableFor(3s);
}

TEST_F(Team, AnAgentJoiningMidPlanGetsATask) {
  start();
  add({1, 2});
  ASSERT_TRUE(harness->runUntil([&] { return settled(2); }, 5s)) << show();
  const auto before = tasks();
  harness->add(AgentId(3), options());
  ASSERT_TRUE(harness->runUntil([&] { return settled(3); }, 5s)) << show();
  // The newcomer takes what is left; the others keep their tasks (similarity).
  EXPECT_EQ(tasks().at(AgentId(3)), "C");
  EXPECT_EQ(tasks().at(AgentId(1)), before.at(AgentId(1)));
  EXPECT_EQ(tasks().at(AgentId(2)), before.at(AgentId(2)));
  expectStableFor(2s);
}

TEST_F(Team, ASilentAgentIsDroppedAfterTheTimeoutAndItsTaskReassigned) {
  start();
  add({1, 2, 3});
  ASSERT_TRUE(harness->runUntil([&] { return settled(3); }, 5s)) << show();
  harness->remove(AgentId(1));  // it held A
  harness->runFor(500ms);       // within the timeout (1 s): still counted
  EXPECT_EQ(harness->engine(AgentId(2))->team().size(), 3u);
  EXPECT_EQ(tasks().at(AgentId(3)), "C");
  ASSERT_TRUE(harness->runUntil([&] { return settled(2); }, 3s)) << show();
  EXPECT_EQ(harness->engine(AgentId(2))->team(), (std::vector<AgentId>{AgentId(2), AgentId(3)}));
  EXPECT_EQ(tasks().at(AgentId(3)), "A");  // the one on C moved; B stayed
  EXPECT_EQ(tasks().at(AgentId(2)), "B");
  EXPECT_GE(sink->count("is silent for longer than 1000 ms: dropped"), 2u);
  expectStableFor(2s);
}

TEST_F(Team, APartitionAndItsHealingEndWithOneConsistentAllocation) {
  start();
  add({1, 2, 3, 4});
  ASSERT_TRUE(harness->runUntil([&] { return settled(4); }, 5s)) << show();
  harness->network().partition({{AgentId(1), AgentId(2)}, {AgentId(3), AgentId(4)}});
  // Each side loses the other after the timeout and fills A and B on its own.
  harness->runFor(3s);
  std::map<std::string, int> count;
  for (const auto& [id, task] : tasks()) {
    ++count[task];
  }
  EXPECT_EQ(count["A"], 2) << show();
  EXPECT_EQ(count["B"], 2) << show();
  EXPECT_EQ(harness->engine(AgentId(3))->team().size(), 2u);
  harness->network().heal();
  ASSERT_TRUE(harness->runUntil([&] { return settled(4); }, 5s)) << show();
  for (const auto id : {1, 2, 3, 4}) {
    EXPECT_EQ(harness->engine(AgentId(id))->team().size(), 4u);
  }
  expectStableFor(3s);
}

// A scripted scenario: what happens when is written down before the run, and the run replays
// exactly (the same seed gives the same rule logs).
TEST_F(Team, AScriptedScenarioReplaysExactly) {
  const auto script = [&](std::uint64_t seed) {
    LinkFaults faults;
    faults.jitter = 30ms;
    faults.loss = 0.1;
    start(faults, seed);
    add({1, 2, 3});
    harness->at(2s, [](TeamHarness& h) { h.add(AgentId(4), options()); });
    harness->at(4s, [](TeamHarness& h) {
      h.network().partition({{AgentId(1), AgentId(2)}, {AgentId(3), AgentId(4)}});
    });
    harness->at(7s, [](TeamHarness& h) { h.network().heal(); });
    harness->at(9s, [](TeamHarness& h) { h.remove(AgentId(2)); });
    harness->runFor(14s);
    std::string logs;
    for (const auto id : harness->agents()) {
      logs += log(id);
    }
    return std::make_pair(logs, show());
  };
  const auto first = script(5);
  EXPECT_TRUE(settled(3)) << first.second;
  const auto again = script(5);
  EXPECT_EQ(first.first, again.first);
  EXPECT_EQ(first.second, again.second);
}

TEST_F(Team, TheTeamConvergesWithTwentyPercentMessageLoss) {
  LinkFaults faults;
  faults.delay = 5ms;
  faults.jitter = 20ms;
  faults.loss = 0.2;
  faults.duplication = 0.05;
  faults.reordering = 0.1;
  start(faults, 42);
  add({1, 2, 3, 4, 5});
  ASSERT_TRUE(harness->runUntil([&] { return settled(5); }, 10s)) << show();
  expectStableFor(3s);
  const auto stats = harness->network().stats();
  EXPECT_GT(stats.lost, 0u);
  EXPECT_GT(stats.duplicated, 0u);
}

TEST_F(Team, AnAgentWithAnotherPlanSetIsIgnoredWithALogLine) {
  start();
  PlanSet other = plans;
  other.plan(1002, "Extra");
  other.ep(1002, 3020, 2020);
  other.state(1002, 2020, "X");
  const auto otherModel = other.load();
  add({1, 2});
  harness->add(AgentId(9), options(), *otherModel);
  harness->runFor(2s);
  EXPECT_TRUE(settled(2)) << show();
  EXPECT_EQ(harness->engine(AgentId(1))->team(), (std::vector<AgentId>{AgentId(1), AgentId(2)}));
  EXPECT_EQ(harness->engine(AgentId(9))->team(), std::vector<AgentId>{AgentId(9)});
  // Once per pair of agents that meet, not once per message.
  EXPECT_EQ(sink->count("runs another plan set"), 4u);
  harness.reset();  // before the other model
}

// Two roles: Carrier needs an arm and prefers A; Scout needs nothing and prefers B.
TEST_F(Team, RolesComeFromCapabilitiesAndChangeWithThem) {
  plans.roles(json::array(
      {{{"id", 91},
        {"name", "Carrier"},
        {"taskPriorities", {{std::to_string(kTaskA), 1.0}, {std::to_string(kTaskB), 0.1}}},
        {"characteristics", {"arm"}}},
       {{"id", 92},
        {"name", "Scout"},
        {"taskPriorities", {{std::to_string(kTaskA), 0.1}, {std::to_string(kTaskB), 1.0}}},
        {"characteristics", json::array()}}}));
  start();
  harness->add(AgentId(1), options());
  auto withArm = options();
  withArm.capabilities = {{"arm", "yes"}};
  harness->add(AgentId(2), withArm);
  ASSERT_TRUE(harness->runUntil([&] { return settled(2); }, 5s)) << show();
  EXPECT_EQ(harness->engine(AgentId(1))->roleOf(AgentId(2))->name, "Carrier");
  EXPECT_EQ(harness->engine(AgentId(2))->role()->name, "Carrier");
  EXPECT_EQ(harness->engine(AgentId(1))->role()->name, "Scout");
  EXPECT_EQ(tasks().at(AgentId(2)), "A");
  EXPECT_EQ(tasks().at(AgentId(1)), "B");
  // The arm breaks: both are Scouts now, in both agents' views.
  harness->engine(AgentId(2))->setCapabilities({});
  ASSERT_TRUE(harness->runUntil(
      [&] {
        return harness->engine(AgentId(1))->roleOf(AgentId(2))->name == "Scout" &&
               harness->engine(AgentId(2))->role()->name == "Scout";
      },
      3s));
  EXPECT_TRUE(find(AgentId(2), Rule::RoleAlloc, "role Scout")) << log(AgentId(2));
  EXPECT_TRUE(harness->runUntil([&] { return settled(2); }, 3s)) << show();
}

// A domain summand from the agent's own world: "bonusB" makes task B worth more. Only agent 2
// believes in it, so the two agents' views disagree: each thinks it should hold A.
class BonusForB final : public UtilityFunction {
 public:
  double evaluate(const UtilityContext& c) override {
    const auto bonus = c.world.get("bonusB");
    return c.entryPoint.task->name == "B" && bonus ? bonus->get<double>() : 0.0;
  }
};

// With B worth more, agent 2's view gives the best task to the lowest id (agent 1: B) and A to
// itself, while agent 1's view keeps A for itself: both take A and both stay there.
TEST_F(Team, AConflictOfViewsIsSettledByTheAgentWithTheLowestId) {
  registry.addUtility("Work", [] { return std::make_unique<BonusForB>(); });
  start();
  add({1, 2});
  harness->engine(AgentId(2))->world().set("bonusB", 1.0);
  ASSERT_TRUE(harness->runUntil([&] { return settled(2); }, 5s)) << show();
  EXPECT_TRUE(find(AgentId(1), Rule::Adapt, "deciding as authority")) << log(AgentId(1));
  EXPECT_TRUE(find(AgentId(2), Rule::Adapt, "authority 1 decides: task B")) << log(AgentId(2));
  EXPECT_FALSE(find(AgentId(2), Rule::Adapt, "deciding as authority")) << log(AgentId(2));
  EXPECT_EQ(tasks().at(AgentId(1)), "A");
  EXPECT_EQ(tasks().at(AgentId(2)), "B");
  expectStableFor(4s);  // also after the decision's hold time (2 s) has passed
}

// Lift (thesis Figure 3.9): two agents, one on each side, lift together: both transitions to
// Up belong to one synchronisation guarded by the world value "ready".
class SyncTeam : public Team {
 protected:
  void SetUp() override {
    tasksAndRole();
    plans.behaviour(5000, "Idle");
    masterRunning(1100);
    plans.plan(1100, "Lift");
    plans.ep(1100, 3100, 2100, kTaskA, 1, 1);
    plans.ep(1100, 3101, 2101, kTaskB, 1, 1);
    plans.state(1100, 2100, "GrabLeft", "State", {5000});
    plans.state(1100, 2101, "GrabRight", "State", {5000});
    plans.state(1100, 2102, "UpLeft", "State", {5000});
    plans.state(1100, 2103, "UpRight", "State", {5000});
    const json ready =
        json::array({{{"childKey", "key"}, {"parentKey", nullptr}, {"value", "ready"}}});
    plans.transition(1100, 4100, 2100, 2102, kIsSet, ready, 7000);
    plans.transition(1100, 4101, 2101, 2103, kIsSet, ready, 7000);
    plans.sync(1100, 7000, {4100, 4101});
  }
  bool lifting() const {
    const auto t = harness->tasksIn("Lift");
    return t.size() == 2;
  }
};

TEST_F(SyncTeam, IsPassedOnlyWhenAllAreReadyAndByAllInTheSameIteration) {
  start();
  add({1, 2});
  ASSERT_TRUE(harness->runUntil([&] { return lifting(); }, 5s));
  harness->engine(AgentId(1))->world().set("ready", true);
  harness->runFor(2s);
  EXPECT_FALSE(find(AgentId(1), Rule::STrans)) << log(AgentId(1));
  EXPECT_FALSE(find(AgentId(2), Rule::STrans)) << log(AgentId(2));
  harness->engine(AgentId(2))->world().set("ready", true);
  harness->runFor(1s);
  const auto left = find(AgentId(1), Rule::STrans, "GrabLeft -> UpLeft");
  const auto right = find(AgentId(2), Rule::STrans, "GrabRight -> UpRight");
  ASSERT_TRUE(left) << log(AgentId(1));
  ASSERT_TRUE(right) << log(AgentId(2));
  EXPECT_EQ(left->time, right->time) << log(AgentId(1)) << "\n" << log(AgentId(2));
  EXPECT_FALSE(find(AgentId(1), Rule::Trans, "GrabLeft"));
}

TEST_F(SyncTeam, ATimedOutHandshakeFailsThePlanWhenSoConfigured) {
  start();
  auto o = options();
  o.sync.syncTimeout = 1s;
  o.sync.onTimeout = SyncTimeoutPolicy::Fail;
  add({1, 2}, o);
  ASSERT_TRUE(harness->runUntil([&] { return lifting(); }, 5s));
  harness->engine(AgentId(1))->world().set("ready", true);
  harness->runFor(2s);
  EXPECT_TRUE(find(AgentId(1), Rule::STrans, "timed out; the plan fails")) << log(AgentId(1));
  EXPECT_FALSE(find(AgentId(1), Rule::STrans, "GrabLeft -> UpLeft"));
}

TEST_F(SyncTeam, ATimedOutHandshakeStartsOverByDefault) {
  start();
  auto o = options();
  o.sync.syncTimeout = 1s;
  add({1, 2}, o);
  ASSERT_TRUE(harness->runUntil([&] { return lifting(); }, 5s));
  harness->engine(AgentId(1))->world().set("ready", true);
  harness->runFor(2500ms);
  EXPECT_FALSE(find(AgentId(1), Rule::STrans)) << log(AgentId(1));
  harness->engine(AgentId(2))->world().set("ready", true);
  harness->runFor(1s);
  EXPECT_TRUE(find(AgentId(1), Rule::STrans, "GrabLeft -> UpLeft")) << log(AgentId(1));
}

}  // namespace
}  // namespace knowteam::engine::testing
