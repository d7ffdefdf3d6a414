#include "LauncherRun.hpp"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <fstream>
#include <poll.h>
#include <regex>
#include <sys/syscall.h>
#include <unistd.h>

#include "launch/FileDescriptor.hpp"

namespace knowteam::launch::test {

namespace {

int millisecondsUntil(SteadyTime deadline) {
  const auto left =
      std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now())
          .count();
  return static_cast<int>(std::clamp<std::int64_t>(left, 0, 60'000));
}

ChildSpec launcher(std::vector<std::string> args) {
  args.insert(args.begin(), KNOWTEAM_BINARY);
  return ChildSpec{std::move(args), {}};
}

}  // namespace

SteadyTime within(double seconds) {
  return std::chrono::steady_clock::now() +
         std::chrono::duration_cast<std::chrono::steady_clock::duration>(
             std::chrono::duration<double>(seconds));
}

LauncherRun::LauncherRun(std::vector<std::string> args) : process_(launcher(std::move(args))) {}

bool LauncherRun::readSome(SteadyTime deadline) {
  std::vector<pollfd> fds;
  for (const auto stream : {OutputStream::out, OutputStream::err}) {
    if (process_.fd(stream) >= 0) {
      fds.push_back({process_.fd(stream), POLLIN, 0});
    }
  }
  if (fds.empty() || std::chrono::steady_clock::now() >= deadline) {
    return false;
  }
  if (::poll(fds.data(), fds.size(), millisecondsUntil(deadline)) <= 0) {
    return std::chrono::steady_clock::now() < deadline;  // EINTR: go on
  }
  out_ += process_.read(OutputStream::out);
  err_ += process_.read(OutputStream::err);
  return true;
}

bool LauncherRun::waitForOutput(const std::string& text, SteadyTime deadline) {
  while (out_.find(text) == std::string::npos) {
    if (!readSome(deadline)) {
      return out_.find(text) != std::string::npos;
    }
  }
  return true;
}

std::optional<ExitStatus> LauncherRun::waitForExit(SteadyTime deadline) {
  while (readSome(deadline)) {
  }
  return waitForEnd(process_, deadline);
}

std::optional<pid_t> LauncherRun::pidOf(const std::string& name) const {
  const std::regex started("\\[launch\\] started " + name + " \\(pid ([0-9]+)\\)");
  std::smatch match;
  if (!std::regex_search(out_, match, started)) {
    return std::nullopt;
  }
  return static_cast<pid_t>(std::stol(match[1].str()));
}

std::string readToEnd(ChildProcess& child, OutputStream stream, SteadyTime deadline) {
  std::string text;
  while (child.fd(stream) >= 0 && std::chrono::steady_clock::now() < deadline) {
    pollfd fd{child.fd(stream), POLLIN, 0};
    ::poll(&fd, 1, millisecondsUntil(deadline));
    text += child.read(stream);
  }
  return text;
}

std::optional<ExitStatus> waitForEnd(ChildProcess& child, SteadyTime deadline) {
  for (;;) {
    if (const auto status = child.reapIfEnded()) {
      return status;
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      return std::nullopt;
    }
    pollfd fd{child.exitFd(), POLLIN, 0};
    ::poll(&fd, 1, std::min(millisecondsUntil(deadline), 100));
  }
}

bool hasEnded(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text;
  if (!std::getline(stat, text)) {
    return true;
  }
  // "pid (comm) S ...": the state follows the last ')'.
  const auto close = text.rfind(')');
  return close == std::string::npos || close + 2 >= text.size() || text[close + 2] == 'Z' ||
         text[close + 2] == 'X';
}

bool endsBy(pid_t pid, SteadyTime deadline) {
  const FileDescriptor watch(static_cast<int>(::syscall(SYS_pidfd_open, pid, 0)));
  if (!watch) {
    return errno == ESRCH;
  }
  pollfd fd{watch.get(), POLLIN, 0};
  while (::poll(&fd, 1, millisecondsUntil(deadline)) < 0 && errno == EINTR) {
  }
  return (fd.revents & POLLIN) != 0 || hasEnded(pid);
}

}  // namespace knowteam::launch::test
