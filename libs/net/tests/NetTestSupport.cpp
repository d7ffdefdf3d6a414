#include "NetTestSupport.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <sched.h>
#include <unistd.h>

namespace knowteam::net::test {

int run(const std::string& command) {
  const int status = std::system((command + " >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::optional<std::string> namespaceTestsUnavailable() {
  if (::geteuid() != 0) {
    return "needs root to create network namespaces";
  }
  if (run("ip -V") != 0) {
    return "the 'ip' tool (iproute2) is missing";
  }
  return std::nullopt;
}

std::optional<std::string> enterFreshNetworkNamespace() {
  if (::unshare(CLONE_NEWNET) != 0) {
    return std::string("cannot create a network namespace: ") + std::strerror(errno);
  }
  for (const char* command :
       {"ip link set lo up", "ip link set lo multicast on", "ip route add 224.0.0.0/4 dev lo"}) {
    if (run(command) != 0) {
      return std::string("'") + command + "' failed in the new namespace";
    }
  }
  return std::nullopt;
}

std::optional<std::string> enterNamedNetworkNamespace(const std::string& name) {
  const std::string path = "/run/netns/" + name;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    return "cannot open " + path + ": " + std::strerror(errno);
  }
  const int rc = ::setns(fd, CLONE_NEWNET);
  const int err = errno;
  ::close(fd);
  if (rc != 0) {
    return "cannot enter " + path + ": " + std::strerror(err);
  }
  return std::nullopt;
}

}  // namespace knowteam::net::test
