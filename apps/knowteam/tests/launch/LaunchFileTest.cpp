#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "TestDirectory.hpp"
#include "knowteam/core/Error.hpp"
#include "launch/LaunchFile.hpp"

using namespace knowteam;
using namespace knowteam::launch;
using namespace knowteam::launch::test;
using namespace std::chrono_literals;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Pair;

namespace {

class LaunchFileTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_.write("alpha.yaml", "name: alpha\n"); }

  LaunchFile read(const std::string& text) const {
    return readLaunchFile(dir_.write("team.yaml", text));
  }
  // The error reading `text` gives; fails the test if there is none.
  InputError errorOf(const std::string& text) const {
    try {
      read(text);
    } catch (const InputError& e) {
      return e;
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return InputError("none");
  }

  TestDirectory dir_;
};

}  // namespace

TEST_F(LaunchFileTest, ReadsEveryFieldOfAnAgent) {
  const auto file = read(
      "team: coffee\n"
      "agents:\n"
      "  - name: alpha\n"
      "    config: alpha.yaml\n"
      "    respawn: true\n"
      "    respawnDelaySeconds: 2.5\n"
      "    maxRespawns: 10\n"
      "    required: true\n"
      "    args: [\"--step\", 3]\n"
      "    env: {KEY: value, N: 1}\n"
      "  - name: logger\n"
      "    command: [sh, -c, \"echo hi\"]\n"
      "studio:\n"
      "  args: [\"--port\", \"8080\", plans]\n");
  EXPECT_EQ(file.team, "coffee");
  ASSERT_EQ(file.agents.size(), 2u);
  const auto& alpha = file.agents[0];
  EXPECT_EQ(alpha.rules.name, "alpha");
  EXPECT_EQ(alpha.config, dir_.path() / "alpha.yaml");
  EXPECT_TRUE(alpha.rules.respawn);
  EXPECT_EQ(alpha.rules.respawnDelay, 2500ms);
  EXPECT_EQ(alpha.rules.maxRespawns, 10u);
  EXPECT_TRUE(alpha.rules.required);
  EXPECT_THAT(alpha.args, ElementsAre("--step", "3"));
  EXPECT_THAT(alpha.env, ElementsAre(Pair("KEY", "value"), Pair("N", "1")));
  EXPECT_THAT(file.agents[1].command, ElementsAre("sh", "-c", "echo hi"));
  ASSERT_TRUE(file.studioArgs);
  EXPECT_THAT(*file.studioArgs, ElementsAre("--port", "8080", "plans"));
}

TEST_F(LaunchFileTest, GivesEveryOptionalFieldItsDefault) {
  const auto file = read("agents:\n  - name: alpha\n    config: alpha.yaml\n");
  EXPECT_EQ(file.team, "team");  // the file's name
  const auto& rules = file.agents.at(0).rules;
  EXPECT_FALSE(rules.respawn);
  EXPECT_EQ(rules.respawnDelay, 1s);
  EXPECT_EQ(rules.maxRespawns, std::nullopt);
  EXPECT_FALSE(rules.required);
  EXPECT_TRUE(file.agents[0].args.empty());
  EXPECT_TRUE(file.agents[0].env.empty());
  EXPECT_FALSE(file.studioArgs);
}

TEST_F(LaunchFileTest, RunsKnowteamAgentForAConfigAndTheStudioLast) {
  const auto file = read(
      "agents:\n"
      "  - {name: alpha, config: alpha.yaml, args: [--step]}\n"
      "  - {name: logger, command: [tail, -f, log], args: [-n, '1'], env: {A: b}}\n"
      "studio: {args: [plans]}\n");
  const auto members = membersOf(file, "/opt/bin/knowteam");
  ASSERT_EQ(members.size(), 3u);
  EXPECT_THAT(members[0].spec.argv, ElementsAre("/opt/bin/knowteam", "agent", "--config",
                                                (dir_.path() / "alpha.yaml").string(), "--step"));
  EXPECT_THAT(members[1].spec.argv, ElementsAre("tail", "-f", "log", "-n", "1"));
  EXPECT_THAT(members[1].spec.env, ElementsAre(Pair("A", "b")));
  EXPECT_EQ(members[2].rules.name, "studio");
  EXPECT_THAT(members[2].spec.argv, ElementsAre("/opt/bin/knowteam", "studio", "plans"));
  EXPECT_FALSE(members[2].rules.required);
  EXPECT_FALSE(members[2].rules.respawn);
}

