#pragma once

// The ping side of bench/net_rtt, shared by every peer program (KnowTeam, raw ZeroMQ, ROS 1,
// Fast DDS): one message in flight, for each payload size `count` messages, paced at `rate` Hz
// or back to back (rate 0). A message not answered within the timeout is lost. Each peer prints
// one line per size:  RESULT <ints> <sent> <received> <rtt_us>...  (every measured RTT, so the
// orchestrator can merge interleaved rounds)
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <sched.h>
#include <string>
#include <thread>
#include <vector>

namespace knowteam::bench::rtt {

struct PingOptions {
  std::vector<std::size_t> sizes;  // payload sizes in int32
  int count = 1000;
  double rate = 0;  // Hz; 0: unpaced
  std::chrono::milliseconds timeout{250};
  std::chrono::seconds connectTimeout{20};
};

// sizes=1..2^maxExp doubling; parses "--count N --rate HZ --max-exp E" from argv[from..].
inline PingOptions parsePingOptions(int argc, char** argv, int from) {
  PingOptions o;
  int maxExp = 20;
  for (int i = from; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    if (key == "--count")
      o.count = std::atoi(argv[i + 1]);
    if (key == "--rate")
      o.rate = std::atof(argv[i + 1]);
    if (key == "--max-exp")
      maxExp = std::atoi(argv[i + 1]);
  }
  for (int e = 0; e <= maxExp; ++e)
    o.sizes.push_back(std::size_t{1} << e);
  return o;
}

// Pins this process (and the threads it starts later) to the CPU in $NET_RTT_CPU, so that ping
// and echo do not migrate between cores during a run; every peer is pinned the same way.
inline void pinFromEnvironment() {
  if (const char* cpu = std::getenv("NET_RTT_CPU")) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(std::atoi(cpu), &set);
    sched_setaffinity(0, sizeof set, &set);
  }
}

// send(id, ints): sends a message with this id and payload size.
// await(id, timeout): true when the reply with this id arrived in time (older replies discarded).
inline int runPing(const PingOptions& o,
                   const std::function<void(std::uint32_t, std::size_t)>& send,
                   const std::function<bool(std::uint32_t, std::chrono::milliseconds)>& await) {
  using Clock = std::chrono::steady_clock;
  // Connection set-up: probe (id 0) until one comes back.
  const auto connectDeadline = Clock::now() + o.connectTimeout;
  bool connected = false;
  while (!connected && Clock::now() < connectDeadline) {
    send(0, 1);
    connected = await(0, std::chrono::milliseconds(50));
  }
  if (!connected) {
    std::fprintf(stderr, "ping: no echo within %lld s\n",
                 static_cast<long long>(o.connectTimeout.count()));
    return 1;
  }
  std::uint32_t id = 1;
  bool giveUp = false;
  for (const std::size_t ints : o.sizes) {
    std::vector<double> rtts;
    int sent = 0;
    auto next = Clock::now();
    for (int i = 0; i < o.count && !giveUp; ++i) {
      if (o.rate > 0) {
        std::this_thread::sleep_until(next);
        next += std::chrono::duration_cast<Clock::duration>(
            std::chrono::duration<double>(1.0 / o.rate));
      }
      const auto start = Clock::now();
      send(id, ints);
      ++sent;
      if (await(id, o.timeout)) {
        rtts.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
      }
      ++id;
      // The thesis doubled sizes "until the number of dropped messages was significant": past
      // half lost after 50 tries, this peer stops here and skips the larger sizes.
      if (sent == 50 && rtts.size() < 25)
        giveUp = true;
    }
    std::printf("RESULT %zu %d %zu", ints, sent, rtts.size());
    for (const double rtt : rtts)
      std::printf(" %.2f", rtt);
    std::printf("\n");
    std::fflush(stdout);
    if (giveUp)
      break;
  }
  return 0;
}

}  // namespace knowteam::bench::rtt
