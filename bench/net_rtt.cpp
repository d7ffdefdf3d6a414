// bench/net_rtt: round-trip time and loss of the middleware against its peers, all in one run
// (thesis §12.4 and Appendix G). Payloads of 1 to 2^20 int32 (doubling), `--count` messages per
// size, paced at `--rate` Hz or unpaced (rate 0, the default). Each peer runs as two processes,
// ping and echo, on this machine; `pipe` and `tcp-socket` measure the machine's floor. Prints a
// table, writes net_rtt.csv, net_rtt.json and net_rtt.svg under the output folder.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>
#include <unistd.h>
#include <variant>
#include <vector>

#include "net_rtt_common.hpp"
#include "net_rtt_floor.hpp"
#include "net_rtt_process.hpp"
#include "net_rtt_report.hpp"
#include "net_rtt_zmq.hpp"

namespace {

namespace fs = std::filesystem;
using namespace knowteam::bench::rtt;

constexpr const char* kUsage = R"(usage: net_rtt [OUTDIR] [options]

Round-trip time and loss of KnowTeam's middleware against raw ZeroMQ, ROS 1, Fast DDS and the
machine's floor (a pipe pair and a plain TCP socket pair), every peer in the same run.
Results go to OUTDIR/net_rtt.{csv,json,svg} (default build/bench).

options:
  --count N      messages per payload size and case, split over the rounds (default 1000)
  --rounds R     interleaved rounds, each running every case (default 3)
  --rate HZ      pace the pings at HZ; 0 sends back to back (default 0)
  --max-exp E    largest payload 2^E int32 (default 20, i.e. 4 MiB)
  --only A,B     run only these cases: knowteam-ipc zmq-ipc knowteam-tcp zmq-tcp knowteam-epgm
                 zmq-epgm ros-tcp ros-udp fastdds-udp fastdds-shm pipe tcp-socket
  -h, --help     print this and exit
)";

struct Options {
  fs::path outDir = "build/bench";
  std::vector<std::string> passOn;  // for the ping side: --rate, --max-exp
  std::string only;
  int rounds = 3;
  int count = 1000;
};

std::optional<int> number(const std::string& option, const char* text, int least) {
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || value < least || value > 100000000) {
    std::fprintf(stderr, "net_rtt: %s needs a whole number >= %d, not '%s'\n", option.c_str(),
                 least, text);
    return std::nullopt;
  }
  return static_cast<int>(value);
}

// Returns the options, or the exit code when the program should stop (help, or an error).
std::variant<Options, int> parse(int argc, char** argv) {
  Options o;
  bool haveOutDir = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    const bool takesValue =
        a == "--only" || a == "--rounds" || a == "--count" || a == "--rate" || a == "--max-exp";
    if (takesValue && i + 1 >= argc) {
      std::fprintf(stderr, "net_rtt: %s needs a value\n%s", a.c_str(), kUsage);
      return 2;
    }
    if (a == "--only") {
      o.only = argv[++i];
    } else if (a == "--rounds" || a == "--count" || a == "--max-exp") {
      const auto n = number(a, argv[++i], a == "--max-exp" ? 0 : 1);
      if (!n)
        return 2;
      if (a == "--rounds")
        o.rounds = *n;
      else if (a == "--count")
        o.count = *n;
      else
        o.passOn.insert(o.passOn.end(), {a, std::to_string(std::min(*n, 26))});
    } else if (a == "--rate") {
      char* end = nullptr;
      const double rate = std::strtod(argv[++i], &end);
      if (end == argv[i] || *end != '\0' || rate < 0) {
        std::fprintf(stderr, "net_rtt: --rate needs a number >= 0, not '%s'\n", argv[i]);
        return 2;
      }
      o.passOn.insert(o.passOn.end(), {a, argv[i]});
    } else if (a.rfind("-", 0) == 0 || haveOutDir) {
      std::fprintf(stderr, "net_rtt: unknown %s '%s'\n%s", haveOutDir ? "argument" : "option",
                   a.c_str(), kUsage);
      return 2;
    } else {
      o.outDir = a;
      haveOutDir = true;
    }
  }
  return o;
}

