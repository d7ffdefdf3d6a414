#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <csignal>
#include <memory>
#include <poll.h>
#include <thread>
#include <unistd.h>

#include "LauncherRun.hpp"
#include "knowteam/core/Error.hpp"
#include "launch/ChildProcess.hpp"

using namespace knowteam;
using namespace knowteam::launch;
using namespace knowteam::launch::test;
using ::testing::HasSubstr;

namespace {

ChildSpec shell(const std::string& script, std::map<std::string, std::string> env = {}) {
  return ChildSpec{{"sh", "-c", script}, std::move(env)};
}

}  // namespace

TEST(ChildProcess, SaysWhyAProgramThatIsNotThereCannotRun) {
  try {
    ChildProcess child(ChildSpec{{"knowteam-no-such-program", "x"}, {}});
    FAIL() << "started pid " << child.pid();
  } catch (const SystemError& e) {
    EXPECT_EQ(e.message(), "cannot run 'knowteam-no-such-program': No such file or directory");
  }
}

TEST(ChildProcess, KeepsStandardOutputAndErrorApartAndReadsNothingFromStandardInput) {
  ChildProcess child(
      shell("echo \"$KT_GREETING\"; cat; echo oops >&2; echo end", {{"KT_GREETING", "hello"}}));
  const auto deadline = within(10);
  EXPECT_EQ(readToEnd(child, OutputStream::out, deadline), "hello\nend\n");
  EXPECT_EQ(readToEnd(child, OutputStream::err, deadline), "oops\n");
  const auto status = waitForEnd(child, deadline);
  ASSERT_TRUE(status);
  EXPECT_TRUE(status->success());
}

TEST(ChildProcess, ReportsTheExitStatusOrTheSignal) {
  ChildProcess exits(shell("exit 3"));
  ChildProcess killed(shell("kill -KILL $$"));
  const auto deadline = within(10);
  EXPECT_EQ(waitForEnd(exits, deadline)->describe(), "exited with status 3");
  EXPECT_EQ(waitForEnd(killed, deadline)->describe(), "killed by signal 9 (SIGKILL)");
}

TEST(ChildProcess, RunsInAProcessGroupOfItsOwn) {
  ChildProcess child(shell("exec sleep 30"));
  EXPECT_EQ(::getpgid(child.pid()), child.pid());
  EXPECT_NE(::getpgid(child.pid()), ::getpgrp());
}

TEST(ChildProcess, TheDestructorKillsAndReapsARunningChild) {
  pid_t pid = 0;
  {
    ChildProcess child(shell("exec sleep 30"));
    pid = child.pid();
  }
  EXPECT_TRUE(hasEnded(pid));
  EXPECT_EQ(::kill(pid, 0), -1);  // reaped: no zombie left either
}

TEST(ChildProcess, KillsWhatTheChildLeftInItsProcessGroupWhenItEnds) {
  ChildProcess child(shell("sleep 30 >/dev/null 2>&1 & echo $!"));
  const std::string out = readToEnd(child, OutputStream::out, within(10));
  ASSERT_FALSE(out.empty());
  const auto leftover = static_cast<pid_t>(std::stol(out));
  ASSERT_TRUE(waitForEnd(child, within(10)));
  EXPECT_TRUE(endsBy(leftover, within(10)));
}

TEST(ChildProcess, DiesWithTheThreadThatStartedIt) {
  std::unique_ptr<ChildProcess> child;
  std::thread([&child] { child = std::make_unique<ChildProcess>(shell("exec sleep 30")); }).join();
  const auto status = waitForEnd(*child, within(10));
  ASSERT_TRUE(status);
  EXPECT_EQ(status->describe(), "killed by signal 9 (SIGKILL)");
}

TEST(ChildProcess, SignalsReachItsWholeProcessGroup) {
  ChildProcess child(
      shell("trap 'echo got INT; exit 0' INT; echo ready; while :; do sleep 0.05; done"));
  const auto deadline = within(10);
  std::string out;
  while (out.find("ready\n") == std::string::npos && child.fd(OutputStream::out) >= 0 &&
         std::chrono::steady_clock::now() < deadline) {
    pollfd fd{child.fd(OutputStream::out), POLLIN, 0};
    ::poll(&fd, 1, 100);
    out += child.read(OutputStream::out);
  }
  child.signal(SIGINT);
  out += readToEnd(child, OutputStream::out, deadline);
  EXPECT_THAT(out, HasSubstr("got INT"));
  const auto status = waitForEnd(child, deadline);
  ASSERT_TRUE(status);
  EXPECT_TRUE(status->success());
}
