#pragma once

#include <csignal>
#include <vector>

#include "FileDescriptor.hpp"

namespace knowteam::launch {

// SIGINT, SIGTERM and SIGHUP, turned from events that kill the process into readings of a
// descriptor (signalfd) while this object lives: they are blocked in the calling thread, which
// must be the only thread that does not block them (the launcher has no other). It also sets
// SIGCHLD back to its default (a parent that ignored it would make children reap themselves)
// and ignores SIGPIPE (a closed log reader must not kill the team's supervisor). The destructor
// discards the signals that came and restores what it changed.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  int fd() const { return fd_.get(); }
  // The signals that arrived since the last call, in order; never blocks.
  std::vector<int> take();

 private:
  sigset_t previousMask_;
  struct sigaction previousChild_ {};
  struct sigaction previousPipe_ {};
  FileDescriptor fd_;
};

}  // namespace knowteam::launch
