// bench/net_rtt: round-trip time and loss of the middleware against its peers, all in one run
// (thesis §12.4 and Appendix G). Payloads of 1 to 2^20 int32 (doubling), `--count` messages per
// size, paced at `--rate` Hz or unpaced (rate 0, the default). Each peer runs as two processes,
// ping and echo, on this machine. Prints a table, writes net_rtt.csv, net_rtt.json and
// net_rtt.svg under the output folder (build/bench by default).
//
//   net_rtt [outdir] [--count N] [--rate HZ] [--max-exp E] [--only case,case]
#include <nlohmann/json.hpp>

#include <algorithm>
#include <arpa/inet.h>
#include <cmath>
#include <cstdio>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <map>
#include <netinet/in.h>
#include <numeric>
#include <optional>
#include <sched.h>
#include <signal.h>
#include <spawn.h>
#include <sstream>
#include <string>
#include <sys/socket.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include "net_rtt_common.hpp"
#include "net_rtt_zmq.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;

struct Row {
  std::size_t ints = 0;
  int sent = 0;
  int received = 0;
  std::vector<double> rtts;
  double median = 0, mean = 0, p90 = 0, p99 = 0;
  double lossPct() const { return sent == 0 ? 0 : 100.0 * (sent - received) / sent; }
  void summarise() {
    std::sort(rtts.begin(), rtts.end());
    auto at = [&](double q) {
      return rtts.empty()
                 ? 0.0
                 : rtts[std::min(rtts.size() - 1,
                                 static_cast<std::size_t>(q * static_cast<double>(rtts.size())))];
    };
    median = at(0.5);
    p90 = at(0.9);
    p99 = at(0.99);
    mean = rtts.empty()
               ? 0.0
               : std::accumulate(rtts.begin(), rtts.end(), 0.0) / static_cast<double>(rtts.size());
  }
};

struct Case {
  std::string name;     // knowteam-tcp
  std::string program;  // path
  std::string impl;     // knowteam, zmq, or empty for peers that take only the transport
  std::string transport;
  std::string skipped;  // why it did not run
  std::vector<Row> rows;
};

pid_t spawn(const std::vector<std::string>& args, int stdoutFd) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (stdoutFd >= 0) {
    posix_spawn_file_actions_adddup2(&actions, stdoutFd, STDOUT_FILENO);
  }
  std::vector<char*> argv;
  for (const auto& a : args)
    argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0)
    pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

void stopProcess(pid_t pid) {
  if (pid <= 0)
    return;
  kill(pid, SIGTERM);
  for (int i = 0; i < 200; ++i) {
    if (waitpid(pid, nullptr, WNOHANG) == pid)
      return;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
}

std::string runCapture(const std::vector<std::string>& args, pid_t& pidOut) {
  int fds[2];
  if (pipe(fds) != 0)
    return {};
  pidOut = spawn(args, fds[1]);
  close(fds[1]);
  std::string out;
  char buffer[4096];
  ssize_t n;
  while ((n = read(fds[0], buffer, sizeof buffer)) > 0) {
    out.append(buffer, static_cast<std::size_t>(n));
  }
  close(fds[0]);
  waitpid(pidOut, nullptr, 0);
  return out;
}

// Adds the RESULT lines of one round to the rows of a case.
void merge(const std::string& out, std::vector<Row>& rows) {
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string tag;
    Row r;
    if (!(words >> tag >> r.ints >> r.sent >> r.received) || tag != "RESULT")
      continue;
    auto it =
        std::find_if(rows.begin(), rows.end(), [&](const Row& x) { return x.ints == r.ints; });
    if (it == rows.end()) {
      rows.push_back(Row{r.ints, 0, 0, {}});
      it = rows.end() - 1;
    }
    it->sent += r.sent;
    it->received += r.received;
    double rtt = 0;
    while (words >> rtt)
      it->rtts.push_back(rtt);
  }
}

