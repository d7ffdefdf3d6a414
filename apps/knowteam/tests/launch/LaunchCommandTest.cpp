// `knowteam launch` as users run it: the real binary, real signals.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <csignal>

#include "LauncherRun.hpp"
#include "TestDirectory.hpp"

using namespace knowteam::launch;
using namespace knowteam::launch::test;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

// A child that prints its pid and then is `sleep` itself (so SIGINT reaches it directly).
std::string sleeper(const std::string& name, const std::string& before = "") {
  return "  - name: " + name + "\n    command: [sh, -c, \"" + before +
         "echo pid $$; exec sleep 60\"]\n";
}

class LaunchCommandTest : public ::testing::Test {
 protected:
  std::unique_ptr<LauncherRun> launch(const std::string& agents,
                                      std::vector<std::string> options = {}) {
    const auto file = dir_.write("team.yaml", "team: test\nagents:\n" + agents);
    std::vector<std::string> args = {"launch", file.string(), "--color", "never"};
    args.insert(args.end(), options.begin(), options.end());
    return std::make_unique<LauncherRun>(args);
  }
  // Waits until every named child has printed its pid; returns their pids.
  std::vector<pid_t> started(LauncherRun& run, const std::vector<std::string>& names) {
    std::vector<pid_t> pids;
    for (const auto& name : names) {
      EXPECT_TRUE(run.waitForOutput("[" + name + "] pid ", within(10))) << run.out();
      pids.push_back(run.pidOf(name).value_or(-1));
    }
    return pids;
  }

  TestDirectory dir_;
};

}  // namespace

TEST_F(LaunchCommandTest, SigintStopsEveryChildWithinTheGracePeriodAndExits0) {
  auto run = launch(sleeper("alpha") + sleeper("beta"), {"--grace-seconds", "20"});
  const auto pids = started(*run, {"alpha", "beta"});
  const auto start = std::chrono::steady_clock::now();
  run->signal(SIGINT);
  const auto status = run->waitForExit(within(15));
  ASSERT_TRUE(status) << run->out();
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(15));
  EXPECT_EQ(status->describe(), "exited with status 0") << run->out();
  EXPECT_THAT(run->out(), HasSubstr("[launch] SIGINT: stopping the team\n"));
  EXPECT_THAT(run->out(), HasSubstr("[launch] alpha killed by signal 2 (SIGINT)\n"));
  EXPECT_THAT(run->out(), HasSubstr("[launch] beta killed by signal 2 (SIGINT)\n"));
  EXPECT_THAT(run->out(), Not(HasSubstr("SIGKILL")));
  for (const pid_t pid : pids) {
    EXPECT_TRUE(hasEnded(pid)) << pid;
  }
}

TEST_F(LaunchCommandTest, SigtermStopsTheTeamLikeSigint) {
  auto run = launch(sleeper("alpha"));
  const auto pids = started(*run, {"alpha"});
  run->signal(SIGTERM);
  const auto status = run->waitForExit(within(10));
  ASSERT_TRUE(status) << run->out();
  EXPECT_TRUE(status->success()) << run->out();
  EXPECT_THAT(run->out(), HasSubstr("[launch] SIGTERM: stopping the team\n"));
  EXPECT_TRUE(hasEnded(pids.at(0)));
}

TEST_F(LaunchCommandTest, AChildThatIgnoresSigintIsKilledAfterTheGracePeriod) {
  auto run =
      launch(sleeper("stubborn", "trap '' INT; ") + sleeper("meek"), {"--grace-seconds", "1"});
  const auto pids = started(*run, {"stubborn", "meek"});
  run->signal(SIGINT);
  ASSERT_TRUE(run->waitForOutput("[launch] meek killed by signal 2", within(10))) << run->out();
  const auto status = run->waitForExit(within(10));
  ASSERT_TRUE(status) << run->out();
  EXPECT_EQ(status->describe(), "exited with status 1");
  EXPECT_THAT(run->out(),
              HasSubstr("[launch] stubborn did not stop within 1 s: sending SIGKILL\n"));
  EXPECT_THAT(run->out(), HasSubstr("[launch] stubborn killed by signal 9 (SIGKILL)\n"));
  EXPECT_THAT(run->out(), HasSubstr("exit status 1: stubborn had to be killed\n"));
  for (const pid_t pid : pids) {
    EXPECT_TRUE(hasEnded(pid)) << pid;
  }
}

TEST_F(LaunchCommandTest, ASecondSigintKillsAtOnce) {
  auto run = launch(sleeper("stubborn", "trap '' INT; "), {"--grace-seconds", "600"});
  const auto pids = started(*run, {"stubborn"});
  run->signal(SIGINT);
  ASSERT_TRUE(run->waitForOutput("[launch] sending SIGINT to stubborn", within(10)));
  run->signal(SIGINT);
  const auto status = run->waitForExit(within(10));
  ASSERT_TRUE(status) << run->out();
  EXPECT_EQ(status->describe(), "exited with status 1");
  EXPECT_THAT(run->out(), HasSubstr("[launch] SIGINT again: killing stubborn\n"));
  EXPECT_TRUE(hasEnded(pids.at(0)));
}

