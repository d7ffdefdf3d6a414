#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <unistd.h>
#include <vector>

#include "knowteam/agent/AgentConfig.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/dialogue/IdentityFile.hpp"
#include "knowteam/net/TeamKeyStore.hpp"
#include "knowteam/testing/ErrorOf.hpp"
#include "knowteam/testing/ScratchFolder.hpp"

using namespace knowteam;
using namespace knowteam::agent;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

namespace {

using knowteam::testing::errorOf;

// A folder with the files a configuration names: identities (leonardo's secret one, the public
// parts of alice, bob and donatello), a program, a plan folder, a plugin, a commonsense store and
// a team key (in a key store the fixture points $KNOWTEAM_KEY_DIR at).
class AgentConfigTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(dir_ / "keys");
    fs::create_directories(dir_ / "plans");
    fs::create_directories(dir_ / "teamkeys");
    leonardo_ = dialogue::Identity::generate("leonardo");
    dialogue::saveIdentity(dir_ / "leonardo.id", leonardo_);
    for (const char* who : {"alice", "bob", "donatello"}) {
      const auto identity = dialogue::Identity::generate(who);
      dialogue::savePublicPart(dir_ / "keys" / (std::string(who) + ".pub"), identity);
      ids_[who] = identity.id;
    }
    write("cups.lp", "cup(c1). cup(c2).\n");
    write("plugins/libtidy.so", "not really a library\n");
    write("cn.sqlite", "");
    const char* old = std::getenv("KNOWTEAM_KEY_DIR");
    oldKeyDir_ = old ? std::optional<std::string>(old) : std::nullopt;
    ::setenv("KNOWTEAM_KEY_DIR", (dir_ / "teamkeys").c_str(), 1);
    teamKey_ = net::TeamKeyStore(dir_ / "teamkeys").make("turtles").keys;
  }
  void TearDown() override {
    if (oldKeyDir_) {
      ::setenv("KNOWTEAM_KEY_DIR", oldKeyDir_->c_str(), 1);
    } else {
      ::unsetenv("KNOWTEAM_KEY_DIR");
    }
  }

  fs::path write(const std::string& name, const std::string& text) const {
    const auto path = dir_ / name;
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  AgentConfig parse(const std::string& text) const {
    return parseAgentConfig(text, "agent.yaml", dir_);
  }
  InputError errorIn(const std::string& text) const {
    return errorOf([&] { parse(text); });
  }

  knowteam::testing::ScratchFolder scratch_{"agent-config"};
  const fs::path& dir_ = scratch_.path();
  dialogue::Identity leonardo_;
  std::map<std::string, AgentId> ids_;
  net::CurveKeyPair teamKey_;
  std::optional<std::string> oldKeyDir_;
};

// The identity and nothing else: the smallest configuration.
constexpr const char* kMinimal = "identity: leonardo.id\n";

// The dialogue keys of the first (JSON) format, in YAML.
constexpr const char* kDialogue =
    "identity: leonardo.id\n"
    "inbox: tcp://127.0.0.1:5601\n"
    "outbox: tcp://127.0.0.1:5602\n"
    "journal: leonardo.journal\n"
    "peers:\n"
    "  - {identity: keys/alice.pub, role: human}\n"
    "  - {identity: keys/donatello.pub}\n"
    "teachers: [alice]\n";

}  // namespace

// --- the first format: JSON ---------------------------------------------------------------------