TEST_F(LaunchFileTest, NamesAnUnknownKeyWhereItStandsAndTheKeyItProbablyMeant) {
  const auto e = errorOf(
      "agents:\n"
      "  - name: alpha\n"
      "    config: alpha.yaml\n"
      "    respwan: true\n");
  EXPECT_EQ(e.where().line, 4u);
  EXPECT_EQ(e.where().element, "agents[0].respwan");
  EXPECT_THAT(e.what(), HasSubstr("team.yaml:4:5 [agents[0].respwan]"));
  EXPECT_THAT(e.message(), HasSubstr("did you mean 'respawn'"));
}

TEST_F(LaunchFileTest, RejectsAConfigFileThatIsNotThere) {
  const auto e = errorOf("agents:\n  - name: alpha\n    config: beta.yaml\n");
  EXPECT_EQ(e.where().line, 3u);
  EXPECT_EQ(e.where().element, "agents[0].config");
  EXPECT_THAT(e.message(),
              HasSubstr("no such agent configuration: " + (dir_.path() / "beta.yaml").string()));
}

TEST_F(LaunchFileTest, RejectsAConfigThatIsNotARegularFile) {
  const auto e = errorOf("agents:\n  - name: alpha\n    config: .\n");
  EXPECT_THAT(e.message(), HasSubstr("is not a regular file"));
}

TEST_F(LaunchFileTest, RejectsTwoAgentsOfOneName) {
  const auto e = errorOf(
      "agents:\n"
      "  - {name: alpha, config: alpha.yaml}\n"
      "  - {name: alpha, command: [true]}\n");
  EXPECT_EQ(e.where().line, 3u);
  EXPECT_EQ(e.where().element, "agents[1].name");
  EXPECT_EQ(e.message(), "name 'alpha' is already used (line 2); names must be unique");
}

TEST_F(LaunchFileTest, RejectsAnAgentWithBothConfigAndCommandOrNeither) {
  EXPECT_THAT(errorOf("agents:\n  - {name: a, config: alpha.yaml, command: [true]}\n").message(),
              HasSubstr("either 'config' or 'command', not both"));
  const auto neither = errorOf("agents:\n  - {name: a, respawn: true}\n");
  EXPECT_THAT(neither.message(), HasSubstr("needs 'config'"));
  EXPECT_EQ(neither.where().element, "agents[0]");
}

TEST_F(LaunchFileTest, RejectsRespawnSettingsWithoutRespawn) {
  const auto e = errorOf("agents:\n  - {name: a, command: [true], maxRespawns: 3}\n");
  EXPECT_EQ(e.where().element, "agents[0].maxRespawns");
  EXPECT_THAT(e.message(), HasSubstr("applies only with 'respawn: true'"));
}

TEST_F(LaunchFileTest, RejectsACommandThatIsNotAList) {
  const auto e = errorOf("agents:\n  - {name: a, command: \"sh -c true\"}\n");
  EXPECT_EQ(e.where().element, "agents[0].command");
  EXPECT_THAT(e.message(), HasSubstr("must be a list"));
}

TEST_F(LaunchFileTest, RejectsNamesThatCannotBeLogPrefixes) {
  EXPECT_THAT(errorOf("agents:\n  - {name: 'a b', command: [true]}\n").message(),
              HasSubstr("must be 1 to 64 of"));
  EXPECT_THAT(errorOf("agents:\n  - {name: launch, command: [true]}\n").message(),
              HasSubstr("the launcher's own log prefix"));
  EXPECT_THAT(errorOf("agents:\n  - {name: studio, command: [true]}\nstudio: {}\n").message(),
              HasSubstr("the studio logs as 'studio'"));
}

TEST_F(LaunchFileTest, RejectsATeamWithoutAgents) {
  EXPECT_THAT(errorOf("agents: []\n").message(), HasSubstr("at least one agent"));
  EXPECT_THAT(errorOf("team: x\n").message(), HasSubstr("missing key 'agents'"));
}

TEST_F(LaunchFileTest, RejectsANegativeDelay) {
  const auto e =
      errorOf("agents:\n  - {name: a, command: [true], respawn: true, respawnDelaySeconds: -1}\n");
  EXPECT_EQ(e.where().element, "agents[0].respawnDelaySeconds");
}
