#include "ChildProcess.hpp"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include "knowteam/core/Error.hpp"

extern char** environ;

namespace knowteam::launch {

namespace {

// What the child reports through the status pipe when it cannot exec.
struct SetupFailure {
  enum Stage : int { setup, exec } stage;
  int error;
};

// A descriptor at 3 or above (a launcher started with 0, 1 or 2 closed would otherwise hand
// those out, and the child's dup2 onto 0, 1 and 2 would overwrite them).
FileDescriptor above2(int fd, const std::string& what) {
  if (fd < 0) {
    throw SystemError("cannot make " + what + ": " + std::strerror(errno));
  }
  if (fd > 2) {
    return FileDescriptor(fd);
  }
  const int moved = ::fcntl(fd, F_DUPFD_CLOEXEC, 3);
  ::close(fd);
  return above2(moved, what);
}

struct Pipe {
  FileDescriptor read;
  FileDescriptor write;
};

Pipe makePipe(const std::string& what) {
  int ends[2];
  if (::pipe2(ends, O_CLOEXEC) != 0) {
    throw SystemError("cannot make a pipe for " + what + ": " + std::strerror(errno));
  }
  Pipe pipe;
  pipe.read = above2(ends[0], "a pipe for " + what);
  pipe.write = above2(ends[1], "a pipe for " + what);
  return pipe;
}

std::vector<std::string> environmentOf(const ChildSpec& spec) {
  std::vector<std::string> out;
  for (char** entry = environ; *entry != nullptr; ++entry) {
    const std::string text = *entry;
    if (!spec.env.contains(text.substr(0, text.find('=')))) {
      out.push_back(text);
    }
  }
  for (const auto& [name, value] : spec.env) {
    out.push_back(name + "=" + value);
  }
  return out;
}

std::vector<char*> pointersTo(std::vector<std::string>& texts) {
  std::vector<char*> out;
  for (auto& text : texts) {
    out.push_back(text.data());
  }
  out.push_back(nullptr);
  return out;
}

// Everything the child needs between fork and exec, prepared before fork: after it only
// async-signal-safe calls are made.
struct ExecPlan {
  std::vector<char*> argv;
  std::vector<char*> envp;
  pid_t parent;
  int stdinFd;
  int stdoutFd;
  int stderrFd;
  int statusFd;
};

[[noreturn]] void failInChild(const ExecPlan& plan, SetupFailure::Stage stage) {
  const SetupFailure failure{stage, errno};
  [[maybe_unused]] const auto written = ::write(plan.statusFd, &failure, sizeof failure);
  ::_exit(127);
}

void resetSignals() {
  struct sigaction byDefault {};
  byDefault.sa_handler = SIG_DFL;
  sigemptyset(&byDefault.sa_mask);
  for (int s = 1; s < NSIG; ++s) {
    if (s != SIGKILL && s != SIGSTOP) {
      ::sigaction(s, &byDefault, nullptr);  // fails for glibc's internal signals: fine
    }
  }
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
}

[[noreturn]] void runChild(const ExecPlan& plan) {
  ::setpgid(0, 0);
  if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0) {
    failInChild(plan, SetupFailure::setup);
  }
  if (::getppid() != plan.parent) {
    ::_exit(127);  // the launcher died before PR_SET_PDEATHSIG took effect
  }
  resetSignals();  // the launcher blocks the stop signals and ignores SIGPIPE
  if (::dup2(plan.stdinFd, 0) < 0 || ::dup2(plan.stdoutFd, 1) < 0 || ::dup2(plan.stderrFd, 2) < 0) {
    failInChild(plan, SetupFailure::setup);
  }
  ::close_range(3, ~0U, CLOSE_RANGE_CLOEXEC);  // nothing else of the launcher's leaks into it
  ::execvpe(plan.argv[0], plan.argv.data(), plan.envp.data());
  failInChild(plan, SetupFailure::exec);
}

}  // namespace

