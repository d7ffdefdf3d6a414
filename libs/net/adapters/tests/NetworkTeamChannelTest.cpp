// The engine's team channel over real ZeroMQ sockets: the codec round trip of every engine
// message, and three engines (each its own channel, ipc sockets) forming a team and splitting
// the tasks, on real time with bounded waits on conditions.
#include <gtest/gtest.h>
#include <unistd.h>

#include <condition_variable>
#include <filesystem>
#include <set>

#include "NetTestSupport.hpp"
#include "knowteam/core/SystemClock.hpp"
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
  const auto tree = std::get<PlanTreeInfo>(roundTrip(PlanTreeInfo{AgentId(7), {1, 2}, {3, 4}, {5}}));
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

  const auto talk = std::get<SyncTalk>(
      roundTrip(SyncTalk{AgentId(2), 70, {{AgentId(2), 40, true, false}, {AgentId(3), 41, false, true}}}));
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
  for (const auto& m : std::vector<TeamMessage>{tree, a, talk, info, ann}) {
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
    settled = changed.wait_for(lock, 20s, [&] { return tasks() == wanted; });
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

}  // namespace
}  // namespace knowteam::net
