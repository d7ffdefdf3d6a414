#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <condition_variable>
#include <csignal>
#include <mutex>
#include <pthread.h>
#include <regex>
#include <sstream>
#include <thread>

#include "LauncherRun.hpp"
#include "launch/LogMux.hpp"
#include "launch/StopSignals.hpp"
#include "launch/Supervisor.hpp"

using namespace knowteam;
using namespace knowteam::launch;
using namespace knowteam::launch::test;
using namespace std::chrono_literals;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

// Bounds a supervisor run: if it has not finished in time, SIGTERM to this process, which the
// run's StopSignals takes as a stop request, so a broken supervisor fails the test, not hangs it.
class Watchdog {
 public:
  explicit Watchdog(std::chrono::seconds limit)
      : thread_([this, limit] {
          sigset_t all;
          sigfillset(&all);
          ::pthread_sigmask(SIG_BLOCK, &all, nullptr);
          std::unique_lock lock(mutex_);
          if (!done_changed_.wait_for(lock, limit, [this] { return done_; })) {
            fired_ = true;
            ::kill(::getpid(), SIGTERM);
          }
        }) {}
  ~Watchdog() {
    {
      std::lock_guard lock(mutex_);
      done_ = true;
    }
    done_changed_.notify_one();
    thread_.join();
  }
  bool fired() {
    std::lock_guard lock(mutex_);
    return fired_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable done_changed_;
  bool done_ = false;
  bool fired_ = false;
  std::thread thread_;
};

struct TeamRun {
  int code = -1;
  std::string out;
  std::string err;
};

TeamRun runTeam(std::vector<TeamMember> members, Duration grace = 10s) {
  std::ostringstream out;
  std::ostringstream err;
  LogMux log(out, err, false, false);
  StopSignals signals;  // before the watchdog's thread: it blocks them too
  Supervisor supervisor("test", std::move(members), log, grace);
  Watchdog watchdog(30s);
  TeamRun run;
  run.code = supervisor.run(&signals);
  EXPECT_FALSE(watchdog.fired()) << "the team did not end by itself:\n" << out.str();
  run.out = out.str();
  run.err = err.str();
  return run;
}

TeamMember shell(std::string name, std::string script) {
  TeamMember member;
  member.rules.name = std::move(name);
  member.spec.argv = {"sh", "-c", std::move(script)};
  return member;
}

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) {
    ++n;
  }
  return n;
}

pid_t startedPid(const std::string& out, const std::string& name) {
  std::smatch match;
  const std::regex started("\\[launch\\] started " + name + " \\(pid ([0-9]+)\\)");
  return std::regex_search(out, match, started) ? static_cast<pid_t>(std::stol(match[1])) : -1;
}

}  // namespace

TEST(Supervisor, PrefixesEachLineWithTheNameOfTheChildThatWroteIt) {
  const auto run = runTeam({shell("alpha", "echo one; echo two"), shell("beta", "echo three >&2")});
  EXPECT_EQ(run.code, 0);
  EXPECT_THAT(run.out, HasSubstr("[alpha] one\n[alpha] two\n"));
  EXPECT_THAT(run.err, HasSubstr("[beta] three\n"));
  EXPECT_THAT(run.out, HasSubstr("[launch] started alpha (pid "));
  EXPECT_THAT(run.out, HasSubstr("[launch] started beta (pid "));
  EXPECT_THAT(run.out, HasSubstr("[launch] alpha exited with status 0\n"));
  EXPECT_THAT(run.out, HasSubstr("[launch] team test ended, exit status 0\n"));
}

TEST(Supervisor, PrintsAPartialLastLineBeforeSayingTheChildEnded) {
  const auto run = runTeam({shell("alpha", "printf 'no newline'")});
  EXPECT_THAT(run.out, HasSubstr("[alpha] no newline\n[launch] alpha exited with status 0\n"));
}

TEST(Supervisor, RespawnsAChildUntilItHasHadItsMaxRespawns) {
  auto member = shell("alpha", "echo run");
  member.rules.respawn = true;
  member.rules.respawnDelay = 10ms;
  member.rules.maxRespawns = 3;
  const auto run = runTeam({member});
  EXPECT_EQ(count(run.out, "[alpha] run\n"), 4u);
  EXPECT_EQ(count(run.out, "[launch] started alpha"), 4u);
  EXPECT_THAT(run.out, HasSubstr("[launch] respawning alpha in 0.01 s (respawn 1 of 3)\n"));
  EXPECT_THAT(run.out, HasSubstr("[launch] respawning alpha in 0.01 s (respawn 3 of 3)\n"));
  EXPECT_THAT(run.out,
              HasSubstr("[launch] alpha has had its maxRespawns (3): not respawning it again\n"));
  EXPECT_EQ(run.code, 0);
}

