// The agent runtime in one process: agents of the example team (examples/teams/tidyup) built from
// their configuration, stepped on one simulated clock over an in-process team network.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "knowteam/agent/Agent.hpp"
#include "knowteam/agent/PluginError.hpp"
#include "knowteam/core/SimulatedClock.hpp"
#include "knowteam/dialogue/DialogueManager.hpp"
#include "knowteam/dialogue/IdentityFile.hpp"
#include "knowteam/engine/runtime/Engine.hpp"
#include "knowteam/engine/team/InProcessTeamNetwork.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"
#include "knowteam/testing/ScratchFolder.hpp"
#include "knowteam/worldmodel/WorldModel.hpp"

namespace knowteam::agent {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kExample = fs::path(KNOWTEAM_SOURCE_DIR) / "examples/teams/tidyup";

using TempFolder = knowteam::testing::ScratchFolder;

// One robot of the example team, with its state in `folder`. `extra` is appended to the YAML.
std::string robotYaml(const std::string& name, bool arm, const fs::path& folder,
                      const std::string& plugin = KNOWTEAM_TIDYUP_PLUGIN,
                      const std::string& extra = {}) {
  const std::string e = kExample.string();
  return "identity: " + e + "/keys/" + name + ".id\n" +
         "clock: simulated\n"
         "journal: " +
         (folder / (name + ".journal")).string() + "\n" + "programs: [" + e +
         "/kb/tidy.lp]\n"
         "plans:\n"
         "  folders: " +
         e +
         "/plans\n"
         "  master: Tidy\n"
         "  frequency: 10\n"
         "  threading: inline\n" +
         (arm ? "  capabilities: {arm: \"yes\"}\n" : "") + "inbox: ipc://" +
         (folder / (name + ".in")).string() + "\n" + "outbox: ipc://" +
         (folder / (name + ".out")).string() + "\n" + "peers: [{identity: " + e +
         "/keys/alice.pub, role: human}]\n"
         "teachers: [alice]\n" +
         (plugin.empty() ? "" : "plugins: [" + plugin + "]\n") +
         "worldModel:\n"
         "  buffers:\n"
         "    - {name: position, capacity: 4}\n"
         "    - {name: sightings, capacity: 32, maxAgeSeconds: 10}\n"
         "    - {name: delivered, capacity: 8}\n"
         "  nodes:\n"
         "    - {name: eyes, type: watcher, inputs: [position], outputs: [sightings],\n"
         "       params: {things: {cup1: bedroom, cup2: kitchen, book1: hall}}}\n"
         "    - {name: seen, type: external, buffer: sightings, key: thing, atom: "
         "\"seen({thing},{room})\"}\n"
         "    - {name: done, type: external, buffer: delivered, key: thing, atom: "
         "\"delivered({thing})\"}\n"
         "    - {name: wanted, type: external, buffer: commands, key: number, atom: "
         "\"wanted({thing},{to})\"}\n" +
         extra;
}

AgentConfig robotConfig(const std::string& name, bool arm, const fs::path& folder,
                        const std::string& plugin = KNOWTEAM_TIDYUP_PLUGIN,
                        const std::string& extra = {}) {
  return parseAgentConfig(robotYaml(name, arm, folder, plugin, extra), name + ".yaml", folder);
}

dialogue::Peer alice() {
  auto peer = dialogue::loadPeer(kExample / "keys/alice.pub", dialogue::PeerRole::Human);
  return peer;
}

dialogue::SpeechAct actFromAlice(const Agent& to, dialogue::Performative performative,
                                 dialogue::Content content, std::uint64_t id) {
  dialogue::SpeechAct act;
  act.id = id;
  act.sender = alice().id;
  act.receivers = {const_cast<Agent&>(to).id()};
  act.performative = performative;
  act.content = std::move(content);
  return act;
}

// The task the agent holds in its master plan, "" if none.
std::string taskOf(Agent& agent) {
  const auto snapshot = agent.engine()->snapshot();
  return snapshot.root ? snapshot.root->task : "";
}

std::string stateOf(Agent& agent) {
  const auto snapshot = agent.engine()->snapshot().toJson();
  return snapshot["root"]["state"].value("name", "");
}

bool holds(Agent& agent, const std::string& atom) {
  return agent.knowledge().truthValue(Clingo::parse_term(atom.c_str())) == kb::Truth::True;
}

// Two robots of the example (beta can carry, gamma cannot) on one simulated clock.
class TwoRobots : public ::testing::Test {
 protected:
  TwoRobots() : network(clock, 7) {
    for (auto [name, arm] : {std::pair{"beta", true}, std::pair{"gamma", false}}) {
      auto config = robotConfig(name, arm, folder.path());
      channels.push_back(network.join(config.identity.id));
      AgentSeams seams;
      seams.clock = &clock;
      seams.teamChannel = channels.back().get();
      seams.log = Logger(name, sink);
      agents.push_back(std::make_unique<Agent>(std::move(config), std::move(seams)));
    }
  }

