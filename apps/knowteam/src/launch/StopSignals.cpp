#include "StopSignals.hpp"

#include <cerrno>
#include <cstring>
#include <pthread.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include "knowteam/core/Error.hpp"

namespace knowteam::launch {

namespace {

sigset_t stopSet() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);
  return set;
}

struct sigaction disposition(void (*handler)(int)) {
  struct sigaction action {};
  action.sa_handler = handler;
  sigemptyset(&action.sa_mask);
  return action;
}

}  // namespace

StopSignals::StopSignals() {
  const sigset_t set = stopSet();
  ::pthread_sigmask(SIG_BLOCK, &set, &previousMask_);
  const int fd = ::signalfd(-1, &set, SFD_NONBLOCK | SFD_CLOEXEC);
  if (fd < 0) {
    const int error = errno;
    ::pthread_sigmask(SIG_SETMASK, &previousMask_, nullptr);
    throw SystemError(std::string("cannot receive stop signals: ") + std::strerror(error));
  }
  fd_.reset(fd);
  const struct sigaction byDefault = disposition(SIG_DFL);
  const struct sigaction ignore = disposition(SIG_IGN);
  ::sigaction(SIGCHLD, &byDefault, &previousChild_);
  ::sigaction(SIGPIPE, &ignore, &previousPipe_);
}

StopSignals::~StopSignals() {
  take();  // pending, they would be delivered (and kill) once unblocked
  ::sigaction(SIGCHLD, &previousChild_, nullptr);
  ::sigaction(SIGPIPE, &previousPipe_, nullptr);
  ::pthread_sigmask(SIG_SETMASK, &previousMask_, nullptr);
}

std::vector<int> StopSignals::take() {
  std::vector<int> signals;
  signalfd_siginfo info{};
  for (;;) {
    const ssize_t n = ::read(fd_.get(), &info, sizeof info);
    if (n == static_cast<ssize_t>(sizeof info)) {
      signals.push_back(static_cast<int>(info.ssi_signo));
    } else if (!(n < 0 && errno == EINTR)) {
      return signals;
    }
  }
}

}  // namespace knowteam::launch