int orchestrate(const Options& options) {
  const fs::path& outDir = options.outDir;
  const std::string& only = options.only;
  const std::vector<std::string>& passOn = options.passOn;
  const int rounds = options.rounds;
  const int count = options.count;
  const std::string self = fs::canonical("/proc/self/exe").string();
  const std::string peers = KNOWTEAM_NET_RTT_PEERS;
  const std::string namespaceNote = enterNamespace();

  std::vector<Case> cases = {
      {"knowteam-ipc", self, "knowteam", "ipc", {}, {}},
      {"zmq-ipc", self, "zmq", "ipc", {}, {}},
      {"knowteam-tcp", self, "knowteam", "tcp", {}, {}},
      {"zmq-tcp", self, "zmq", "tcp", {}, {}},
      {"knowteam-epgm", self, "knowteam", "epgm", {}, {}},
      {"zmq-epgm", self, "zmq", "epgm", {}, {}},
      {"ros-tcp", peers + "/net_rtt_ros", "", "tcp", {}, {}},
      {"ros-udp", peers + "/net_rtt_ros", "", "udp", {}, {}},
      {"fastdds-udp", peers + "/net_rtt_fastdds", "", "udp", {}, {}},
      {"fastdds-shm", peers + "/net_rtt_fastdds", "", "shm", {}, {}},
      {"pipe", self, "floor", "pipe", {}, {}},
      {"tcp-socket", self, "floor", "tcp", {}, {}},
  };
  if (!only.empty()) {
    std::size_t from = 0;
    while (from <= only.size()) {
      const std::size_t comma = std::min(only.find(',', from), only.size());
      const std::string name = only.substr(from, comma - from);
      if (std::none_of(cases.begin(), cases.end(), [&](const Case& c) { return c.name == name; })) {
        std::fprintf(stderr, "net_rtt: --only names an unknown case '%s'\n%s", name.c_str(),
                     kUsage);
        return 2;
      }
      from = comma + 1;
    }
  }
  pid_t master = -1;
  // Every case runs in each round with count/rounds messages per size, so that a change in the
  // machine's load during the run touches every case alike.
  for (auto& c : cases) {
    if (!only.empty() && ("," + only + ",").find("," + c.name + ",") == std::string::npos) {
      c.skipped = "not asked for (--only)";
      continue;
    }
    if (c.transport == "epgm" && !namespaceNote.empty()) {
      c.skipped = namespaceNote;
      continue;
    }
    if (!fs::exists(c.program)) {
      c.skipped = c.program + " was not built";
      continue;
    }
    if (c.name.rfind("ros-", 0) == 0 && master < 0) {
      setenv("ROS_MASTER_URI", "http://127.0.0.1:11311", 1);
      setenv("ROS_IP", "127.0.0.1", 1);
      const fs::path rosHome = outDir / "ros-home";
      fs::create_directories(rosHome);
      setenv("ROS_HOME", fs::absolute(rosHome).c_str(), 1);
      const int devnull = open("/dev/null", O_WRONLY);
      master = spawn({"/usr/bin/rosmaster", "--core", "-p", "11311", "-w", "3"}, devnull);
      close(devnull);
      for (int i = 0; i < 300 && !portOpen(11311); ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
      if (!portOpen(11311)) {
        c.skipped = "rosmaster did not start";
        continue;
      }
    }
  }
  const int perRound = std::max(1, count / rounds);
  for (int round = 0; round < rounds; ++round) {
    for (auto& c : cases) {
      if (!c.skipped.empty())
        continue;
      std::fprintf(stderr, "net_rtt: round %d/%d: %s\n", round + 1, rounds, c.name.c_str());
      std::vector<std::string> echoArgs = {c.program, "echo"};
      std::vector<std::string> pingArgs = {c.program, "ping"};
      if (!c.impl.empty()) {
        echoArgs.push_back(c.impl);
        pingArgs.push_back(c.impl);
      }
      echoArgs.push_back(c.transport);
      pingArgs.push_back(c.transport);
      pingArgs.insert(pingArgs.end(), passOn.begin(), passOn.end());
      pingArgs.push_back("--count");
      pingArgs.push_back(std::to_string(perRound));
      const int devnull = open("/dev/null", O_WRONLY);
      setenv("NET_RTT_CPU", "0", 1);
      const pid_t echo = spawn(echoArgs, devnull);
      close(devnull);
      setenv("NET_RTT_CPU", "0", 1);
      pid_t ping = -1;
      merge(runCapture(pingArgs, ping), c.rows);
      stopProcess(echo);
    }
  }
  stopProcess(master);
  for (auto& c : cases) {
    if (c.skipped.empty() && c.rows.empty())
      c.skipped = "the ping side reported nothing";
    for (auto& r : c.rows)
      r.summarise();
  }

  report(cases, outDir);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  pinFromEnvironment();
  if (argc >= 4 && (std::string(argv[1]) == "ping" || std::string(argv[1]) == "echo")) {
    const std::string role = argv[1], impl = argv[2], transport = argv[3];
    if (impl == "knowteam")
      return runKnowTeam(role, transport, argc - 3, argv + 3);
    if (impl == "zmq")
      return runRawZmq(role, transport, argc - 3, argv + 3);
    if (impl == "floor")
      return runFloor(role, transport, argc - 3, argv + 3);
    std::fprintf(stderr, "net_rtt: unknown peer '%s'\n", impl.c_str());
    return 2;
  }
  auto parsed = parse(argc, argv);
  if (const int* exitCode = std::get_if<int>(&parsed))
    return *exitCode;
  return orchestrate(std::get<Options>(parsed));
}