// The whole run lives in a network namespace of its own when it can (root): lo gets the
// MULTICAST flag there, which epgm needs, and every peer runs under the same conditions.
std::string enterNamespace() {
  if (geteuid() != 0)
    return "not root: no namespace with multicast, epgm is skipped";
  if (unshare(CLONE_NEWNET) != 0)
    return "cannot create a network namespace: epgm is skipped";
  for (const char* c :
       {"ip link set lo up", "ip link set lo multicast on", "ip route add 224.0.0.0/4 dev lo"}) {
    if (std::system((std::string(c) + " >/dev/null 2>&1").c_str()) != 0) {
      return std::string("'") + c + "' failed: epgm is skipped";
    }
  }
  return {};
}

bool portOpen(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool ok = connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  close(fd);
  return ok;
}

std::string svgPlot(const std::vector<Case>& cases) {
  const double w = 900, h = 560, left = 80, right = 220, top = 30, bottom = 60;
  double maxY = 1, minY = 1e9;
  double maxX = 1;
  for (const auto& c : cases) {
    for (const auto& r : c.rows) {
      if (r.received == 0)
        continue;
      maxY = std::max(maxY, r.median);
      minY = std::min(minY, r.median);
      maxX = std::max(maxX, static_cast<double>(r.ints * 4));
    }
  }
  minY = std::pow(10, std::floor(std::log10(std::max(minY, 1.0))));
  maxY = std::pow(10, std::ceil(std::log10(maxY)));
  const double minX = 4;
  auto x = [&](double v) {
    return left + (std::log10(v) - std::log10(minX)) / (std::log10(maxX) - std::log10(minX)) *
                      (w - left - right);
  };
  auto y = [&](double v) {
    return h - bottom -
           (std::log10(v) - std::log10(minY)) / (std::log10(maxY) - std::log10(minY)) *
               (h - top - bottom);
  };
  const char* colours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                           "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
  std::ostringstream s;
  s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << w << "' height='" << h
    << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' "
       "fill='white'/>\n";
  s << "<text x='" << left
    << "' y='18' font-size='14'>bench/net_rtt: median round-trip time "
       "(log-log)</text>\n";
  for (double v = minY; v <= maxY * 1.001; v *= 10) {
    s << "<line x1='" << left << "' x2='" << w - right << "' y1='" << y(v) << "' y2='" << y(v)
      << "' stroke='#ddd'/><text x='" << left - 6 << "' y='" << y(v) + 4 << "' text-anchor='end'>"
      << v << " µs</text>\n";
  }
  for (double v = minX; v <= maxX * 1.001; v *= 16) {
    const double px = x(v);
    std::string label = v >= 1048576 ? std::to_string(static_cast<long>(v / 1048576)) + " MiB"
                        : v >= 1024  ? std::to_string(static_cast<long>(v / 1024)) + " KiB"
                                     : std::to_string(static_cast<long>(v)) + " B";
    s << "<line x1='" << px << "' x2='" << px << "' y1='" << top << "' y2='" << h - bottom
      << "' stroke='#eee'/><text x='" << px << "' y='" << h - bottom + 16
      << "' text-anchor='middle'>" << label << "</text>\n";
  }
  s << "<text x='" << (left + w - right) / 2 << "' y='" << h - 20
    << "' text-anchor='middle'>payload (bytes of int32)</text>\n";
  int i = 0;
  for (const auto& c : cases) {
    if (c.rows.empty())
      continue;
    const char* colour = colours[i % 10];
    s << "<polyline fill='none' stroke='" << colour << "' stroke-width='2' points='";
    for (const auto& r : c.rows) {
      if (r.received > 0)
        s << x(static_cast<double>(r.ints * 4)) << "," << y(r.median) << " ";
    }
    s << "'/>\n<text x='" << w - right + 10 << "' y='" << top + 16 * i + 10 << "' fill='" << colour
      << "'>" << c.name << "</text>\n";
    ++i;
  }
  s << "</svg>\n";
  return s.str();
}

