#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <poll.h>
#include <string>
#include <vector>

#include "ChildProcess.hpp"
#include "LogMux.hpp"
#include "StopSignals.hpp"
#include "TeamMember.hpp"
#include "TeamState.hpp"
#include "knowteam/core/Time.hpp"

namespace knowteam::launch {

// Runs a team: starts every member, prints their output through the LogMux, respawns them,
// stops them all together (SIGINT, then SIGKILL after the grace period) on a stop signal or
// when a required one ends. One thread, one poll() loop over the children's pipes, their pidfds
// and the stop signals; the rules are TeamState's.
class Supervisor {
 public:
  Supervisor(std::string team, std::vector<TeamMember> members, LogMux& log, Duration grace);
  ~Supervisor();
  Supervisor(const Supervisor&) = delete;
  Supervisor& operator=(const Supervisor&) = delete;

  // Supervises the team until every member has ended for good; returns the exit code
  // (TeamState::exitCode). `signals` (may be null) is where stop requests come from.
  int run(StopSignals* signals);

 private:
  // What one poll() waits for: the stop signals, the members' pipes and pidfds.
  struct PollSet {
    struct Output {
      std::size_t fd;  // index in fds
      std::size_t member;
      OutputStream stream;
    };
    std::vector<pollfd> fds;
    std::vector<Output> outputs;
    int mostMilliseconds = 1000;  // a bound, so that nothing is missed for long whatever happens
  };

  void start(std::size_t member, TimePoint now);
  PollSet pollSet(StopSignals* signals) const;
  void waitForEvents(StopSignals* signals, TimePoint now);
  void onSignal(int signal, TimePoint now);
  void read(std::size_t member, OutputStream stream);
  void reapEnded(TimePoint now);
  void ended(std::size_t member, ExitStatus status, TimePoint now);
  void stopRunning();
  // SIGKILL to every running member; `graceOver`: say for each that it did not stop in time.
  void killRunning(bool graceOver);
  std::string runningNames() const;
  const std::string& nameOf(std::size_t member) const { return members_[member].rules.name; }

  std::string team_;
  std::vector<TeamMember> members_;
  LogMux& log_;
  Duration grace_;
  std::optional<TeamState> state_;
  std::vector<std::size_t> sources_;                      // per member: its LogMux source
  std::vector<std::unique_ptr<ChildProcess>> processes_;  // per member: while it runs
};

}  // namespace knowteam::launch
