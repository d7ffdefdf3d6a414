#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ChildRules.hpp"
#include "ExitStatus.hpp"
#include "knowteam/core/Time.hpp"

namespace knowteam::launch {

// The rules of a launched team as a state machine over time points it is given: who is due to
// start, what follows when one ends (respawn, stop the team), when the grace period of a stop is
// over, and the exit code. It starts no process and reads no clock, so the rules are tested
// without processes or waiting; the Supervisor drives it with real processes and real time.
class TeamState {
 public:
  // Every child is due at `start`; a stop waits `grace` before SIGKILL.
  TeamState(std::vector<ChildRules> children, TimePoint start, Duration grace);

  std::size_t size() const { return children_.size(); }
  const ChildRules& rules(std::size_t child) const { return children_[child].rules; }
  Duration grace() const { return grace_; }

  // Children whose (re)start is due at `now`, in file order. Each is handed out once and counts
  // as running from then on; one that cannot be started is reported to ended() as notStarted.
  std::vector<std::size_t> dueToStart(TimePoint now);

  // What follows the end of a child.
  struct AfterEnd {
    bool respawn = false;  // it is due again after `delay`
    Duration delay{};
    std::uint64_t respawns = 0;  // the respawns it has had, this one included
    bool outOfRespawns = false;  // it would respawn, but has had its maxRespawns
    bool stopTeam = false;       // it was required: the team is stopping now
  };
  // A running child ended. One that could not be started is never started again: the program
  // that was not there will not be there a second later either.
  AfterEnd ended(std::size_t child, ExitStatus status, TimePoint now);

  // A stop signal (SIGINT, SIGTERM, SIGHUP) arrived. The first stops the team: pending respawns
  // are cancelled and every running child is to be sent SIGINT, and killed when the grace period
  // is over. A later one makes the kill due at once.
  enum class OnSignal { stop, kill };
  OnSignal signalled(TimePoint now);

  bool stopping() const { return stop_ != StopReason::none; }
  // SIGKILL is due for every child still running (once: killing() records that it was sent).
  bool killDue(TimePoint now) const;
  void killing();

  bool isRunning(std::size_t child) const { return children_[child].phase == Phase::running; }
  std::size_t running() const;
  // The earliest time something is due (a respawn, the end of the grace period); nullopt: none.
  std::optional<TimePoint> nextWakeUp() const;
  // Nothing runs and nothing waits to respawn.
  bool finished() const;

  // 1 if a required child ended, a child had to be killed, or a child that ended for good
  // before a stop began did not exit with 0; else 0. (Exits during a stop do not count: a child
  // stopped by SIGINT reports that, as roslaunch users expect a clean Ctrl-C to end with 0.)
  int exitCode() const;
  // Why exitCode() is 1, for the last line of the log ("required agent alpha ended"); empty if 0.
  std::string outcome() const;

 private:
  enum class Phase { waiting, running, done };
  enum class StopReason { none, signal, required };
  struct Child {
    ChildRules rules;
    Phase phase = Phase::waiting;
    TimePoint due;
    std::uint64_t respawns = 0;
    std::optional<ExitStatus> failure;  // how it ended for good unsuccessfully, before a stop
  };

  void endForGood(Child& child, ExitStatus status, AfterEnd& after, TimePoint now);
  void beginStop(StopReason reason, TimePoint now);

  std::vector<Child> children_;
  Duration grace_;
  StopReason stop_ = StopReason::none;
  std::optional<std::size_t> requiredEnd_;  // the required child whose end stopped the team
  ExitStatus requiredStatus_;
  TimePoint killAt_;
  bool killSent_ = false;
  std::vector<std::string> killed_;
};

}  // namespace knowteam::launch
