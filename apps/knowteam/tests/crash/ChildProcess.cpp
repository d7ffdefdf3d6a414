#include "ChildProcess.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <stdexcept>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace knowteam::test {

namespace {

std::string reason(const std::string& what, int error) {
  return what + ": " + std::strerror(error);
}

std::vector<std::string> environmentOf(const ChildProcess::Options& options) {
  std::vector<std::string> out;
  for (char** entry = environ; *entry != nullptr; ++entry) {
    const std::string text = *entry;
    const std::string name = text.substr(0, text.find('='));
    const bool dropped =
        options.setEnv.contains(name) ||
        std::any_of(options.unsetEnvPrefixes.begin(), options.unsetEnvPrefixes.end(),
                    [&](const std::string& prefix) { return name.starts_with(prefix); });
    if (!dropped) {
      out.push_back(text);
    }
  }
  for (const auto& [name, value] : options.setEnv) {
    out.push_back(name + "=" + value);
  }
  return out;
}

std::vector<char*> pointersTo(std::vector<std::string>& texts) {
  std::vector<char*> out;
  for (auto& t : texts) {
    out.push_back(t.data());
  }
  out.push_back(nullptr);
  return out;
}

// posix_spawn's file actions, freed on every path.
class FileActions {
 public:
  FileActions() { posix_spawn_file_actions_init(&actions_); }
  ~FileActions() { posix_spawn_file_actions_destroy(&actions_); }
  FileActions(const FileActions&) = delete;
  FileActions& operator=(const FileActions&) = delete;
  posix_spawn_file_actions_t* get() { return &actions_; }

 private:
  posix_spawn_file_actions_t actions_;
};

int remainingMs(SteadyTime deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
      deadline - std::chrono::steady_clock::now());
  return static_cast<int>(std::clamp<std::int64_t>(left.count(), 0, 60'000));
}

}  // namespace

ChildProcess::ChildProcess(const Options& options) {
  if (options.argv.empty()) {
    throw std::invalid_argument("ChildProcess: no program to start");
  }
  int pipeEnds[2];
  if (::pipe2(pipeEnds, O_CLOEXEC) != 0) {
    throw std::runtime_error(reason("cannot make a pipe for " + options.argv[0], errno));
  }
  out_ = pipeEnds[0];
  FileActions actions;
  posix_spawn_file_actions_addopen(actions.get(), 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(actions.get(), pipeEnds[1], 1);
  posix_spawn_file_actions_addopen(actions.get(), 2, options.stderrFile.c_str(),
                                   O_WRONLY | O_CREAT | O_APPEND, 0644);
  std::vector<std::string> argv = options.argv;
  std::vector<std::string> env = environmentOf(options);
  const auto argvPointers = pointersTo(argv);
  const auto envPointers = pointersTo(env);
  const int error = ::posix_spawn(&pid_, argv[0].c_str(), actions.get(), nullptr,
                                  argvPointers.data(), envPointers.data());
  ::close(pipeEnds[1]);
  if (error != 0) {
    ::close(out_);
    throw std::runtime_error(reason("cannot start " + options.argv[0], error));
  }
  // (glibc 2.36's <sys/pidfd.h> cannot be used from C++.) -1 on kernels before 5.3: then
  // waitForExit waits without a bound.
  exited_ = static_cast<int>(::syscall(SYS_pidfd_open, pid_, 0));
}

ChildProcess::~ChildProcess() {
  if (!status_) {
    ::kill(pid_, SIGKILL);
    waitForExit(std::chrono::steady_clock::now());
  }
  ::close(out_);
  if (exited_ >= 0) {
    ::close(exited_);
  }
}

bool ChildProcess::running() {
  if (status_) {
    return false;
  }
  int status = 0;
  const pid_t done = ::waitpid(pid_, &status, WNOHANG);
  if (done == pid_) {
    status_ = status;
  }
  return !status_;
}

void ChildProcess::waitForExit(SteadyTime deadline) {
  pollfd fd{exited_, POLLIN, 0};
  if (exited_ >= 0 && ::poll(&fd, 1, remainingMs(deadline)) == 0) {
    ::kill(pid_, SIGKILL);  // still running at the deadline
  }
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  status_ = status;
}

bool ChildProcess::readSome(SteadyTime deadline) {
  if (closed_) {
    return false;
  }
  pollfd fd{out_, POLLIN, 0};
  const int ready = ::poll(&fd, 1, remainingMs(deadline));
  if (ready <= 0) {
    return false;
  }
  char buffer[4096];
  const ssize_t n = ::read(out_, buffer, sizeof buffer);
  if (n <= 0) {
    closed_ = n == 0 || errno != EINTR;
    return !closed_;
  }
  output_.append(buffer, static_cast<std::size_t>(n));
  return true;
}

std::optional<std::string> ChildProcess::waitForLine(
    const std::function<bool(const std::string&)>& wanted, SteadyTime deadline) {
  for (;;) {
    for (auto end = output_.find('\n', scanned_); end != std::string::npos;
         end = output_.find('\n', scanned_)) {
      std::string line = output_.substr(scanned_, end - scanned_);
      scanned_ = end + 1;
      if (wanted(line)) {
        return line;
      }
    }
    if (!readSome(deadline) && (closed_ || std::chrono::steady_clock::now() >= deadline)) {
      return std::nullopt;
    }
  }
}

void ChildProcess::reap(SteadyTime deadline) {
  while (readSome(deadline)) {
  }
  if (!status_) {
    waitForExit(deadline);
  }
}

bool ChildProcess::stop(SteadyTime deadline) {
  if (!running()) {
    reap(deadline);
    return true;
  }
  ::kill(pid_, SIGTERM);
  while (readSome(deadline)) {
  }
  const bool ended = closed_;
  reap(deadline);
  return ended;
}

std::string ChildProcess::exitDescription() const {
  if (!status_) {
    return "running";
  }
  if (WIFEXITED(*status_)) {
    return "exited with " + std::to_string(WEXITSTATUS(*status_));
  }
  if (WIFSIGNALED(*status_)) {
    return "killed by signal " + std::to_string(WTERMSIG(*status_));
  }
  return "ended with status " + std::to_string(*status_);
}

bool ChildProcess::killedBy(int signal) const {
  return status_ && WIFSIGNALED(*status_) && WTERMSIG(*status_) == signal;
}

}  // namespace knowteam::test
