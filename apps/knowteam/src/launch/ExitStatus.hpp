#pragma once

#include <string>

namespace knowteam::launch {

// How a child ended: its exit status, the signal that killed it, or that it never ran.
struct ExitStatus {
  enum class Kind { exited, killed, notStarted, unknown };
  Kind kind = Kind::exited;
  int value = 0;  // the exit status or the signal number
  bool coreDumped = false;

  static ExitStatus fromWait(int waitStatus);  // a status from waitpid()
  static ExitStatus exited(int status) { return {Kind::exited, status, false}; }
  static ExitStatus killed(int signal) { return {Kind::killed, signal, false}; }
  static ExitStatus notStarted() { return {Kind::notStarted, 0, false}; }
  // It ended, but its status was lost (someone else reaped it).
  static ExitStatus unknown() { return {Kind::unknown, 0, false}; }

  bool success() const { return kind == Kind::exited && value == 0; }
  // "exited with status 3", "killed by signal 9 (SIGKILL)", "could not be started", "ended
  // with an unknown status".
  std::string describe() const;
};

}  // namespace knowteam::launch