ChildProcess::ChildProcess(const ChildSpec& spec) {
  if (spec.argv.empty() || spec.argv[0].empty()) {
    throw InputError("no program to run");
  }
  const std::string& program = spec.argv[0];
  Pipe out = makePipe(program);
  Pipe err = makePipe(program);
  Pipe status = makePipe(program);
  const FileDescriptor devNull = above2(::open("/dev/null", O_RDONLY | O_CLOEXEC), "/dev/null");
  std::vector<std::string> argv = spec.argv;
  std::vector<std::string> env = environmentOf(spec);
  const ExecPlan plan{pointersTo(argv), pointersTo(env), ::getpid(),        devNull.get(),
                      out.write.get(),  err.write.get(), status.write.get()};
  pid_ = ::fork();
  if (pid_ < 0) {
    throw SystemError("cannot start '" + program + "': fork: " + std::strerror(errno));
  }
  if (pid_ == 0) {
    runChild(plan);
  }
  ::setpgid(pid_, pid_);  // also here, so that it is in place before the first signal()
  status.write.reset();
  waitForExec(std::move(status.read), program);
  pipes_[0] = std::move(out.read);
  pipes_[1] = std::move(err.read);
  for (const auto& pipe : pipes_) {
    ::fcntl(pipe.get(), F_SETFL, ::fcntl(pipe.get(), F_GETFL) | O_NONBLOCK);
  }
  // (glibc 2.36's <sys/pidfd.h> cannot be used from C++.)
  exited_.reset(static_cast<int>(::syscall(SYS_pidfd_open, pid_, 0)));
}

void ChildProcess::waitForExec(FileDescriptor status, const std::string& program) {
  SetupFailure failure{};
  ssize_t n = 0;
  do {
    n = ::read(status.get(), &failure, sizeof failure);
  } while (n < 0 && errno == EINTR);
  if (n != static_cast<ssize_t>(sizeof failure)) {
    return;  // the pipe closed on exec: it runs
  }
  int ignored = 0;
  while (::waitpid(pid_, &ignored, 0) < 0 && errno == EINTR) {
  }
  status_ = ExitStatus::notStarted();
  const std::string reason = std::strerror(failure.error);
  if (failure.stage == SetupFailure::exec) {
    throw SystemError("cannot run '" + program + "': " + reason);
  }
  throw SystemError("cannot prepare the process for '" + program + "': " + reason);
}

ChildProcess::~ChildProcess() {
  if (!status_) {
    ::kill(-pid_, SIGKILL);
    int ignored = 0;
    while (::waitpid(pid_, &ignored, 0) < 0 && errno == EINTR) {
    }
  }
}

std::string ChildProcess::read(OutputStream stream) {
  FileDescriptor& pipe = pipes_[index(stream)];
  if (!pipe) {
    return {};
  }
  char buffer[64 * 1024];
  for (;;) {
    const ssize_t n = ::read(pipe.get(), buffer, sizeof buffer);
    if (n > 0) {
      return std::string(buffer, static_cast<std::size_t>(n));
    }
    if (n < 0 && errno == EINTR) {
      continue;
    }
    if (n < 0 && errno == EAGAIN) {
      return {};
    }
    pipe.reset();  // its end (or an error that will not go away)
    return {};
  }
}

std::optional<ExitStatus> ChildProcess::reapIfEnded() {
  if (status_) {
    return status_;
  }
  siginfo_t info{};
  if (::waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOHANG | WNOWAIT) != 0) {
    if (errno == ECHILD) {
      status_ = ExitStatus::unknown();  // reaped by someone else (SIGCHLD ignored)
    }
    return status_;
  }
  if (info.si_pid != pid_) {
    return std::nullopt;
  }
  // A zombie still holds its pid, so the group is not someone else's yet.
  ::kill(-pid_, SIGKILL);
  int wait = 0;
  while (::waitpid(pid_, &wait, 0) < 0 && errno == EINTR) {
  }
  status_ = ExitStatus::fromWait(wait);
  return status_;
}

void ChildProcess::signal(int signal) {
  if (!status_) {
    ::kill(-pid_, signal);
  }
}

}  // namespace knowteam::launch