TEST_F(AgentConfigTest, LoadsTheJsonConfigurationOfTheUserGuideWithTheSameMeaning) {
  // docs/USER_GUIDE.md, "Teaching robots" (identities in keys/ besides leonardo's).
  const auto file = write("agent.json", R"({
  "identity": "leonardo.id",
  "inbox": "tcp://127.0.0.1:5601",
  "outbox": "tcp://127.0.0.1:5602",
  "journal": "leonardo.journal",
  "programs": ["cups.lp"],
  "peers": [ { "identity": "keys/alice.pub", "role": "human" },
             { "identity": "keys/donatello.pub", "role": "teammate" } ],
  "teachers": ["alice"],
  "sharedPredicates": ["at/2"],
  "team": "turtles"
}
)");
  const AgentConfig c = loadAgentConfig(file);
  EXPECT_EQ(c.file, file);
  EXPECT_EQ(c.identity.id, leonardo_.id);
  EXPECT_EQ(c.identity.keys.secretKey, leonardo_.keys.secretKey);
  EXPECT_EQ(c.name, "leonardo");
  EXPECT_EQ(c.knowledge.journal, dir_ / "leonardo.journal");
  EXPECT_EQ(c.knowledge.programs, (std::vector<fs::path>{dir_ / "cups.lp"}));
  ASSERT_TRUE(c.teamKey.has_value());
  EXPECT_EQ(c.teamKey->publicKey, teamKey_.publicKey);
  ASSERT_TRUE(c.dialogue.has_value());
  const DialogueConfig& d = *c.dialogue;
  EXPECT_EQ(d.inbox, "tcp://127.0.0.1:5601");
  EXPECT_EQ(d.outbox, "tcp://127.0.0.1:5602");
  ASSERT_EQ(d.peers.peers().size(), 2u);
  EXPECT_EQ(d.peers.find(ids_["alice"])->role, dialogue::PeerRole::Human);
  EXPECT_EQ(d.peers.find(ids_["donatello"])->role, dialogue::PeerRole::Teammate);
  EXPECT_EQ(d.policy.teachers, (std::set<AgentId>{ids_["alice"]}));
  EXPECT_EQ(d.policy.sharedPredicates, (std::set<std::string>{"at/2"}));
  EXPECT_EQ(d.admission.actLog, fs::path((dir_ / "leonardo.journal").string() + ".acts"));
  EXPECT_EQ(d.taskLog, fs::path((dir_ / "leonardo.journal").string() + ".tasks"));
  const dialogue::AdmissionOptions defaults;
  EXPECT_EQ(d.admission.window, defaults.window);
  EXPECT_EQ(d.admission.skew, defaults.skew);
  EXPECT_EQ(d.admission.rate.perSecond, defaults.rate.perSecond);
  EXPECT_EQ(d.admission.rate.burst, defaults.rate.burst);
  EXPECT_FALSE(c.plans.has_value());
  EXPECT_FALSE(c.network.has_value());
  EXPECT_FALSE(c.commonsense.has_value());
}

TEST_F(AgentConfigTest, LoadsTheJsonThatTheCrashTestsWrite) {
  // apps/knowteam/tests/crash/AgentSandbox.cpp (nlohmann's dump(2)).
  write("base.lp", "p.\n");
  fs::create_directories(dir_ / "state");
  const AgentConfig c = parse(R"({
  "identity": "leonardo.id",
  "inbox": "ipc:///tmp/kt-sandbox/inbox",
  "journal": "state/agent.journal",
  "outbox": "ipc:///tmp/kt-sandbox/outbox",
  "peers": [
    {
      "identity": "keys/alice.pub",
      "role": "human"
    }
  ],
  "programs": [
    "base.lp"
  ],
  "teachers": [
    "alice"
  ]
})");
  ASSERT_TRUE(c.dialogue.has_value());
  EXPECT_EQ(c.dialogue->inbox, "ipc:///tmp/kt-sandbox/inbox");
  EXPECT_EQ(c.knowledge.journal, dir_ / "state/agent.journal");
  EXPECT_EQ(c.dialogue->taskLog, fs::path((dir_ / "state/agent.journal").string() + ".tasks"));
}

TEST_F(AgentConfigTest, ReadsEveryDialogueKeyOfTheFirstFormat) {
  const AgentConfig c = parse(R"({
  "identity": "leonardo.id",
  "inbox": "ipc://in", "outbox": "ipc://out",
  "journal": "j",
  "peers": [{"identity": "keys/alice.pub", "role": "human"}],
  "actLog": "/var/acts", "taskLog": "tasks",
  "freshnessWindowSeconds": 60, "clockSkewSeconds": 5,
  "requestsPerSecond": 0, "requestBurst": 3,
  "requestBudget": {"groundRules": 1000, "groundMilliseconds": 20, "solveMilliseconds": 30}
})");
  const auto& d = *c.dialogue;
  EXPECT_EQ(d.admission.actLog, fs::path("/var/acts"));
  EXPECT_EQ(d.taskLog, dir_ / "tasks");
  EXPECT_EQ(d.admission.window, std::chrono::seconds(60));
  EXPECT_EQ(d.admission.skew, std::chrono::seconds(5));
  EXPECT_EQ(d.admission.rate.perSecond, 0);
  EXPECT_EQ(d.admission.rate.burst, 3);
  for (const kb::Budget* b : {&d.budgets.inform, &d.budgets.query}) {
    EXPECT_EQ(b->groundRules, 1000u);
    EXPECT_EQ(b->groundTime, std::chrono::milliseconds(20));
    EXPECT_EQ(b->solveTime, std::chrono::milliseconds(30));
  }
}