const Row* rowAt(const Case& c, std::size_t ints) {
  for (const auto& r : c.rows) {
    if (r.ints == ints && r.received > 0)
      return &r;
  }
  return nullptr;
}

int orchestrate(int argc, char** argv) {
  fs::path outDir = "build/bench";
  std::vector<std::string> passOn;
  std::string only;
  int rounds = 3;
  int count = 1000;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--only" && i + 1 < argc) {
      only = argv[++i];
    } else if (a == "--rounds" && i + 1 < argc) {
      rounds = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--count" && i + 1 < argc) {
      count = std::max(1, std::atoi(argv[++i]));
    } else if (a.rfind("--", 0) == 0 && i + 1 < argc) {
      passOn.push_back(a);
      passOn.push_back(argv[++i]);
    } else {
      outDir = a;
    }
  }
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
  };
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
    (void)c;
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

  // Table: median µs and loss per case and size.
  std::printf("\nnet_rtt: median round-trip time in µs (loss %% in brackets when not 0)\n");
  std::printf("%10s", "payload B");
  for (const auto& c : cases) {
    if (!c.rows.empty())
      std::printf(" %15s", c.name.c_str());
  }
  std::printf("\n");
  std::size_t maxInts = 0;
  for (const auto& c : cases) {
    for (const auto& r : c.rows)
      maxInts = std::max(maxInts, r.ints);
  }
  for (std::size_t ints = 1; ints <= maxInts; ints *= 2) {
    std::printf("%10zu", ints * 4);
    for (const auto& c : cases) {
      if (c.rows.empty())
        continue;
      const Row* r = nullptr;
      for (const auto& row : c.rows) {
        if (row.ints == ints)
          r = &row;
      }
      if (r == nullptr || r->received == 0) {
        std::printf(" %15s", "-");
      } else if (r->lossPct() > 0) {
        char cell[64];
        std::snprintf(cell, sizeof cell, "%.1f [%.1f%%]", r->median, r->lossPct());
        std::printf(" %15s", cell);
      } else {
        std::printf(" %15.1f", r->median);
      }
    }
    std::printf("\n");
  }

  // Ratios and goals, all from this run.
  std::map<std::string, const Case*> byName;
  for (const auto& c : cases)
    byName[c.name] = &c;
  nlohmann::json json = {{"benchmark", "net_rtt"},
                         {"cases", nlohmann::json::array()},
                         {"ratios", nlohmann::json::array()},
                         {"goals", nlohmann::json::array()}};
  struct Ratio {
    std::string ours, peer;
  };
  const std::vector<Ratio> ratios = {
      {"knowteam-tcp", "ros-tcp"},     {"knowteam-tcp", "zmq-tcp"},
      {"knowteam-ipc", "zmq-ipc"},     {"knowteam-epgm", "zmq-epgm"},
      {"knowteam-tcp", "fastdds-udp"}, {"knowteam-ipc", "fastdds-shm"}};
  std::printf("\nratios of median RTTs (ours / peer), per payload size in bytes\n%10s",
              "payload B");
  for (const auto& r : ratios)
    std::printf(" %26s", (r.ours + "/" + r.peer).c_str());
  std::printf("\n");
  double worstRos = 0, worstZmq = 0, worstSmall = 0;
  bool tcpLoss = false;
  for (std::size_t ints = 1; ints <= maxInts; ints *= 2) {
    std::printf("%10zu", ints * 4);
    for (const auto& r : ratios) {
      const Case* a = byName[r.ours];
      const Case* b = byName[r.peer];
      const Row* ra = a ? rowAt(*a, ints) : nullptr;
      const Row* rb = b ? rowAt(*b, ints) : nullptr;
      if (ra && rb) {
        const double q = ra->median / rb->median;
        std::printf(" %26.2f", q);
        json["ratios"].push_back(
            {{"ours", r.ours}, {"peer", r.peer}, {"ints", ints}, {"ratio", q}});
        if (r.peer == "ros-tcp")
          worstRos = std::max(worstRos, q);
        if (r.peer.rfind("zmq-", 0) == 0 && r.ours != "knowteam-epgm")
          worstZmq = std::max(worstZmq, q);
      } else {
        std::printf(" %26s", "-");
      }
    }
    std::printf("\n");
    for (const char* name : {"knowteam-ipc", "knowteam-tcp"}) {
      const Case* c = byName[name];
      if (const Row* r = c ? rowAt(*c, ints) : nullptr; r && ints * 4 <= 1024) {
        worstSmall = std::max(worstSmall, r->median);
      }
    }
  }
  if (const Case* c = byName["knowteam-tcp"]) {
    for (const auto& r : c->rows)
      tcpLoss = tcpLoss || r.received < r.sent;
  }
  auto goal = [&](const std::string& what, bool met, double value) {
    std::printf("goal %-62s %s (%.2f)\n", what.c_str(), met ? "met" : "NOT MET", value);
    json["goals"].push_back({{"goal", what}, {"met", met}, {"value", value}});
  };
  std::printf("\n");
  goal("median RTT <= 60 us for payloads <= 1 KiB over ipc and tcp (us)", worstSmall <= 60,
       worstSmall);
  goal("knowteam-tcp <= 0.5 x ros-tcp at every size (worst ratio)", worstRos > 0 && worstRos <= 0.5,
       worstRos);
  goal("no loss over tcp at any size (lost messages)", !tcpLoss, tcpLoss ? 1 : 0);
  goal("knowteam <= 1.2 x raw zmq over ipc and tcp (worst ratio)", worstZmq > 0 && worstZmq <= 1.2,
       worstZmq);

  fs::create_directories(outDir);
  std::ofstream csv(outDir / "net_rtt.csv");
  csv << "case,payload_ints,payload_bytes,sent,received,loss_pct,median_us,mean_us,p90_us,p99_us\n";
  for (const auto& c : cases) {
    if (!c.skipped.empty())
      std::printf("skipped %s: %s\n", c.name.c_str(), c.skipped.c_str());
    nlohmann::json jc = {
        {"name", c.name}, {"skipped", c.skipped}, {"rows", nlohmann::json::array()}};
    for (const auto& r : c.rows) {
      csv << c.name << "," << r.ints << "," << r.ints * 4 << "," << r.sent << "," << r.received
          << "," << r.lossPct() << "," << r.median << "," << r.mean << "," << r.p90 << "," << r.p99
          << "\n";
      jc["rows"].push_back({{"ints", r.ints},
                            {"sent", r.sent},
                            {"received", r.received},
                            {"median_us", r.median},
                            {"mean_us", r.mean},
                            {"p90_us", r.p90},
                            {"p99_us", r.p99}});
    }
    json["cases"].push_back(jc);
  }
  std::ofstream(outDir / "net_rtt.json") << json.dump(2) << "\n";
  std::ofstream(outDir / "net_rtt.svg") << svgPlot(cases);
  std::printf("results written to %s/net_rtt.{csv,json,svg}\n", outDir.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  knowteam::bench::rtt::pinFromEnvironment();
  if (argc >= 4 && (std::string(argv[1]) == "ping" || std::string(argv[1]) == "echo")) {
    const std::string role = argv[1], impl = argv[2], transport = argv[3];
    if (impl == "knowteam")
      return knowteam::bench::rtt::runKnowTeam(role, transport, argc - 3, argv + 3);
    if (impl == "zmq")
      return knowteam::bench::rtt::runRawZmq(role, transport, argc - 3, argv + 3);
    std::fprintf(stderr, "net_rtt: unknown peer '%s'\n", impl.c_str());
    return 2;
  }
  return orchestrate(argc, argv);
}
