#pragma once

// Process plumbing of bench/net_rtt's orchestrator: starting peers, collecting what they print,
// the network namespace of the run.
#include <string>
#include <sys/types.h>
#include <vector>

namespace knowteam::bench::rtt {

// Starts args[0] with args; its stdout goes to stdoutFd when >= 0. Returns the pid or -1.
pid_t spawn(const std::vector<std::string>& args, int stdoutFd);
// SIGTERM, then SIGKILL after 2 s.
void stopProcess(pid_t pid);
// Runs args to the end and returns what it printed.
std::string runCapture(const std::vector<std::string>& args, pid_t& pidOut);
// Moves the run into a network namespace of its own with multicast on lo; why not, or empty.
std::string enterNamespace();
bool portOpen(int port);

}  // namespace knowteam::bench::rtt
