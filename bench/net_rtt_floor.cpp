#include "net_rtt_floor.hpp"

#include <arpa/inet.h>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include "net_rtt_common.hpp"

namespace knowteam::bench::rtt {
namespace {

using Clock = std::chrono::steady_clock;
constexpr int kTcpPort = 47103;
constexpr std::size_t kHeaderBytes = 8;  // id, number of int32

// Reads exactly n bytes; waits for the first at most until `deadline`, for the rest at most 5 s.
bool readFull(int fd, std::byte* at, std::size_t n, Clock::time_point deadline) {
  std::size_t done = 0;
  while (done < n) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        (done == 0 ? deadline : Clock::now() + std::chrono::seconds(5)) - Clock::now());
    pollfd item{fd, POLLIN, 0};
    const int ready = ::poll(&item, 1, static_cast<int>(std::max<long long>(0, left.count())));
    if (ready < 0 && errno == EINTR)
      continue;
    if (ready <= 0)
      return false;
    const ssize_t got = ::read(fd, at + done, n - done);
    if (got < 0 && errno == EINTR)
      continue;
    if (got <= 0)
      return false;
    done += static_cast<std::size_t>(got);
  }
  return true;
}

bool writeFull(int fd, const std::byte* at, std::size_t n) {
  std::size_t done = 0;
  while (done < n) {
    const ssize_t put = ::write(fd, at + done, n - done);
    if (put < 0 && errno == EINTR)
      continue;
    if (put <= 0)
      return false;
    done += static_cast<std::size_t>(put);
  }
  return true;
}

// Reads one message (header and payload) into `in`; false on timeout or a closed peer.
bool readMessage(int fd, std::vector<std::byte>& in, Clock::time_point deadline) {
  in.resize(kHeaderBytes);
  if (!readFull(fd, in.data(), kHeaderBytes, deadline))
    return false;
  std::uint32_t ints = 0;
  std::memcpy(&ints, in.data() + 4, 4);
  in.resize(kHeaderBytes + 4 * std::size_t{ints});
  return readFull(fd, in.data() + kHeaderBytes, 4 * std::size_t{ints}, Clock::now());
}

// The echo: reads each message and writes back a copy (as the other peers' echoes build their
// answer from what they read).
int echoLoop(int in, int out) {
  std::vector<std::byte> message;
  std::vector<std::byte> reply;
  while (readMessage(in, message, Clock::now() + std::chrono::hours(1))) {
    reply.assign(message.begin(), message.end());
    if (!writeFull(out, reply.data(), reply.size()))
      return 1;
  }
  return 0;
}

int pingLoop(int in, int out, int argc, char** argv) {
  std::vector<std::byte> message;
  std::vector<std::byte> reply;
  return runPing(
      parsePingOptions(argc, argv, 1),
      [&](std::uint32_t id, std::size_t ints) {
        message.resize(kHeaderBytes + 4 * ints);
        const auto count = static_cast<std::uint32_t>(ints);
        std::memcpy(message.data(), &id, 4);
        std::memcpy(message.data() + 4, &count, 4);
        for (std::size_t i = 0; i < ints; ++i) {
          const auto v = static_cast<std::int32_t>(i);
          std::memcpy(message.data() + kHeaderBytes + 4 * i, &v, 4);
        }
        (void)writeFull(out, message.data(), message.size());
      },
      [&](std::uint32_t id, std::chrono::milliseconds timeout) {
        const auto deadline = Clock::now() + timeout;
        while (readMessage(in, reply, deadline)) {
          std::uint32_t got = 0;
          std::memcpy(&got, reply.data(), 4);
          if (got == id)
            return true;
        }
        return false;
      });
}

// Two FIFOs named after the orchestrator; opening them pairs ping and echo (each open of a FIFO
// waits for the other side), in the same order on both sides.
int runPipe(bool ping, int argc, char** argv) {
  const std::string base = "/tmp/knowteam-rtt-" + std::to_string(::getppid());
  const std::string toEcho = base + "-pipe-ping", toPing = base + "-pipe-echo";
  for (const auto& path : {toEcho, toPing}) {
    if (::mkfifo(path.c_str(), 0600) != 0 && errno != EEXIST) {
      std::perror("net_rtt pipe: mkfifo");
      return 1;
    }
  }
  const int first = ::open(toEcho.c_str(), ping ? O_WRONLY : O_RDONLY);
  const int second = ::open(toPing.c_str(), ping ? O_RDONLY : O_WRONLY);
  if (first < 0 || second < 0) {
    std::perror("net_rtt pipe: open");
    return 1;
  }
  // As large as an unprivileged process may make them (1 MiB), as a fair floor would.
  for (const int fd : {first, second})
    (void)::fcntl(fd, F_SETPIPE_SZ, 1 << 20);
  const int rc = ping ? pingLoop(second, first, argc, argv) : echoLoop(first, second);
  ::close(first);
  ::close(second);
  if (ping) {
    ::unlink(toEcho.c_str());
    ::unlink(toPing.c_str());
  }
  return rc;
}

sockaddr_in loopback() {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(kTcpPort);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  return a;
}

void noDelay(int fd) {
  const int one = 1;
  (void)::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
}

int runTcp(bool ping, int argc, char** argv) {
  sockaddr_in address = loopback();
  auto* a = reinterpret_cast<sockaddr*>(&address);
  if (!ping) {
    const int listener = ::socket(AF_INET, SOCK_STREAM, 0);
    const int one = 1;
    (void)::setsockopt(listener, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    if (::bind(listener, a, sizeof address) != 0 || ::listen(listener, 1) != 0) {
      std::perror("net_rtt tcp-socket: bind");
      return 1;
    }
    while (true) {
      const int fd = ::accept(listener, nullptr, nullptr);
      if (fd < 0)
        continue;
      noDelay(fd);
      (void)echoLoop(fd, fd);
      ::close(fd);
    }
  }
  int fd = -1;
  const auto deadline = Clock::now() + std::chrono::seconds(20);
  while (fd < 0 && Clock::now() < deadline) {
    fd = ::socket(AF_INET, SOCK_STREAM, 0);
    if (::connect(fd, a, sizeof address) != 0) {
      ::close(fd);
      fd = -1;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  if (fd < 0) {
    std::fprintf(stderr, "net_rtt tcp-socket: no echo on port %d\n", kTcpPort);
    return 1;
  }
  noDelay(fd);
  const int rc = pingLoop(fd, fd, argc, argv);
  ::close(fd);
  return rc;
}

}  // namespace

int runFloor(const std::string& role, const std::string& transport, int argc, char** argv) {
  const bool ping = role == "ping";
  if (transport == "pipe")
    return runPipe(ping, argc, argv);
  if (transport == "tcp")
    return runTcp(ping, argc, argv);
  std::fprintf(stderr, "net_rtt: unknown floor transport '%s'\n", transport.c_str());
  return 2;
}

}  // namespace knowteam::bench::rtt