TEST_F(LaunchCommandTest, KillingTheLauncherWithSigkillLeavesNoChildAlive) {
  auto run = launch(sleeper("alpha") + sleeper("beta"));
  const auto pids = started(*run, {"alpha", "beta"});
  run->signal(SIGKILL);
  const auto status = run->waitForExit(within(10));
  ASSERT_TRUE(status);
  EXPECT_EQ(status->describe(), "killed by signal 9 (SIGKILL)");
  for (const pid_t pid : pids) {
    EXPECT_TRUE(endsBy(pid, within(10))) << pid;
  }
}

TEST_F(LaunchCommandTest, ARequiredChildThatExitsStopsTheTeamWithExit1) {
  auto run = launch(sleeper("worker") +
                    "  - name: boss\n    required: true\n    command: [sh, -c, \"sleep 0.2\"]\n");
  const auto pids = started(*run, {"worker"});
  const auto status = run->waitForExit(within(10));
  ASSERT_TRUE(status) << run->out();
  EXPECT_EQ(status->describe(), "exited with status 1");
  EXPECT_THAT(run->out(), HasSubstr("[launch] boss is required: stopping the team\n"));
  EXPECT_TRUE(hasEnded(pids.at(0)));
}

TEST_F(LaunchCommandTest, AProgramThatCannotBeStartedIsReported) {
  auto run = launch("  - {name: ghost, command: [knowteam-no-such-program]}\n");
  const auto status = run->waitForExit(within(10));
  ASSERT_TRUE(status);
  EXPECT_EQ(status->describe(), "exited with status 1");
  EXPECT_THAT(run->out(), HasSubstr("[launch] ghost could not be started: cannot run "
                                    "'knowteam-no-such-program': No such file or directory\n"));
}

TEST_F(LaunchCommandTest, DryRunPrintsWhatWouldRunAndStartsNothing) {
  dir_.write("alpha.yaml", "name: alpha\n");
  const auto marker = dir_.path() / "started";
  auto run = launch(
      "  - {name: alpha, config: alpha.yaml, args: [--step]}\n"
      "  - {name: touch, command: [touch, " +
          marker.string() + "]}\n",
      {"--dry-run"});
  const auto status = run->waitForExit(within(10));
  ASSERT_TRUE(status);
  EXPECT_TRUE(status->success()) << run->err();
  EXPECT_THAT(run->out(), HasSubstr("alpha: " KNOWTEAM_BINARY " agent --config " +
                                    (dir_.path() / "alpha.yaml").string() + " --step\n"));
  EXPECT_THAT(run->out(), HasSubstr("touch: touch " + marker.string() + "\n"));
  EXPECT_FALSE(std::filesystem::exists(marker));
}

TEST_F(LaunchCommandTest, UsageErrorsExit2) {
  const auto file = dir_.write("team.yaml", "agents:\n  - {name: a, command: [true]}\n");
  for (const auto& args :
       std::vector<std::vector<std::string>>{{"launch", file.string(), "--color", "purple"},
                                             {"launch", file.string(), "--grace-seconds", "-1"},
                                             {"launch"},
                                             {"launch", (dir_.path() / "missing.yaml").string()}}) {
    LauncherRun run(args);
    const auto status = run.waitForExit(within(10));
    ASSERT_TRUE(status);
    EXPECT_EQ(status->describe(), "exited with status 2") << args.back() << "\n" << run.err();
  }
}

// A bad launch file: exit 1 with the place of the problem, and nothing started. Its other agent
// would leave a file behind if it ran.
struct BadFile {
  std::string name;
  std::string agent;  // the bad entry
  std::string error;  // part of the message
};

void PrintTo(const BadFile& file, std::ostream* out) {
  *out << file.name;
}

class BadLaunchFileTest : public ::testing::TestWithParam<BadFile> {
 protected:
  TestDirectory dir_;
};

TEST_P(BadLaunchFileTest, Exits1WithThePlaceOfTheProblemAndStartsNothing) {
  const auto marker = dir_.path() / "started";
  const auto file = dir_.write("team.yaml", "agents:\n  - {name: first, command: [touch, " +
                                                marker.string() + "]}\n" + GetParam().agent);
  LauncherRun run({"launch", file.string(), "--color", "never"});
  const auto status = run.waitForExit(within(10));
  ASSERT_TRUE(status);
  EXPECT_EQ(status->describe(), "exited with status 1");
  EXPECT_THAT(run.err(), HasSubstr("team.yaml:3:"));
  EXPECT_THAT(run.err(), HasSubstr(GetParam().error));
  EXPECT_THAT(run.out(), Not(HasSubstr("started")));
  EXPECT_FALSE(std::filesystem::exists(marker));
}

INSTANTIATE_TEST_SUITE_P(
    LaunchCommand, BadLaunchFileTest,
    ::testing::Values(
        BadFile{"UnknownKey", "  - {name: second, command: [true], respwan: true}\n",
                "[agents[1].respwan]: unknown key 'respwan' (did you mean 'respawn'?)"},
        BadFile{"MissingConfig", "  - {name: second, config: nowhere.yaml}\n",
                "[agents[1].config]: no such agent configuration"},
        BadFile{"DuplicateName", "  - {name: first, command: [true]}\n",
                "[agents[1].name]: name 'first' is already used (line 2)"},
        BadFile{"ConfigAndCommand", "  - {name: second, command: [true], config: x.yaml}\n",
                "[agents[1]]: give either 'config' or 'command', not both"}),
    [](const auto& instance) { return instance.param.name; });
