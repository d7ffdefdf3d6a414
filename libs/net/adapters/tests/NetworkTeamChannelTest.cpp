// The engine's team channel over real ZeroMQ sockets: the codec round trip of every engine
// message, and three engines (each its own channel, ipc sockets) forming a team and splitting
// the tasks, on real time with bounded waits on conditions.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <condition_variable>
#include <filesystem>
#include <set>
#include <thread>
#include <unistd.h>

#include "NetTestSupport.hpp"
#include "knowteam/core/SystemClock.hpp"
#include "knowteam/engine/constraints/SolverValue.hpp"
#include "knowteam/engine/io/PlanLoader.hpp"
#include "knowteam/engine/runtime/Engine.hpp"
#include "knowteam/net/EngineMessageCodec.hpp"
#include "knowteam/net/NetworkTeamChannel.hpp"

namespace knowteam::net {
namespace {

using namespace knowteam::engine;
using namespace std::chrono_literals;

TeamMessage roundTrip(const TeamMessage& m) {
  capnp::MallocMessageBuilder builder;
  const auto id = encode(m, builder);
  capnp::SegmentArrayMessageReader reader(builder.getSegmentsForOutput());
  auto back = decode(id, reader);
  EXPECT_TRUE(back.has_value());
  return *back;
}

TEST(EngineMessageCodec, EveryMessageSurvivesTheWire) {
  const auto tree =
      std::get<PlanTreeInfo>(roundTrip(PlanTreeInfo{AgentId(7), {1, 2}, {3, 4}, {5}}));
  EXPECT_EQ(tree.sender, AgentId(7));
  EXPECT_EQ(tree.stateIds, (std::vector<model::ElementId>{1, 2}));
  EXPECT_EQ(tree.entryPointIds, (std::vector<model::ElementId>{3, 4}));
  EXPECT_EQ(tree.succeededEntryPoints, std::vector<model::ElementId>{5});

  AllocationAuthorityInfo a{AgentId(1), 10, 11, 12, AgentId(1), {{20, {AgentId(2), AgentId(3)}}}};
  const auto a2 = std::get<AllocationAuthorityInfo>(roundTrip(a));
  EXPECT_EQ(a2.planId, 10);
  EXPECT_EQ(a2.parentState, 11);
  EXPECT_EQ(a2.planType, 12);
  ASSERT_EQ(a2.entryPointAgents.size(), 1u);
  EXPECT_EQ(a2.entryPointAgents[0].agents, (std::vector<AgentId>{AgentId(2), AgentId(3)}));

  const auto talk = std::get<SyncTalk>(roundTrip(
      SyncTalk{AgentId(2), 70, {{AgentId(2), 40, true, false}, {AgentId(3), 41, false, true}}}));
  EXPECT_EQ(talk.synchronisationId, 70);
  ASSERT_EQ(talk.syncData.size(), 2u);
  EXPECT_TRUE(talk.syncData[0].conditionHolds);
  EXPECT_TRUE(talk.syncData[1].ack);
  EXPECT_EQ(std::get<SyncReady>(roundTrip(SyncReady{AgentId(4), 70})).synchronisationId, 70);
  EXPECT_EQ(std::get<RoleSwitch>(roundTrip(RoleSwitch{AgentId(4), 91})).roleId, 91);
  const auto info = std::get<EngineInfo>(
      roundTrip(EngineInfo{AgentId(5), "M", "P", "S", "R", "T", {AgentId(6)}}));
  EXPECT_EQ(info.currentTask, "T");
  EXPECT_EQ(info.agentsWithMe, std::vector<AgentId>{AgentId(6)});
  EXPECT_EQ(std::get<AgentQuery>(roundTrip(AgentQuery{AgentId(8), 99})).planHash, 99u);
  const auto ann = std::get<AgentAnnouncement>(
      roundTrip(AgentAnnouncement{AgentId(9), "nine", 99, 91, {{"arm", "yes"}}}));
  EXPECT_EQ(ann.name, "nine");
  EXPECT_EQ(ann.capabilities.at("arm"), "yes");
  const auto solved = std::get<SolverResult>(roundTrip(SolverResult{
      AgentId(10),
      {{77, 0, SolverValue::real(2.5).encode()}, {78, 1, SolverValue::symbol("cup1").encode()}}}));
  ASSERT_EQ(solved.vars.size(), 2u);
  EXPECT_EQ(solved.vars[0].id, 77);
  EXPECT_EQ(SolverValue::decode(solved.vars[0].value), SolverValue::real(2.5));
  EXPECT_EQ(solved.vars[1].sort, 1);
  EXPECT_EQ(SolverValue::decode(solved.vars[1].value), SolverValue::symbol("cup1"));
  for (const auto& m : std::vector<TeamMessage>{tree, a, talk, info, ann, solved}) {
    EXPECT_EQ(topicOf(m).substr(0, 5), "team/");
  }
}

std::unique_ptr<model::Model> teamModel() {
  const auto file = std::filesystem::path(KNOWTEAM_SOURCE_DIR) / "examples/plans/team";
  auto result = io::PlanLoader().load({file});
  EXPECT_TRUE(result.ok());
  return std::move(result.model);
}

// Three engines at 30 Hz on their own threads, each with its own channel: publisher bound on an
// ipc socket, subscriber connected to the other two.
TEST(NetworkTeamChannel, ThreeEnginesOverZeroMqFormATeamAndSplitTheTasks) {
  const auto model = teamModel();
  ASSERT_NE(model, nullptr);
  const auto registry = ImplementationRegistry::withStandardLibrary();
  const std::string dir = "/tmp/knowteam-team-" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  const auto address = [&](int i) { return "ipc://" + dir + "/agent" + std::to_string(i); };
  Context context;
  SystemClock clock;
  std::vector<std::unique_ptr<NetworkTeamChannel>> channels;
  std::vector<std::unique_ptr<Engine>> engines;
  std::mutex mutex;
  std::condition_variable changed;
  for (int i = 1; i <= 3; ++i) {
    NetworkTeamChannelOptions o;
    o.name = "agent" + std::to_string(i);
    o.bind = {address(i)};
    for (int j = 1; j <= 3; ++j) {
      if (j != i) {
        o.peers.push_back(address(j));
      }
    }
    channels.push_back(std::make_unique<NetworkTeamChannel>(context, o));
  }
  for (int i = 1; i <= 3; ++i) {
    EngineOptions o;
    o.masterPlan = "Team";
    o.agent = AgentId(static_cast<std::uint64_t>(i));
    EngineSeams seams;
    seams.teamChannel = channels[static_cast<std::size_t>(i - 1)].get();
    engines.push_back(std::make_unique<Engine>(*model, registry, clock, o, Logger{}, seams));
    engines.back()->ruleLog().setListener([&](const RuleApplication&) { changed.notify_all(); });
  }
  for (auto& e : engines) {
    e->start(30);
  }
  const auto tasks = [&] {
    std::multiset<std::string> out;
    for (auto& e : engines) {
      const auto s = e->snapshot();
      if (s.root && !s.root->children.empty() && !s.root->children[0].behaviour) {
        out.insert(s.root->children[0].task);
      }
    }
    return out;
  };
  const std::multiset<std::string> wanted{"Fetch", "Guard", "Patrol"};
  bool settled = false;
  {
    std::unique_lock lock(mutex);
    // Settled: the tasks split, and every engine knows all three (an agent may take Patrol, which
    // needs nobody else, before it has heard of everyone).
    settled = changed.wait_for(lock, 20s, [&] {
      return tasks() == wanted && std::all_of(engines.begin(), engines.end(),
                                              [](const auto& e) { return e->team().size() == 3; });
    });
  }
  for (auto& e : engines) {
    e->stop();
  }
  EXPECT_TRUE(settled);
  for (auto& e : engines) {
    EXPECT_EQ(e->team().size(), 3u);
  }
  EXPECT_GT(channels[0]->received().received, 0u);
  engines.clear();
  channels.clear();
  std::filesystem::remove_all(dir);
}

// Three hosts in network namespaces joined by veth links to a bridge, each running one engine
// (its channel on tcp, subscribed to the other two). Cutting host 2's link: the other two drop it
// after the team timeout and take Fetch and Guard between them; restoring it: it rejoins and the
// three end with one allocation again.
TEST(NetworkTeamChannel, AHostCutOffIsDroppedAndRejoinsWhenItsLinkIsBack) {
  if (auto why = test::namespaceTestsUnavailable()) {
    GTEST_SKIP() << *why;
  }
  test::ThreeHosts hosts;
  if (auto error = hosts.create()) {
    GTEST_SKIP() << "cannot build the three-host network: " << *error;
  }
  const auto model = teamModel();
  ASSERT_NE(model, nullptr);
  const auto registry = ImplementationRegistry::withStandardLibrary();
  SystemClock clock;
  std::mutex mutex;
  std::condition_variable changed;
  std::array<Engine*, 3> engines{};
  std::array<std::optional<std::string>, 3> errors;
  bool finished = false;
  int ready = 0;
  const auto host = [&](int self) {
    std::unique_lock lock(mutex);
    if (auto e = test::enterNamedNetworkNamespace(hosts.host(self))) {
      errors[static_cast<std::size_t>(self)] = e;
      ++ready;
      changed.notify_all();
      return;
    }
    lock.unlock();
    Context context;  // its I/O threads start here, in this host's namespace
    NetworkTeamChannelOptions o;
    o.name = "host" + std::to_string(self);
    o.bind = {"tcp://" + test::ThreeHosts::ip(self) + ":5801"};
    for (int j = 0; j < 3; ++j) {
      if (j != self) {
        o.peers.push_back("tcp://" + test::ThreeHosts::ip(j) + ":5801");
      }
    }
    NetworkTeamChannel channel(context, o);
    EngineOptions options;
    options.masterPlan = "Team";
    options.agent = AgentId(static_cast<std::uint64_t>(self + 1));
    EngineSeams seams;
    seams.teamChannel = &channel;
    Engine engine(*model, registry, clock, options, Logger{}, seams);
    engine.ruleLog().setListener([&](const RuleApplication&) { changed.notify_all(); });
    engine.start(30);
    lock.lock();
    engines[static_cast<std::size_t>(self)] = &engine;
    ++ready;
    changed.notify_all();
    changed.wait_for(lock, 60s, [&] { return finished; });
    engines[static_cast<std::size_t>(self)] = nullptr;
    lock.unlock();
    engine.stop();
  };
  std::vector<std::thread> threads;
  for (int i = 0; i < 3; ++i) {
    threads.emplace_back(host, i);
  }
  const auto duties = [&](std::initializer_list<int> which) {
    std::multiset<std::string> out;
    for (const int i : which) {
      if (auto* e = engines[static_cast<std::size_t>(i)]) {
        const auto s = e->snapshot();
        if (s.root && !s.root->children.empty() && !s.root->children[0].behaviour) {
          out.insert(s.root->children[0].task);
        }
      }
    }
    return out;
  };
  const auto teamSize = [&](int i) {
    auto* e = engines[static_cast<std::size_t>(i)];
    return e == nullptr ? 0u : e->team().size();
  };
  std::unique_lock lock(mutex);
  changed.wait_for(lock, 10s, [&] { return ready == 3; });
  for (const auto& e : errors) {
    if (e) {
      finished = true;
      lock.unlock();
      changed.notify_all();
      for (auto& t : threads)
        t.join();
      FAIL() << *e;
    }
  }
  const std::multiset<std::string> all{"Fetch", "Guard", "Patrol"};
  const bool formed = changed.wait_for(lock, 20s, [&] {
    return teamSize(0) == 3 && teamSize(1) == 3 && teamSize(2) == 3 && duties({0, 1, 2}) == all;
  });
  std::optional<std::string> cut = formed ? hosts.setLink(2, false) : std::nullopt;
  const std::multiset<std::string> two{"Fetch", "Guard"};
  const bool dropped = formed && !cut && changed.wait_for(lock, 20s, [&] {
    return teamSize(0) == 2 && teamSize(1) == 2 && duties({0, 1}) == two;
  });
  std::optional<std::string> restored = dropped ? hosts.setLink(2, true) : std::nullopt;
  const bool rejoined = dropped && !restored && changed.wait_for(lock, 30s, [&] {
    return teamSize(0) == 3 && teamSize(1) == 3 && teamSize(2) == 3 && duties({0, 1, 2}) == all;
  });
  finished = true;
  lock.unlock();
  changed.notify_all();
  for (auto& t : threads) {
    t.join();
  }
  EXPECT_TRUE(formed) << "the three hosts never formed a team";
  EXPECT_FALSE(cut) << *cut;
  EXPECT_TRUE(dropped) << "hosts 0 and 1 did not drop host 2 and reallocate";
  EXPECT_FALSE(restored) << *restored;
  EXPECT_TRUE(rejoined) << "host 2 did not rejoin";
}

}  // namespace
}  // namespace knowteam::net