TEST(Supervisor, ARequiredChildThatEndsStopsTheOthersAndTheExitStatusIs1) {
  auto required = shell("boss", "exit 0");
  required.rules.required = true;
  const auto start = std::chrono::steady_clock::now();
  const auto run = runTeam({shell("worker", "exec sleep 30"), required});
  EXPECT_LT(std::chrono::steady_clock::now() - start, 10s);  // SIGINT, not the grace period
  EXPECT_EQ(run.code, 1);
  EXPECT_THAT(run.out, HasSubstr("[launch] boss is required: stopping the team\n"));
  EXPECT_THAT(run.out, HasSubstr("[launch] sending SIGINT to worker; waiting up to 10 s\n"));
  EXPECT_THAT(run.out, HasSubstr("[launch] worker killed by signal 2 (SIGINT)\n"));
  EXPECT_THAT(run.out, HasSubstr("exit status 1: required agent boss exited with status 0\n"));
  EXPECT_THAT(run.out, Not(HasSubstr("SIGKILL")));
  const pid_t worker = startedPid(run.out, "worker");
  ASSERT_GT(worker, 0);
  EXPECT_TRUE(hasEnded(worker));
}

TEST(Supervisor, ExitsWith1WhenAChildFailedAndSaysWhich) {
  const auto run = runTeam({shell("good", "exit 0"), shell("bad", "exit 3")});
  EXPECT_EQ(run.code, 1);
  EXPECT_THAT(run.out, HasSubstr("[launch] bad exited with status 3\n"));
  EXPECT_THAT(run.out, HasSubstr("exit status 1: bad exited with status 3\n"));
}

TEST(Supervisor, ReportsAProgramThatCannotBeStartedAndGoesOnWithTheOthers) {
  TeamMember missing;
  missing.rules.name = "ghost";
  missing.rules.respawn = true;
  missing.spec.argv = {"knowteam-no-such-program"};
  const auto run = runTeam({missing, shell("alpha", "echo fine")});
  EXPECT_EQ(run.code, 1);
  EXPECT_THAT(run.out, HasSubstr("[launch] ghost could not be started: cannot run "
                                 "'knowteam-no-such-program': No such file or directory\n"));
  EXPECT_THAT(run.out, HasSubstr("[alpha] fine\n"));
  EXPECT_THAT(run.out, Not(HasSubstr("127")));
  EXPECT_THAT(run.out, Not(HasSubstr("respawning ghost")));
}

TEST(Supervisor, AStopSignalStopsEveryChildAndTheExitStatusIs0) {
  // The second child asks the launcher (this test) to stop, as a Ctrl-C would.
  const auto run =
      runTeam({shell("alpha", "exec sleep 30"), shell("beta", "kill -TERM $PPID; exec sleep 30")});
  EXPECT_EQ(run.code, 0);
  EXPECT_THAT(run.out, HasSubstr("[launch] SIGTERM: stopping the team\n"));
  EXPECT_THAT(run.out, HasSubstr("[launch] sending SIGINT to alpha, beta; waiting up to 10 s\n"));
  EXPECT_THAT(run.out, Not(HasSubstr("SIGKILL")));
  EXPECT_TRUE(hasEnded(startedPid(run.out, "alpha")));
  EXPECT_TRUE(hasEnded(startedPid(run.out, "beta")));
}

TEST(Supervisor, KillsAChildThatIgnoresSigintWhenTheGracePeriodIsOver) {
  const auto run =
      runTeam({shell("stubborn", "trap '' INT; kill -TERM $PPID; exec sleep 30")}, 200ms);
  EXPECT_EQ(run.code, 1);
  EXPECT_THAT(run.out, HasSubstr("[launch] stubborn did not stop within 0.2 s: sending SIGKILL\n"));
  EXPECT_THAT(run.out, HasSubstr("[launch] stubborn killed by signal 9 (SIGKILL)\n"));
  EXPECT_THAT(run.out, HasSubstr("exit status 1: stubborn had to be killed\n"));
}
