#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "launch/TeamState.hpp"

using namespace knowteam;
using namespace knowteam::launch;
using namespace std::chrono_literals;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

namespace {

const TimePoint t0{};
const Duration kGrace = 5s;

ChildRules child(std::string name) {
  ChildRules rules;
  rules.name = std::move(name);
  return rules;
}

ChildRules respawning(std::string name, Duration delay, std::optional<std::uint64_t> max = {}) {
  ChildRules rules = child(std::move(name));
  rules.respawn = true;
  rules.respawnDelay = delay;
  rules.maxRespawns = max;
  return rules;
}

ChildRules required(std::string name) {
  ChildRules rules = child(std::move(name));
  rules.required = true;
  return rules;
}

}  // namespace

TEST(TeamState, StartsEveryChildAtOnceInFileOrder) {
  TeamState team({child("a"), child("b")}, t0, kGrace);
  EXPECT_THAT(team.dueToStart(t0), ElementsAre(0u, 1u));
  EXPECT_THAT(team.dueToStart(t0 + 1s), IsEmpty());
  EXPECT_EQ(team.running(), 2u);
  EXPECT_FALSE(team.finished());
}

TEST(TeamState, EndsWithExit0WhenEveryChildExitedWith0) {
  TeamState team({child("a"), child("b")}, t0, kGrace);
  team.dueToStart(t0);
  EXPECT_FALSE(team.ended(0, ExitStatus::exited(0), t0 + 1s).respawn);
  EXPECT_FALSE(team.finished());
  team.ended(1, ExitStatus::exited(0), t0 + 2s);
  EXPECT_TRUE(team.finished());
  EXPECT_EQ(team.exitCode(), 0);
  EXPECT_EQ(team.outcome(), "");
}

TEST(TeamState, EndsWithExit1NamingEveryChildThatFailed) {
  TeamState team({child("a"), child("b"), child("c")}, t0, kGrace);
  team.dueToStart(t0);
  team.ended(0, ExitStatus::exited(3), t0);
  team.ended(1, ExitStatus::killed(9), t0);
  team.ended(2, ExitStatus::exited(0), t0);
  EXPECT_TRUE(team.finished());
  EXPECT_EQ(team.exitCode(), 1);
  EXPECT_EQ(team.outcome(), "a exited with status 3; b killed by signal 9 (SIGKILL)");
}

TEST(TeamState, RespawnsAChildAfterItsDelayWhateverItsExitStatus) {
  TeamState team({respawning("a", 2s)}, t0, kGrace);
  team.dueToStart(t0);
  const auto after = team.ended(0, ExitStatus::exited(0), t0 + 1s);
  EXPECT_TRUE(after.respawn);
  EXPECT_EQ(after.delay, 2s);
  EXPECT_EQ(after.respawns, 1u);
  EXPECT_EQ(team.nextWakeUp(), t0 + 3s);
  EXPECT_THAT(team.dueToStart(t0 + 2999ms), IsEmpty());
  EXPECT_THAT(team.dueToStart(t0 + 3s), ElementsAre(0u));
  EXPECT_EQ(team.ended(0, ExitStatus::exited(1), t0 + 4s).respawns, 2u);
  EXPECT_FALSE(team.finished());
}

TEST(TeamState, RespawnsWithoutLimitWhenNoMaxRespawnsIsGiven) {
  TeamState team({respawning("a", 0s)}, t0, kGrace);
  for (std::uint64_t n = 1; n <= 1000; ++n) {
    ASSERT_THAT(team.dueToStart(t0), ElementsAre(0u));
    ASSERT_EQ(team.ended(0, ExitStatus::killed(11), t0).respawns, n);
  }
  EXPECT_FALSE(team.finished());
}

TEST(TeamState, StopsRespawningAfterMaxRespawnsAndCountsTheLastExit) {
  TeamState team({respawning("a", 0s, 2)}, t0, kGrace);
  for (int run = 0; run < 2; ++run) {
    team.dueToStart(t0);
    ASSERT_TRUE(team.ended(0, ExitStatus::exited(4), t0).respawn);
  }
  team.dueToStart(t0);
  const auto last = team.ended(0, ExitStatus::exited(4), t0);
  EXPECT_FALSE(last.respawn);
  EXPECT_TRUE(last.outOfRespawns);
  EXPECT_EQ(last.respawns, 2u);
  EXPECT_TRUE(team.finished());
  EXPECT_EQ(team.outcome(), "a exited with status 4");
}

TEST(TeamState, MaxRespawns0NeverRespawns) {
  TeamState team({respawning("a", 0s, 0)}, t0, kGrace);
  team.dueToStart(t0);
  EXPECT_TRUE(team.ended(0, ExitStatus::exited(0), t0).outOfRespawns);
  EXPECT_TRUE(team.finished());
  EXPECT_EQ(team.exitCode(), 0);
}

TEST(TeamState, NeverRespawnsAChildThatCouldNotBeStarted) {
  TeamState team({respawning("a", 0s)}, t0, kGrace);
  team.dueToStart(t0);
  const auto after = team.ended(0, ExitStatus::notStarted(), t0);
  EXPECT_FALSE(after.respawn);
  EXPECT_TRUE(team.finished());
  EXPECT_EQ(team.outcome(), "a could not be started");
}

