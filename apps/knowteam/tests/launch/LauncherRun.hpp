#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <sys/types.h>
#include <vector>

#include "launch/ChildProcess.hpp"
#include "launch/ExitStatus.hpp"

namespace knowteam::launch::test {

using SteadyTime = std::chrono::steady_clock::time_point;

// A deadline `seconds` from now: every wait in these tests ends by one.
SteadyTime within(double seconds);

// The real `knowteam <args>` as a child of the test (a ChildProcess, so the test's end kills it),
// its standard output and error collected. Every wait ends at its deadline.
class LauncherRun {
 public:
  explicit LauncherRun(std::vector<std::string> args);

  pid_t pid() const { return process_.pid(); }
  // Reads until its standard output holds `text`; false at the deadline or its end.
  bool waitForOutput(const std::string& text, SteadyTime deadline);
  // Reads its output to the end and reaps it; nullopt if it still runs at the deadline.
  std::optional<ExitStatus> waitForExit(SteadyTime deadline);
  void signal(int signal) { process_.signal(signal); }

  const std::string& out() const { return out_; }
  const std::string& err() const { return err_; }
  // The pid in "[launch] started <name> (pid N)"; nullopt if it has not been printed.
  std::optional<pid_t> pidOf(const std::string& name) const;

 private:
  // One round of poll() and reading; false at the deadline or once both pipes are closed.
  bool readSome(SteadyTime deadline);

  ChildProcess process_;
  std::string out_;
  std::string err_;
};

// What `child` writes on `stream` until it closes it (or the deadline).
std::string readToEnd(ChildProcess& child, OutputStream stream, SteadyTime deadline);
// How `child` ended; nullopt if it still runs at the deadline.
std::optional<ExitStatus> waitForEnd(ChildProcess& child, SteadyTime deadline);

// Whether `pid` has ended by `deadline` (gone, or a zombie nobody reaped). Waits on a pidfd, so
// it returns as soon as the process ends.
bool endsBy(pid_t pid, SteadyTime deadline);
// Whether `pid` has ended (gone or a zombie) now.
bool hasEnded(pid_t pid);

}  // namespace knowteam::launch::test
