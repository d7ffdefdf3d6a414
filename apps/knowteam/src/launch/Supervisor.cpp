#include "Supervisor.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <poll.h>

#include "knowteam/core/Error.hpp"

namespace knowteam::launch {

namespace {

TimePoint now() {
  return std::chrono::steady_clock::now();
}

std::string seconds(Duration d) {
  return fmt::format("{:g} s", toSeconds(d));
}

std::string signalName(int signal) {
  const char* name = ::sigabbrev_np(signal);
  return name != nullptr ? std::string("SIG") + name : "signal " + std::to_string(signal);
}

// Milliseconds from `from` to `until`, rounded up, within [0, most].
int millisecondsUntil(std::optional<TimePoint> until, TimePoint from, int most) {
  if (!until) {
    return most;
  }
  const auto left = std::chrono::ceil<std::chrono::milliseconds>(*until - from).count();
  return static_cast<int>(std::clamp<std::int64_t>(left, 0, most));
}

}  // namespace

Supervisor::Supervisor(std::string team, std::vector<TeamMember> members, LogMux& log,
                       Duration grace)
    : team_(std::move(team)), members_(std::move(members)), log_(log), grace_(grace) {
  for (const auto& member : members_) {
    sources_.push_back(log_.addSource(member.rules.name));
  }
  processes_.resize(members_.size());
}

Supervisor::~Supervisor() = default;  // ChildProcess kills and reaps what still runs

int Supervisor::run(StopSignals* signals) {
  std::vector<ChildRules> rules;
  for (const auto& member : members_) {
    rules.push_back(member.rules);
  }
  state_.emplace(std::move(rules), now(), grace_);
  log_.note(fmt::format("starting team {} ({} processes)", team_, members_.size()));
  for (;;) {
    const TimePoint t = now();
    for (const auto member : state_->dueToStart(t)) {
      start(member, t);
    }
    if (state_->killDue(t)) {
      killRunning(true);
    }
    if (state_->finished()) {
      break;
    }
    waitForEvents(signals, t);
    reapEnded(now());
  }
  const std::string outcome = state_->outcome();
  log_.note(fmt::format("team {} ended, exit status {}{}", team_, state_->exitCode(),
                        outcome.empty() ? "" : ": " + outcome));
  return state_->exitCode();
}

void Supervisor::start(std::size_t member, TimePoint t) {
  try {
    processes_[member] = std::make_unique<ChildProcess>(members_[member].spec);
    log_.note(fmt::format("started {} (pid {})", nameOf(member), processes_[member]->pid()));
  } catch (const Error& e) {
    log_.note(nameOf(member) + " could not be started: " + e.message());
    ended(member, ExitStatus::notStarted(), t);
  }
}

Supervisor::PollSet Supervisor::pollSet(StopSignals* signals) const {
  PollSet set;
  if (signals != nullptr) {
    set.fds.push_back({signals->fd(), POLLIN, 0});
  }
  for (std::size_t m = 0; m < processes_.size(); ++m) {
    if (!processes_[m]) {
      continue;
    }
    for (const auto stream : {OutputStream::out, OutputStream::err}) {
      if (processes_[m]->fd(stream) >= 0) {
        set.fds.push_back({processes_[m]->fd(stream), POLLIN, 0});
        set.outputs.push_back({set.fds.size() - 1, m, stream});
      }
    }
    // Its pidfd only wakes the loop; reapEnded() looks. Without one, look now and then.
    if (processes_[m]->exitFd() >= 0) {
      set.fds.push_back({processes_[m]->exitFd(), POLLIN, 0});
    } else {
      set.mostMilliseconds = 50;
    }
  }
  return set;
}

void Supervisor::waitForEvents(StopSignals* signals, TimePoint t) {
  PollSet set = pollSet(signals);
  const int timeout = millisecondsUntil(state_->nextWakeUp(), t, set.mostMilliseconds);
  if (::poll(set.fds.data(), set.fds.size(), timeout) < 0 && errno != EINTR) {
    throw SystemError(std::string("poll: ") + std::strerror(errno));
  }
  if (signals != nullptr && (set.fds[0].revents & POLLIN) != 0) {
    for (const int signal : signals->take()) {
      onSignal(signal, now());
    }
  }
  for (const auto& output : set.outputs) {
    if (set.fds[output.fd].revents != 0) {
      read(output.member, output.stream);
    }
  }
}

void Supervisor::onSignal(int signal, TimePoint t) {
  if (state_->signalled(t) == TeamState::OnSignal::stop) {
    log_.note(signalName(signal) + ": stopping the team");
    stopRunning();
  } else {
    log_.note(signalName(signal) + " again: killing " + runningNames());
    killRunning(false);
  }
}

void Supervisor::read(std::size_t member, OutputStream stream) {
  ChildProcess& process = *processes_[member];
  const std::string bytes = process.read(stream);
  log_.write(sources_[member], stream, bytes);
  if (process.fd(stream) < 0) {
    log_.flush(sources_[member], stream);
  }
}

void Supervisor::reapEnded(TimePoint t) {
  for (std::size_t m = 0; m < processes_.size(); ++m) {
    if (!processes_[m]) {
      continue;
    }
    const auto status = processes_[m]->reapIfEnded();
    if (!status) {
      continue;
    }
    for (const auto stream : {OutputStream::out, OutputStream::err}) {
      for (auto bytes = processes_[m]->read(stream); !bytes.empty();
           bytes = processes_[m]->read(stream)) {
        log_.write(sources_[m], stream, bytes);
      }
      log_.flush(sources_[m], stream);
    }
    processes_[m].reset();
    log_.note(nameOf(m) + " " + status->describe());
    ended(m, *status, t);
  }
}

void Supervisor::ended(std::size_t member, ExitStatus status, TimePoint t) {
  const auto after = state_->ended(member, status, t);
  if (after.respawn) {
    const auto& max = members_[member].rules.maxRespawns;
    log_.note(fmt::format("respawning {} in {}{}", nameOf(member), seconds(after.delay),
                          max ? fmt::format(" (respawn {} of {})", after.respawns, *max) : ""));
  }
  if (after.outOfRespawns) {
    log_.note(fmt::format("{} has had its maxRespawns ({}): not respawning it again",
                          nameOf(member), after.respawns));
  }
  if (after.stopTeam) {
    log_.note(nameOf(member) + " is required: stopping the team");
    stopRunning();
  }
}

void Supervisor::stopRunning() {
  if (state_->running() == 0) {
    return;
  }
  log_.note(fmt::format("sending SIGINT to {}; waiting up to {}", runningNames(), seconds(grace_)));
  for (std::size_t m = 0; m < processes_.size(); ++m) {
    if (processes_[m]) {
      processes_[m]->signal(SIGINT);
    }
  }
}

void Supervisor::killRunning(bool graceOver) {
  for (std::size_t m = 0; m < processes_.size(); ++m) {
    if (processes_[m]) {
      if (graceOver) {
        log_.note(
            fmt::format("{} did not stop within {}: sending SIGKILL", nameOf(m), seconds(grace_)));
      }
      processes_[m]->signal(SIGKILL);
    }
  }
  state_->killing();
}

std::string Supervisor::runningNames() const {
  std::string names;
  for (std::size_t m = 0; m < processes_.size(); ++m) {
    if (processes_[m]) {
      names += (names.empty() ? "" : ", ") + nameOf(m);
    }
  }
  return names;
}

}  // namespace knowteam::launch