TEST(TeamState, ARequiredChildThatEndsStopsTheTeamWithExit1EvenAfterExit0) {
  TeamState team({child("a"), required("b")}, t0, kGrace);
  team.dueToStart(t0);
  const auto after = team.ended(1, ExitStatus::exited(0), t0 + 1s);
  EXPECT_TRUE(after.stopTeam);
  EXPECT_TRUE(team.stopping());
  EXPECT_EQ(team.nextWakeUp(), t0 + 1s + kGrace);
  team.ended(0, ExitStatus::killed(2), t0 + 2s);  // it obeyed SIGINT
  EXPECT_TRUE(team.finished());
  EXPECT_EQ(team.exitCode(), 1);
  EXPECT_EQ(team.outcome(), "required agent b exited with status 0");
}

TEST(TeamState, ARequiredRespawningChildStopsTheTeamOnlyWhenOutOfRespawns) {
  ChildRules rules = respawning("b", 1s, 1);
  rules.required = true;
  TeamState team({child("a"), rules}, t0, kGrace);
  team.dueToStart(t0);
  EXPECT_FALSE(team.ended(1, ExitStatus::exited(1), t0).stopTeam);
  team.dueToStart(t0 + 1s);
  const auto after = team.ended(1, ExitStatus::exited(1), t0 + 2s);
  EXPECT_TRUE(after.outOfRespawns);
  EXPECT_TRUE(after.stopTeam);
  EXPECT_THAT(team.outcome(), HasSubstr("required agent b exited with status 1"));
}

TEST(TeamState, AStopSignalCancelsPendingRespawns) {
  TeamState team({respawning("a", 10s), child("b")}, t0, kGrace);
  team.dueToStart(t0);
  team.ended(0, ExitStatus::exited(0), t0);
  EXPECT_EQ(team.signalled(t0 + 1s), TeamState::OnSignal::stop);
  EXPECT_THAT(team.dueToStart(t0 + 20s), IsEmpty());
  team.ended(1, ExitStatus::killed(2), t0 + 2s);
  EXPECT_TRUE(team.finished());
}

TEST(TeamState, ExitsDuringAStopDoNotCountAgainstTheTeam) {
  TeamState team({child("a"), respawning("b", 0s), required("c")}, t0, kGrace);
  team.dueToStart(t0);
  team.signalled(t0);
  EXPECT_FALSE(team.ended(0, ExitStatus::exited(130), t0).stopTeam);
  EXPECT_FALSE(team.ended(1, ExitStatus::killed(2), t0).respawn);
  EXPECT_FALSE(team.ended(2, ExitStatus::exited(1), t0).stopTeam);
  EXPECT_TRUE(team.finished());
  EXPECT_EQ(team.exitCode(), 0);
}

TEST(TeamState, AFailureBeforeTheStopStillCounts) {
  TeamState team({child("a"), child("b")}, t0, kGrace);
  team.dueToStart(t0);
  team.ended(0, ExitStatus::exited(2), t0);
  team.signalled(t0 + 1s);
  team.ended(1, ExitStatus::killed(2), t0 + 1s);
  EXPECT_EQ(team.exitCode(), 1);
  EXPECT_EQ(team.outcome(), "a exited with status 2");
}

TEST(TeamState, TheKillIsDueWhenTheGracePeriodIsOver) {
  TeamState team({child("a"), child("b")}, t0, kGrace);
  team.dueToStart(t0);
  team.signalled(t0 + 1s);
  team.ended(0, ExitStatus::killed(2), t0 + 2s);
  EXPECT_FALSE(team.killDue(t0 + 1s + kGrace - 1ms));
  EXPECT_EQ(team.nextWakeUp(), t0 + 1s + kGrace);
  EXPECT_TRUE(team.killDue(t0 + 1s + kGrace));
  team.killing();
  EXPECT_FALSE(team.killDue(t0 + 1s + kGrace));
  EXPECT_EQ(team.nextWakeUp(), std::nullopt);
  team.ended(1, ExitStatus::killed(9), t0 + 1s + kGrace);
  EXPECT_TRUE(team.finished());
  EXPECT_EQ(team.exitCode(), 1);
  EXPECT_EQ(team.outcome(), "b had to be killed");
}

TEST(TeamState, NoKillIsDueWhenEveryChildStoppedInTime) {
  TeamState team({child("a")}, t0, kGrace);
  team.dueToStart(t0);
  team.signalled(t0);
  team.ended(0, ExitStatus::exited(0), t0 + 1s);
  EXPECT_FALSE(team.killDue(t0 + 1h));
  EXPECT_EQ(team.exitCode(), 0);
}

TEST(TeamState, ASecondSignalMakesTheKillDueAtOnce) {
  TeamState team({child("a")}, t0, kGrace);
  team.dueToStart(t0);
  EXPECT_EQ(team.signalled(t0), TeamState::OnSignal::stop);
  EXPECT_EQ(team.signalled(t0 + 1s), TeamState::OnSignal::kill);
  EXPECT_TRUE(team.killDue(t0 + 1s));
}

TEST(TeamState, AZeroGracePeriodKillsRightAfterSigint) {
  TeamState team({child("a")}, t0, Duration::zero());
  team.dueToStart(t0);
  team.signalled(t0);
  EXPECT_TRUE(team.killDue(t0));
}