// --- YAML: a whole agent ------------------------------------------------------------------------

TEST_F(AgentConfigTest, ReadsAWholeAgentInYamlWithComments) {
  const AgentConfig c = parse(R"(# leonardo, the service robot
identity: leonardo.id     # secret identity file
name: leo
clock: simulated
team: turtles
log: {level: debug}
plugins: [plugins/libtidy.so]

journal: state/leo.journal
programs:
  - cups.lp
knowledge:
  clingoArguments: ["--opt-mode=optN", "-t", "2"]
  solvePeriodSeconds: 0.1

plans:
  folders: plans
  master: ServeCoffee
  frequency: 20
  threading: pool
  poolThreads: 3
  role: Server
  capabilities: {arm: yes, speed: 2}
  placeholders: {Fetch: FetchByArm}
  bindings: {Wait: Idle}
  defaultBehaviour: Idle
  defaultCondition: AlwaysTrue

network:
  bind: tcp://127.0.0.1:6001
  peers: [tcp://127.0.0.1:6002, tcp://127.0.0.1:6003]
  groups: ["epgm://lo;239.192.1.1:5555"]
  agentTimeoutSeconds: 2
  announcePeriodSeconds: 0.5

inbox: tcp://127.0.0.1:5601
outbox: tcp://127.0.0.1:5602
connect: [tcp://127.0.0.1:5612]
connectInbox: [tcp://127.0.0.1:5611]
peers:
  - identity: keys/alice.pub
    role: human
  - identity: keys/bob.pub
    role: human
  - identity: keys/donatello.pub
teachers: [alice, bob]
sharedPredicates: [at/2, -at/2]

commonsense: {store: cn.sqlite}
worldModel:
  buffers:
    - {name: cups, capacity: 10}
)");
  EXPECT_EQ(c.name, "leo");
  EXPECT_EQ(c.identity.name, "leonardo");
  EXPECT_TRUE(c.simulatedClock);
  ASSERT_TRUE(c.teamKey.has_value());
  EXPECT_EQ(c.teamKey->secretKey, teamKey_.secretKey);
  EXPECT_EQ(c.logLevel, "debug");
  EXPECT_EQ(c.plugins, (std::vector<fs::path>{dir_ / "plugins/libtidy.so"}));

  EXPECT_EQ(c.knowledge.journal, dir_ / "state/leo.journal");
  EXPECT_EQ(c.knowledge.programs, (std::vector<fs::path>{dir_ / "cups.lp"}));
  EXPECT_EQ(c.knowledge.clingoArguments, (std::vector<std::string>{"--opt-mode=optN", "-t", "2"}));
  EXPECT_EQ(c.knowledge.solvePeriod, std::chrono::milliseconds(100));

  ASSERT_TRUE(c.plans.has_value());
  const PlansConfig& p = *c.plans;
  EXPECT_EQ(p.folders, (std::vector<fs::path>{dir_ / "plans"}));
  EXPECT_EQ(p.master, "ServeCoffee");
  EXPECT_EQ(p.frequency, 20);
  EXPECT_EQ(p.threading, engine::BehaviourThreading::Pool);
  EXPECT_EQ(p.poolThreads, 3u);
  EXPECT_EQ(p.role, "Server");
  EXPECT_EQ(p.capabilities, (std::map<std::string, std::string>{{"arm", "yes"}, {"speed", "2"}}));
  EXPECT_EQ(p.placeholders.at("Fetch"), "FetchByArm");
  EXPECT_EQ(p.bindings.at("Wait"), "Idle");
  EXPECT_EQ(p.defaultBehaviour, "Idle");
  EXPECT_EQ(p.defaultCondition, "AlwaysTrue");

  ASSERT_TRUE(c.network.has_value());
  const NetworkConfig& n = *c.network;
  EXPECT_EQ(n.bind, (std::vector<std::string>{"tcp://127.0.0.1:6001"}));
  EXPECT_EQ(n.peers, (std::vector<std::string>{"tcp://127.0.0.1:6002", "tcp://127.0.0.1:6003"}));
  EXPECT_EQ(n.groups, (std::vector<std::string>{"epgm://lo;239.192.1.1:5555"}));
  EXPECT_EQ(n.agentTimeout, std::chrono::seconds(2));
  EXPECT_EQ(n.announcePeriod, std::chrono::milliseconds(500));

  ASSERT_TRUE(c.dialogue.has_value());
  const DialogueConfig& d = *c.dialogue;
  EXPECT_EQ(d.connect, (std::vector<std::string>{"tcp://127.0.0.1:5612"}));
  EXPECT_EQ(d.connectInbox, (std::vector<std::string>{"tcp://127.0.0.1:5611"}));
  EXPECT_EQ(d.peers.peers().size(), 3u);
  EXPECT_EQ(d.policy.teachers, (std::set<AgentId>{ids_["alice"], ids_["bob"]}));
  EXPECT_EQ(d.policy.sharedPredicates, (std::set<std::string>{"at/2", "-at/2"}));

  ASSERT_TRUE(c.commonsense.has_value());
  EXPECT_EQ(c.commonsense->store, dir_ / "cn.sqlite");
  ASSERT_TRUE(c.worldModel.has_value());
  EXPECT_EQ(c.worldModel->keyPath(), "worldModel");
  EXPECT_EQ(c.worldModel->operator[]("buffers").items().at(0)["capacity"].asCount(), 10u);
}

TEST_F(AgentConfigTest, GivesTheSmallestConfigurationItsDefaults) {
  const AgentConfig c = parse(kMinimal);
  EXPECT_EQ(c.name, "leonardo");
  EXPECT_FALSE(c.simulatedClock);
  EXPECT_FALSE(c.teamKey.has_value());
  EXPECT_FALSE(c.plans.has_value());
  EXPECT_FALSE(c.network.has_value());
  EXPECT_FALSE(c.dialogue.has_value());
  EXPECT_FALSE(c.commonsense.has_value());
  EXPECT_FALSE(c.worldModel.has_value());
  EXPECT_TRUE(c.knowledge.journal.empty());
  EXPECT_TRUE(c.knowledge.programs.empty());
  EXPECT_EQ(c.knowledge.solvePeriod, Duration::zero());
  EXPECT_TRUE(c.plugins.empty());
  EXPECT_EQ(c.logLevel, "info");
}

TEST_F(AgentConfigTest, GivesPlansAndNetworkTheirDefaults) {
  const AgentConfig c =
      parse(std::string(kMinimal) + "plans: {master: Serve}\nnetwork: {bind: ipc://team}\n");
  EXPECT_EQ(c.plans->folders, (std::vector<fs::path>{dir_}));
  EXPECT_EQ(c.plans->frequency, 30);
  EXPECT_EQ(c.plans->threading, engine::BehaviourThreading::Threads);
  EXPECT_EQ(c.plans->poolThreads, 4u);
  EXPECT_TRUE(c.plans->role.empty());
  EXPECT_EQ(c.network->agentTimeout, std::chrono::seconds(1));
  EXPECT_EQ(c.network->announcePeriod, std::chrono::milliseconds(250));
  EXPECT_TRUE(c.network->groups.empty());
}

TEST_F(AgentConfigTest, KeepsActsAndTasksInMemoryWithoutAJournal) {
  const AgentConfig c = parse(
      "identity: leonardo.id\ninbox: ipc://in\noutbox: ipc://out\n"
      "peers: [{identity: keys/alice.pub, role: human}]\n");
  ASSERT_TRUE(c.dialogue.has_value());
  EXPECT_TRUE(c.knowledge.journal.empty());
  EXPECT_TRUE(c.dialogue->admission.actLog.empty());
  EXPECT_TRUE(c.dialogue->taskLog.empty());
}

// --- errors -------------------------------------------------------------------------------------

TEST_F(AgentConfigTest, RefusesAMisspeltTeachersKeyNamingTheRightOne) {
  // The reported bug: "teacher" was silently ignored, so nobody could teach.
  const auto e = errorIn(R"({
  "identity": "leonardo.id",
  "inbox": "ipc://in", "outbox": "ipc://out",
  "peers": [{"identity": "keys/alice.pub", "role": "human"}],
  "teacher": ["alice"]
})");
  EXPECT_STREQ(e.what(),
               "agent.yaml:5:3 [teacher]: unknown key 'teacher' (did you mean 'teachers'?)");
}

TEST_F(AgentConfigTest, NamesTheFileLineAndKeyPathOfAnError) {
  const auto file = write("robot.yaml",
                          "identity: leonardo.id\n"
                          "plans:\n"
                          "  folders: plans\n"
                          "  # the top-level plan\n"
                          "  master: [Serve]\n");
  const auto e = errorOf([&] { loadAgentConfig(file); });
  EXPECT_EQ(std::string(e.what()), file.string() + ":5:11 [plans.master]: must be a string");
}

TEST_F(AgentConfigTest, LocatesATeacherWhoIsNoneOfThePeersAtItsLine) {
  const auto e = errorIn(std::string(kDialogue) + "# and\nteachers:\n  - alice\n  - mallory\n");
  // kDialogue has teachers already: a duplicate key is found first.
  EXPECT_EQ(e.message(), "duplicate key 'teachers'");
  const auto e2 = errorIn(
      "identity: leonardo.id\ninbox: ipc://in\noutbox: ipc://out\n"
      "peers: [{identity: keys/alice.pub, role: human}]\n"
      "teachers:\n  - alice\n  - mallory\n");
  EXPECT_STREQ(e2.what(),
               "agent.yaml:7:5 [teachers[1]]: teacher 'mallory' is none of the peers (alice)");
}

TEST_F(AgentConfigTest, LocatesAPeerRoleThatIsNeitherHumanNorTeammate) {
  const auto e = errorIn(
      "identity: leonardo.id\ninbox: ipc://in\noutbox: ipc://out\n"
      "peers:\n  - identity: keys/alice.pub\n    role: humna\n");
  EXPECT_EQ(e.where().line, 6u);
  EXPECT_EQ(e.where().element, "peers[0].role");
  EXPECT_EQ(e.message(), "must be one of human, teammate, not 'humna' (did you mean 'human'?)");
}

TEST_F(AgentConfigTest, SaysThatAMissingFileCannotBeOpened) {
  const auto e = errorOf([&] { loadAgentConfig(dir_ / "nope.yaml"); });
  EXPECT_THAT(e.what(), HasSubstr("cannot open"));
  EXPECT_THAT(e.what(), HasSubstr("nope.yaml"));
}

TEST_F(AgentConfigTest, ReportsASyntaxErrorWithItsLine) {
  const auto e = errorIn("identity: leonardo.id\npeers: [\n  {identity: x\n");
  EXPECT_EQ(e.where().file, "agent.yaml");
  EXPECT_GT(e.where().line, 1u);
}

TEST_F(AgentConfigTest, RequiresAnIdentity) {
  const auto e = errorIn("name: leo\n");
  EXPECT_EQ(e.message(), "missing key 'identity'");
  const auto e2 = errorIn("identity: nobody.id\n");
  EXPECT_EQ(e2.where().element, "identity");
  EXPECT_THAT(e2.message(), HasSubstr("cannot read the agent's identity"));
  EXPECT_THAT(errorOf([&] { parseAgentConfig("", "empty.yaml", dir_); }).message(),
              HasSubstr("missing key 'identity'"));
  EXPECT_EQ(errorIn("- identity: leonardo.id\n").message(), "must be a map");
}

// One bad value per row: the configuration, the key path and line of the error, and what it says.
struct BadValue {
  std::string text;  // after "identity: leonardo.id\n" (line 1)
  std::string element;
  std::size_t line;
  std::string says;
};

void PrintTo(const BadValue& b, std::ostream* os) {
  *os << b.element << ": " << b.says;
}

class AgentConfigBadValueTest : public AgentConfigTest,
                                public ::testing::WithParamInterface<BadValue> {};

TEST_P(AgentConfigBadValueTest, IsRefusedWhereItStands) {
  const BadValue& b = GetParam();
  const auto e = errorIn(std::string(kMinimal) + b.text);
  EXPECT_EQ(e.where().file, "agent.yaml");
  EXPECT_EQ(e.where().element, b.element) << e.what();
  EXPECT_EQ(e.where().line, b.line) << e.what();
  EXPECT_THAT(e.message(), HasSubstr(b.says));
}

// The speech-act keys that every row with dialogue keys needs.
const std::string kBoxes = "inbox: ipc://in\noutbox: ipc://out\n";  // lines 2 and 3

INSTANTIATE_TEST_SUITE_P(
    EveryKey, AgentConfigBadValueTest,
    ::testing::Values(
        // the agent
        BadValue{"identiti: x\n", "identiti", 2,
                 "unknown key 'identiti' (did you mean 'identity'?)"},
        BadValue{"name: \"\"\n", "name", 2, "must not be empty"},
        BadValue{"name: a/b\n", "name", 2, "one word"},
        BadValue{"name: [a]\n", "name", 2, "must be a string"},
        BadValue{"clock: simulted\n", "clock", 2, "(did you mean 'simulated'?)"},
        BadValue{"team: nosuchteam\n", "team", 2, "cannot load the team key"},
        BadValue{"team: ../x\n", "team", 2, "cannot load the team key"},
        BadValue{"log: {level: loud}\n", "log.level", 2, "must be one of trace, debug"},
        BadValue{"log: {levl: info}\n", "log.levl", 2, "(did you mean 'level'?)"},
        BadValue{"log: debug\n", "log", 2, "must be a map"},
        BadValue{"plugins: [missing.so]\n", "plugins[0]", 2, "no such file"},
        // the knowledge base
        BadValue{"journal: [a]\n", "journal", 2, "must be a string"},
        BadValue{"programs: [cups.lp, nope.lp]\n", "programs[1]", 2, "no such file"},
        BadValue{"programs: {a: 1}\n", "programs", 2, "must be a path or a list of paths"},
        BadValue{"knowledge: {clingoArgs: []}\n", "knowledge.clingoArgs", 2,
                 "(did you mean 'clingoArguments'?)"},
        BadValue{"knowledge: {clingoArguments: -t 2}\n", "knowledge.clingoArguments", 2,
                 "must be a list of strings"},
        BadValue{"knowledge:\n  solvePeriodSeconds: -1\n", "knowledge.solvePeriodSeconds", 3,
                 "at least 0"},
        // plans
        BadValue{"plans:\n  folders: plans\n", "plans", 3, "missing key 'master'"},
        BadValue{"plans:\n", "plans", 2, "must be a map with at least 'master'"},
        BadValue{"plans: {master: S, frequency: 0}\n", "plans.frequency", 2, "above 0"},
        BadValue{"plans: {master: S, frequency: 1001}\n", "plans.frequency", 2, "at most 1000"},
        BadValue{"plans: {master: S, frequency: fast}\n", "plans.frequency", 2, "must be a number"},
        BadValue{"plans: {master: S, threading: thread}\n", "plans.threading", 2,
                 "(did you mean 'threads'?)"},
        BadValue{"plans: {master: S, poolThreads: 0}\n", "plans.poolThreads", 2, "between 1"},
        BadValue{"plans: {master: S, poolThreads: 1.5}\n", "plans.poolThreads", 2, "whole number"},
        BadValue{"plans: {master: S, folders: [nope]}\n", "plans.folders[0]", 2, "no such file"},
        BadValue{"plans: {master: S, folders: []}\n", "plans.folders", 2, "at least one"},
        BadValue{"plans: {master: S, capabilities: [a]}\n", "plans.capabilities", 2,
                 "must be a map"},
        BadValue{"plans: {master: S, capabilities: {a: [1]}}\n", "plans.capabilities.a", 2,
                 "must be a string"},
        BadValue{"plans: {master: S, placeholder: {}}\n", "plans.placeholder", 2,
                 "(did you mean 'placeholders'?)"},
        BadValue{"plans: {master: S, defaultBehaviour: \"\"}\n", "plans.defaultBehaviour", 2,
                 "must not be empty"},
        // network
        BadValue{"network: {peers: [tcp://127.0.0.1:1]}\n", "network", 2, "needs 'bind'"},
        BadValue{"network: {bind: foo}\n", "network.bind", 2, "bad address 'foo'"},
        BadValue{"network: {bind: \"epgm://lo;239.1.1.1:5555\"}\n", "network.bind", 2,
                 "belongs under network.groups"},
        BadValue{"network: {groups: [tcp://127.0.0.1:1]}\n", "network.groups[0]", 2,
                 "must be a multicast address"},
        BadValue{"network: {bind: ipc://a, agentTimeoutSeconds: 0}\n",
                 "network.agentTimeoutSeconds", 2, "at least 0.001"},
        BadValue{"network:\n  bind: ipc://a\n  announcePeriodSeconds: 2\n",
                 "network.announcePeriodSeconds", 4, "must be shorter than agentTimeoutSeconds"},
        BadValue{"network: {bind: ipc://a, timeout: 1}\n", "network.timeout", 2, "unknown key"},
        // speech acts
        BadValue{"inbox: ipc://in\n", "inbox", 2, "'outbox' is missing"},
        BadValue{"outbox: ipc://out\n", "outbox", 2, "'inbox' is missing"},
        BadValue{"inbox: nowhere\noutbox: ipc://out\n", "inbox", 2, "bad address 'nowhere'"},
        BadValue{"inbox: ipc://x\noutbox: ipc://x\n", "outbox", 3, "must differ"},
        BadValue{"peers: [{identity: keys/alice.pub}]\n", "peers", 2, "is for speech acts"},
        BadValue{"teachers: [alice]\n", "teachers", 2, "is for speech acts"},
        BadValue{"freshnessWindowSeconds: 10\n", "freshnessWindowSeconds", 2, "is for speech acts"},
        BadValue{kBoxes + "connect: [foo]\n", "connect[0]", 4, "bad address"},
        BadValue{kBoxes + "connectInbox: 7\n", "connectInbox", 4, "bad address"},
        BadValue{kBoxes + "peers: {identity: keys/alice.pub}\n", "peers", 4, "must be a list"},
        BadValue{kBoxes + "peers:\n  - {identity: keys/nobody.pub}\n", "peers[0].identity", 5,
                 "cannot read the peer's identity"},
        BadValue{kBoxes + "peers:\n  - {identty: keys/alice.pub}\n", "peers[0].identty", 5,
                 "(did you mean 'identity'?)"},
        BadValue{kBoxes + "peers:\n  - {role: human}\n", "peers[0]", 5, "missing key 'identity'"},
        BadValue{
            kBoxes + "peers:\n  - {identity: keys/alice.pub}\n  - {identity: keys/alice.pub}\n",
            "peers[1].identity", 6, "already"},
        BadValue{kBoxes + "teachers: [alice]\n", "teachers[0]", 4, "(there are no peers)"},
        BadValue{kBoxes + "sharedPredicates: [at]\n", "sharedPredicates[0]", 4, "name/arity"},
        BadValue{kBoxes + "sharedPredicates: [At/2]\n", "sharedPredicates[0]", 4, "name/arity"},
        BadValue{kBoxes + "actLog: {a: 1}\n", "actLog", 4, "must be a string"},
        BadValue{kBoxes + "taskLog: \"\"\n", "taskLog", 4, "must be a path"},
        BadValue{kBoxes + "freshnessWindowSeconds: 0.5\n", "freshnessWindowSeconds", 4,
                 "at least 1"},
        BadValue{kBoxes + "clockSkewSeconds: -1\n", "clockSkewSeconds", 4, "at least 0"},
        BadValue{kBoxes + "requestsPerSecond: lots\n", "requestsPerSecond", 4, "must be a number"},
        BadValue{kBoxes + "requestBurst: 0\n", "requestBurst", 4, "at least 1"},
        BadValue{kBoxes + "requestBudget: {groundRules: 0}\n", "requestBudget.groundRules", 4,
                 "at least 1"},
        BadValue{kBoxes + "requestBudget: {groundRules: -5}\n", "requestBudget.groundRules", 4,
                 "negative"},
        BadValue{kBoxes + "requestBudget: {groundMillis: 5}\n", "requestBudget.groundMillis", 4,
                 "(did you mean 'groundMilliseconds'?)"},
        BadValue{kBoxes + "requestBudget: {solveMilliseconds: 0.5}\n",
                 "requestBudget.solveMilliseconds", 4, "whole number"},
        // commonsense and the rest
        BadValue{"commonsense: {store: none.sqlite}\n", "commonsense.store", 2, "no such store"},
        BadValue{"commonsense: {}\n", "commonsense", 2, "missing key 'store'"},
        BadValue{"commonsense: {stor: cn.sqlite}\n", "commonsense.stor", 2, "did you mean 'store'"},
        BadValue{"worldmodel: {}\n", "worldmodel", 2, "(did you mean 'worldModel'?)"},
        BadValue{"name: a\nname: b\n", "name", 3, "duplicate key 'name'"}));

TEST_F(AgentConfigTest, KeepsTheWorldModelSectionUninterpreted) {
  const AgentConfig c = parse(std::string(kMinimal) + "worldModel:\n  anything: [goes, here]\n");
  ASSERT_TRUE(c.worldModel.has_value());
  EXPECT_EQ(c.worldModel->location().line, 3u);
  EXPECT_EQ(c.worldModel->asJson(), nlohmann::json::parse(R"({"anything": ["goes", "here"]})"));
}

TEST_F(AgentConfigTest, AcceptsASingleStringWhereAListIsAllowed) {
  const AgentConfig c = parse(std::string(kMinimal) +
                              "programs: cups.lp\nplans: {folders: plans, master: M}\n"
                              "network: {bind: ipc://a, peers: ipc://b}\n");
  EXPECT_EQ(c.knowledge.programs, (std::vector<fs::path>{dir_ / "cups.lp"}));
  EXPECT_EQ(c.plans->folders, (std::vector<fs::path>{dir_ / "plans"}));
  EXPECT_EQ(c.network->peers, (std::vector<std::string>{"ipc://b"}));
}

TEST_F(AgentConfigTest, ResolvesPathsAgainstTheFolderOfTheFile) {
  fs::create_directories(dir_ / "robots");
  const auto file =
      write("robots/leo.yaml",
            "identity: ../leonardo.id\njournal: leo.journal\nprograms: [../cups.lp]\n");
  const AgentConfig c = loadAgentConfig(file);
  EXPECT_EQ(c.knowledge.journal, dir_ / "robots/leo.journal");
  EXPECT_EQ(c.knowledge.programs, (std::vector<fs::path>{dir_ / "cups.lp"}));
  EXPECT_TRUE(c.knowledge.journal.is_absolute());
}

TEST_F(AgentConfigTest, LoadsTheWholeAgentOfTheFormatDocument) {
  // docs/formats/agent-config.md, "A whole agent", with the files it names made here.
  std::ifstream doc(fs::path(KNOWTEAM_SOURCE_DIR) / "docs/formats/agent-config.md");
  const std::string text(std::istreambuf_iterator<char>(doc), {});
  const auto heading = text.find("## A whole agent");
  ASSERT_NE(heading, std::string::npos);
  const auto from = text.find("```yaml\n", heading);
  ASSERT_NE(from, std::string::npos);
  const auto to = text.find("```", from + 8);
  const std::string yaml = text.substr(from + 8, to - from - 8);
  fs::rename(dir_ / "leonardo.id", dir_ / "keys/leonardo.id");
  write("build/libserving.so", "");
  write("rooms.lp", "room(kitchen).\n");
  write("conceptnet.sqlite", "");
  const AgentConfig c = parse(yaml);
  EXPECT_EQ(c.name, "leo");
  EXPECT_EQ(c.plans->master, "ServeCoffee");
  EXPECT_EQ(c.network->peers.size(), 2u);
  EXPECT_EQ(c.dialogue->policy.teachers, (std::set<AgentId>{ids_["alice"]}));
  EXPECT_EQ(c.dialogue->budgets.query.solveTime, std::chrono::milliseconds(500));
  EXPECT_EQ(c.commonsense->store, dir_ / "conceptnet.sqlite");
}
