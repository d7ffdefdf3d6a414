#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <sys/types.h>
#include <vector>

namespace knowteam::test {

using SteadyTime = std::chrono::steady_clock::time_point;

// A process a test starts and owns: its standard output comes back through a pipe, line by
// line; its standard error is appended to a file; its standard input is /dev/null. The
// destructor kills it (SIGKILL) if it still runs and reaps it, so a failing test leaves no
// process behind. Every wait is bounded by a deadline and ends as soon as its condition holds.
class ChildProcess {
 public:
  struct Options {
    std::vector<std::string> argv;              // argv[0]: the program's path
    std::map<std::string, std::string> setEnv;  // added to (or replacing in) the environment
    std::vector<std::string> unsetEnvPrefixes;  // variables starting with these are left out
    std::filesystem::path stderrFile;
  };

  explicit ChildProcess(const Options& options);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  // False once it has ended (waitpid with WNOHANG: never waits).
  bool running();
  // Reads its output until a line (after those an earlier call returned) satisfies `wanted`;
  // nullopt if it closes its output (it ended) or the deadline passes first.
  std::optional<std::string> waitForLine(const std::function<bool(const std::string&)>& wanted,
                                         SteadyTime deadline);
  // SIGTERM, then its output to the end, and reaps it. False if it was still running at the
  // deadline (then it is killed).
  bool stop(SteadyTime deadline);
  // Reads its output to the end and reaps it, for a process that is ending (killed, crashed).
  void reap(SteadyTime deadline);

  // Its standard output as far as it was read.
  const std::string& output() const { return output_; }
  // "running", "exited with 0", "killed by signal 9".
  std::string exitDescription() const;
  bool killedBy(int signal) const;

 private:
  bool readSome(SteadyTime deadline);  // false once the output is closed or at the deadline
  // Reaps it once it has ended; at the deadline it is killed first.
  void waitForExit(SteadyTime deadline);

  pid_t pid_ = -1;
  int exited_ = -1;  // pidfd: readable once the process has ended
  int out_ = -1;
  bool closed_ = false;
  std::string output_;
  std::size_t scanned_ = 0;  // output_ up to here has been searched by waitForLine
  std::optional<int> status_;
};

}  // namespace knowteam::test
