#pragma once

#include <map>
#include <optional>
#include <string>
#include <sys/types.h>
#include <vector>

#include "ExitStatus.hpp"
#include "FileDescriptor.hpp"
#include "OutputStream.hpp"

namespace knowteam::launch {

// What to run.
struct ChildSpec {
  std::vector<std::string> argv;           // argv[0]: a path, or a name looked up on PATH
  std::map<std::string, std::string> env;  // added to (or replacing in) the launcher's environment
};

// One running child of the launcher, owned: its standard output and error come back through
// pipes, its standard input is /dev/null. It runs in a process group of its own (a terminal's
// Ctrl-C reaches only the launcher, which forwards it) and is SIGKILLed by the kernel when the
// thread that started it dies (PR_SET_PDEATHSIG), so a launcher killed with SIGKILL leaves no
// child behind. The destructor kills its process group and reaps it if it still runs.
class ChildProcess {
 public:
  // Starts it. Throws SystemError when it cannot be started, with the reason the system gave
  // ("cannot run 'nosuch': No such file or directory"): exec failing is not an exit 127.
  explicit ChildProcess(const ChildSpec& spec);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  // The pipe's read end, to poll; -1 once it reached its end.
  int fd(OutputStream stream) const { return pipes_[index(stream)].get(); }
  // Readable once the child ended (a pidfd); -1 where the kernel has none (then poll with a
  // timeout and call reapIfEnded()).
  int exitFd() const { return exited_.get(); }

  // What the pipe holds now, at most 64 KiB; never blocks. Empty when there is nothing, or at
  // the end (then fd() is -1).
  std::string read(OutputStream stream);
  // If it ended: kills what it left running in its process group, reaps it and returns how it
  // ended. Never waits.
  std::optional<ExitStatus> reapIfEnded();
  // Sends `signal` to its process group, while it is not reaped.
  void signal(int signal);

 private:
  static std::size_t index(OutputStream stream) { return stream == OutputStream::out ? 0 : 1; }
  void waitForExec(FileDescriptor status, const std::string& program);

  pid_t pid_ = -1;
  FileDescriptor pipes_[2];
  FileDescriptor exited_;
  std::optional<ExitStatus> status_;
};

}  // namespace knowteam::launch
