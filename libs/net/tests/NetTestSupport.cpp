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

namespace {

std::optional<std::string> sh(const std::string& command) {
  if (run(command) != 0) {
    return "'" + command + "' failed";
  }
  return std::nullopt;
}

}  // namespace

ThreeHosts::ThreeHosts() : prefix_("kt" + std::to_string(::getpid() % 100000)) {}

ThreeHosts::~ThreeHosts() {
  for (const auto& ns : created_) {
    run("ip netns del " + ns);
  }
}

std::string ThreeHosts::host(int i) const {
  return prefix_ + "h" + std::to_string(i);
}

std::string ThreeHosts::ip(int i) {
  return "10.231.0." + std::to_string(i + 1);
}

std::optional<std::string> ThreeHosts::create() {
  const std::string sw = prefix_ + "sw";
  if (auto e = make(sw))
    return e;
  if (auto e = sh("ip -n " + sw + " link add br0 type bridge"))
    return e;
  if (auto e = sh("ip -n " + sw + " link set br0 up"))
    return e;
  for (int i = 0; i < 3; ++i) {
    const std::string h = host(i);
    const std::string port = "p" + std::to_string(i);
    if (auto e = make(h))
      return e;
    if (auto e = sh("ip -n " + sw + " link add " + port + " type veth peer name eth0 netns " + h))
      return e;
    if (auto e = sh("ip -n " + sw + " link set " + port + " master br0 up"))
      return e;
    if (auto e = sh("ip -n " + h + " addr add " + ip(i) + "/24 dev eth0"))
      return e;
    if (auto e = sh("ip -n " + h + " link set eth0 up"))
      return e;
    if (auto e = sh("ip -n " + h + " link set lo up"))
      return e;
    if (auto e = sh("ip -n " + h + " route add 224.0.0.0/4 dev eth0"))
      return e;
  }
  return std::nullopt;
}

std::optional<std::string> ThreeHosts::setLink(int i, bool up) {
  return sh("ip -n " + prefix_ + "sw link set p" + std::to_string(i) + (up ? " up" : " down"));
}

std::optional<std::string> ThreeHosts::make(const std::string& ns) {
  run("ip netns del " + ns);  // a leftover of a killed run
  if (auto e = sh("ip netns add " + ns))
    return e;
  created_.push_back(ns);
  return std::nullopt;
}

}  // namespace knowteam::net::test