  // Cycles of both robots, 100 ms apart, until `done` holds (at most `limit` cycles).
  template <class Condition>
  bool stepUntil(Condition done, int limit = 600) {
    for (int i = 0; i < limit; ++i) {
      clock.advance(std::chrono::milliseconds(100));
      network.deliver();
      for (auto& a : agents) {
        a->step();
      }
      if (done()) {
        return true;
      }
    }
    return false;
  }

  std::string log() const {
    std::string text;
    for (const auto& r : sink->records()) {
      text += r.name + ": " + r.message + "\n";
    }
    return text;
  }

  Agent& beta() { return *agents[0]; }
  Agent& gamma() { return *agents[1]; }

  TempFolder folder;
  SimulatedClock clock;
  engine::InProcessTeamNetwork network;
  std::shared_ptr<MemorySink> sink = std::make_shared<MemorySink>();
  std::vector<std::unique_ptr<engine::TeamChannel>> channels;
  std::vector<std::unique_ptr<Agent>> agents;
};

TEST_F(TwoRobots, AgreeThatTheOneWithAnArmCarriesAndTheOtherPatrols) {
  ASSERT_TRUE(stepUntil([&] {
    return beta().engine()->team().size() == 2 && gamma().engine()->team().size() == 2 &&
           taskOf(beta()) == "Carry" && taskOf(gamma()) == "Patrol";
  })) << log();
  EXPECT_EQ(beta().engine()->role()->name, "Carrier");
  EXPECT_EQ(gamma().engine()->role()->name, "Scout");
}

TEST_F(TwoRobots, APatrollingRobotsPerceptionsBecomeExternalsThroughThePluginsNode) {
  ASSERT_TRUE(stepUntil([&] { return holds(gamma(), "seen(cup1,bedroom)"); })) << log();
  EXPECT_TRUE(holds(gamma(), "at(cup1,bedroom)"));
  EXPECT_NE(log().find("gamma: patrols the bedroom"), std::string::npos) << log();
  EXPECT_GT(gamma().worldModel().buffer<json>("position").size(), 0U);
}

TEST_F(TwoRobots, ATaughtFactMakesTheAspConditionHoldAndTheCarrierUsesTheCspQuery) {
  ASSERT_TRUE(stepUntil([&] { return taskOf(beta()) == "Carry"; })) << log();
  EXPECT_EQ(stateOf(beta()), "Waiting");
  const auto reply = beta().dialogue()->handle(
      actFromAlice(beta(), dialogue::Performative::Inform,
                   dialogue::Program{"at(cup1, bedroom). belongs(cup1, kitchen).", false}, 1),
      alice());
  ASSERT_TRUE(std::get<dialogue::Status>(reply.content).accepted);
  ASSERT_TRUE(stepUntil([&] { return stateOf(beta()) == "Carrying"; })) << log();
  ASSERT_TRUE(stepUntil([&] { return beta().world().has("dropAt"); })) << log();
  // Within a metre of the shelf at (3, 4), as far left as possible: (2, 4).
  const auto drop = *beta().world().get("dropAt");
  EXPECT_NEAR(drop["X"].get<double>(), 2.0, 0.05) << drop;
  EXPECT_NEAR(drop["Y"].get<double>(), 4.0, 0.2) << drop;
  ASSERT_TRUE(stepUntil([&] { return holds(beta(), "delivered(cup1)"); })) << log();
  EXPECT_FALSE(holds(beta(), "misplaced(cup1)"));
  ASSERT_TRUE(stepUntil([&] { return stateOf(beta()) == "Waiting"; })) << log();
  EXPECT_NE(log().find("beta: delivered cup1"), std::string::npos) << log();
}

TEST_F(TwoRobots, ACommandReachesTheKnowledgeBaseThroughTheWorldModel) {
  const auto reply = beta().dialogue()->handle(
      actFromAlice(beta(), dialogue::Performative::Command,
                   dialogue::Task{"carry", {{"thing", "book1"}, {"to", "office"}}}, 2),
      alice());
  ASSERT_TRUE(std::get<dialogue::Status>(reply.content).accepted);
  ASSERT_TRUE(stepUntil([&] { return holds(beta(), "wanted(book1,office)"); })) << log();
  EXPECT_TRUE(holds(beta(), "belongs(book1,office)"));
  EXPECT_EQ(beta().tasks()->size(), 0U);  // handed on to the world model
}

TEST(Agent, ATaughtLessonIsThereAfterARestartFromTheJournal) {
  TempFolder folder;
  SimulatedClock clock;
  {
    AgentSeams seams;
    seams.clock = &clock;
    seams.log = Logger();
    Agent beta(robotConfig("beta", true, folder.path()), std::move(seams));
    beta.step();
    const auto reply = beta.dialogue()->handle(
        actFromAlice(beta, dialogue::Performative::Inform,
                     dialogue::Program{"belongs(cup1, kitchen).", false}, 1),
        alice());
    ASSERT_TRUE(std::get<dialogue::Status>(reply.content).accepted);
  }
  AgentSeams seams;
  seams.clock = &clock;
  seams.log = Logger();
  Agent beta(robotConfig("beta", true, folder.path()), std::move(seams));
  beta.step();
  EXPECT_EQ(beta.knowledge().lessons().size(), 1U);
  EXPECT_TRUE(holds(beta, "belongs(cup1,kitchen)"));
}

TEST(Agent, RestartsLeaveTheJournalAsItWas) {
  TempFolder folder;
  SimulatedClock clock;
  const auto journal = folder.path() / "beta.journal";
  std::uintmax_t size = 0;
  for (int start = 0; start < 3; ++start) {
    AgentSeams seams;
    seams.clock = &clock;
    seams.log = Logger();
    Agent beta(robotConfig("beta", true, folder.path()), std::move(seams));
    beta.step();
    beta.knowledge().solve();
    if (start == 0) {
      size = fs::file_size(journal);
    }
    // Its ASP condition and the ASP solver's queries live in this process only.
    EXPECT_EQ(fs::file_size(journal), size) << "start " << start;
  }
}

// --- what stops an agent from starting --------------------------------------------------------

// Nothing was bound: the speech-act sockets' ipc files do not exist.
void expectNothingStarted(const fs::path& folder, const std::string& name) {
  EXPECT_FALSE(fs::exists(folder / (name + ".in")));
  EXPECT_FALSE(fs::exists(folder / (name + ".out")));
}

std::string failureOf(const AgentConfig& config) {
  AgentSeams seams;
  seams.log = Logger();
  try {
    Agent agent(config, std::move(seams));
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Agent, PlansWhoseBehavioursNobodyImplementsAreRefusedAllAtOnce) {
  TempFolder folder;
  const std::string error = failureOf(robotConfig("beta", true, folder.path(), ""));
  EXPECT_NE(error.find("Patrol"), std::string::npos) << error;
  EXPECT_NE(error.find("Carry"), std::string::npos) << error;
  expectNothingStarted(folder.path(), "beta");
}

TEST(Agent, APluginOfAnotherVersionIsRefusedWithItsFileAndNothingStarts) {
  TempFolder folder;
  auto config = robotConfig("beta", true, folder.path());
  config.plugins.push_back(KNOWTEAM_OTHER_VERSION_PLUGIN);
  const std::string error = failureOf(config);
  EXPECT_NE(error.find(fs::path(KNOWTEAM_OTHER_VERSION_PLUGIN).filename().string()),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("version"), std::string::npos) << error;
  expectNothingStarted(folder.path(), "beta");
}

TEST(Agent, AMissingPluginFileIsRefusedWithItsFile) {
  TempFolder folder;
  auto config = robotConfig("beta", true, folder.path());
  config.plugins = {folder.path() / "libnothere.so"};
  const std::string error = failureOf(config);
  EXPECT_NE(error.find("libnothere.so"), std::string::npos) << error;
  expectNothingStarted(folder.path(), "beta");
}

TEST(Agent, AnUnknownMasterPlanIsRefusedAndNothingStarts) {
  TempFolder folder;
  auto config = robotConfig("beta", true, folder.path());
  config.plans->master = "Nope";
  const std::string error = failureOf(config);
  EXPECT_NE(error.find("Nope"), std::string::npos) << error;
  expectNothingStarted(folder.path(), "beta");
}

TEST(Agent, AWorldModelNodeOfAnUnknownTypeIsRefusedWithItsLine) {
  TempFolder folder;
  const std::string yaml = robotYaml("beta", true, folder.path()) +
                           "";  // the node list is the last section: add one more entry
  const auto config =
      parseAgentConfig(yaml + "    - {name: odd, type: nosuchnode, inputs: [position]}\n",
                       "beta.yaml", folder.path());
  const std::string error = failureOf(config);
  EXPECT_NE(error.find("nosuchnode"), std::string::npos) << error;
  EXPECT_NE(error.find("beta.yaml:"), std::string::npos) << error;
  expectNothingStarted(folder.path(), "beta");
}

// beta on the system clock, logging nothing.
std::unique_ptr<Agent> betaOnRealTime(const TempFolder& folder) {
  AgentSeams seams;
  seams.log = Logger();
  auto config = robotConfig("beta", true, folder.path());
  config.simulatedClock = false;
  return std::make_unique<Agent>(std::move(config), std::move(seams));
}

TEST(Agent, StepWhileRunningIsRefused) {
  TempFolder folder;
  auto agent = betaOnRealTime(folder);
  Agent& beta = *agent;
  beta.start();
  EXPECT_THROW(beta.step(), StateError);
  beta.stop();
  EXPECT_FALSE(beta.running());
}

TEST(Agent, RunsCyclesOnItsOwnThreadUntilStopped) {
  TempFolder folder;
  auto agent = betaOnRealTime(folder);
  Agent& beta = *agent;
  beta.start();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (beta.cycles() < 3 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::yield();
  }
  beta.stop();
  const auto cycles = beta.cycles();
  EXPECT_GE(cycles, 3U);
  EXPECT_EQ(beta.cycles(), cycles);  // stopped means stopped
  beta.step();                       // allowed only once its thread is gone
  EXPECT_EQ(beta.cycles(), cycles + 1);
}

// --- topics -----------------------------------------------------------------------------------

TEST(Agent, APublishedMessageReachesATeammatesWorldModelBufferOverTcp) {
  TempFolder folder;
  const std::string e = kExample.string();
  const std::string plans = std::string(KNOWTEAM_SOURCE_DIR) + "/libs/agent/tests/plans/announce";
  AgentSeams quiet;
  quiet.log = Logger();
  Agent teller(parseAgentConfig("identity: " + e +
                                    "/keys/alpha.id\n"
                                    "plans: {folders: " +
                                    plans +
                                    ", master: Announce, threading: inline}\n"
                                    "network: {bind: [tcp://127.0.0.1:*]}\n",
                                "teller.yaml", folder.path()),
               quiet);
  teller.step();  // opens the sockets: the port is known now
  const std::string address = teller.boundAddresses().at(0);
  AgentSeams seams;
  seams.log = Logger();
  Agent listener(parseAgentConfig("identity: " + e +
                                      "/keys/beta.id\n"
                                      "network: {bind: [tcp://127.0.0.1:*], peers: [" +
                                      address +
                                      "], topics: [news]}\n"
                                      "worldModel: {buffers: [{name: news, capacity: 4}]}\n",
                                  "listener.yaml", folder.path()),
                 std::move(seams));
  listener.step();
  auto& news = listener.worldModel().buffer<json>("news");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (news.size() == 0 && std::chrono::steady_clock::now() < deadline) {
    teller.step();
    listener.step();
    std::this_thread::yield();
  }
  ASSERT_GT(news.size(), 0U);
  EXPECT_EQ(*news.newestValidValue(), json("the kettle is on"));
}

TEST(Agent, ATopicWithoutAWorldModelBufferIsRefusedNamingIt) {
  TempFolder folder;
  const std::string e = kExample.string();
  const std::string error = failureOf(parseAgentConfig(
      "identity: " + e + "/keys/beta.id\nnetwork: {bind: [tcp://127.0.0.1:*], topics: [news]}\n",
      "listener.yaml", folder.path()));
  EXPECT_NE(error.find("topic 'news' has no world-model buffer"), std::string::npos) << error;
  EXPECT_NE(error.find("network.topics"), std::string::npos) << error;
}

}  // namespace
}  // namespace knowteam::agent
