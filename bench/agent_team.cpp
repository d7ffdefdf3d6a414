// Ten agents of the example team as processes on this machine at 30 Hz (issue 20): `knowteam
// agent` processes on configurations generated in a temporary folder (the example's alpha.yaml
// with `plans.frequency: 30`, its plans, knowledge base, plugin and world model; identities made
// with `knowteam identity make NAME --dir D`; one journal each; team channel and speech acts on
// free tcp ports of the loopback, every agent subscribed to all the others; two of three with an
// arm, as alpha, beta and gamma). Once every agent is up and the team has had a few seconds to
// settle, the CPU each process used is read from /proc/<pid>/stat (utime + stime) at the start
// and the end of a measuring window, and by thread from /proc/<pid>/task/*/stat. The agents'
// own reports (`--report`) give their cycles per second and the team each one sees. Runs with
// behaviours on threads (the example's default) and then inline. Every child is killed at the
// end (SIGTERM, then SIGKILL), also when the driver is interrupted; a child dies with the driver
// (PR_SET_PDEATHSIG).
//   build/bin/bench/agent_team [OUTDIR] [AGENTS] [SECONDS] [MODES]
// AGENTS (default 10), SECONDS measured (default 20), MODES: threads,inline (default both).
// Goal: the ten agents use less than one core in total.
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <map>
#include <signal.h>
#include <sstream>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "AgentBench.hpp"

#ifndef KNOWTEAM_CLI
#error "KNOWTEAM_CLI (the knowteam executable) is not defined"
#endif

using namespace knowteam::bench::agentrt;
using nlohmann::json;

namespace {

std::atomic<bool> interrupted{false};

void onSignal(int) {
  interrupted = true;
}

// Sleeps `seconds`, waking early when the driver is interrupted; false then.
bool pause(double seconds) {
  const auto until = SteadyClock::now() + std::chrono::duration<double>(seconds);
  while (SteadyClock::now() < until) {
    if (interrupted) {
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return !interrupted;
}

// Starts `argv` with its output to `log` (appended or truncated); the child dies with this
// process (PR_SET_PDEATHSIG).
pid_t spawnLogged(const std::vector<std::string>& argv, const fs::path& log, int logFlags) {
  const pid_t parent = ::getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    throw std::runtime_error("fork failed");
  }
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) {
      _exit(1);
    }
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | logFlags, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    std::vector<char*> args;
    for (const auto& a : argv) {
      args.push_back(const_cast<char*>(a.c_str()));
    }
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    _exit(127);
  }
  return pid;
}

// Runs a command to its end (identity making); throws when it fails.
void runToEnd(const std::vector<std::string>& argv, const fs::path& log) {
  const pid_t pid = spawnLogged(argv, log, O_APPEND);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("failed: " + argv[0] + " " + argv[1] + " (see " + log.string() + ")");
  }
}

// The agents' processes; the destructor stops every one still running: SIGTERM, up to 5 s,
// then SIGKILL, and reaps them.
class Children {
 public:
  ~Children() { stopAll(); }

  pid_t spawn(const std::vector<std::string>& argv, const fs::path& log) {
    const pid_t pid = spawnLogged(argv, log, O_TRUNC);
    pids_.push_back(pid);
    return pid;
  }

  // Still running (not reaped); reaps those that ended.
  bool alive(pid_t pid) {
    if (std::find(pids_.begin(), pids_.end(), pid) == pids_.end()) {
      return false;
    }
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      pids_.erase(std::find(pids_.begin(), pids_.end(), pid));
      ended_[pid] = status;
      return false;
    }
    return true;
  }

  // Returns how many ended by SIGTERM cleanly (exit 0) before the SIGKILL.
  std::size_t stopAll() {
    for (const pid_t pid : pids_) {
      ::kill(pid, SIGTERM);
    }
    std::size_t clean = 0;
    const auto deadline = SteadyClock::now() + std::chrono::seconds(5);
    while (!pids_.empty() && SteadyClock::now() < deadline) {
      for (auto it = pids_.begin(); it != pids_.end();) {
        int status = 0;
        if (::waitpid(*it, &status, WNOHANG) == *it) {
          clean += WIFEXITED(status) && WEXITSTATUS(status) == 0 ? 1 : 0;
          it = pids_.erase(it);
        } else {
          ++it;
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    for (const pid_t pid : pids_) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
    }
    pids_.clear();
    return clean;
  }

 private:
  std::vector<pid_t> pids_;
  std::map<pid_t, int> ended_;
};

std::string readAll(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// utime + stime in clock ticks from a /proc/.../stat line, and the command name.
struct CpuTicks {
  std::string comm;
  long long ticks = -1;
};

CpuTicks readStat(const fs::path& file) {
  const std::string s = readAll(file);
  const auto open = s.find('('), close = s.rfind(')');
  if (open == std::string::npos || close == std::string::npos) {
    return {};
  }
  CpuTicks t;
  t.comm = s.substr(open + 1, close - open - 1);
  std::istringstream rest(s.substr(close + 2));
  std::string field;
  long long utime = 0, stime = 0;
  // Fields after the name: state(3) ... utime(14) stime(15).
  for (int i = 3; i <= 15 && rest >> field; ++i) {
    if (i == 14) {
      utime = std::stoll(field);
    } else if (i == 15) {
      stime = std::stoll(field);
    }
  }
  t.ticks = utime + stime;
  return t;
}

// Every thread of a process: tid -> (name, ticks).
std::map<std::string, CpuTicks> threadTicks(pid_t pid) {
  std::map<std::string, CpuTicks> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/proc/" + std::to_string(pid) + "/task", ec)) {
    out[e.path().filename().string()] = readStat(e.path() / "stat");
  }
  return out;
}

// The machine's busy and total ticks from /proc/stat (all CPUs).
std::pair<long long, long long> machineTicks() {
  std::istringstream in(readAll("/proc/stat"));
  std::string cpu;
  in >> cpu;
  long long v = 0, total = 0, idle = 0;
  for (int i = 0; i < 8 && in >> v; ++i) {
    total += v;
    if (i == 3 || i == 4) {
      idle += v;  // idle, iowait
    }
  }
  return {total - idle, total};
}

// The last two `state {...}` lines an agent printed (--report).
std::vector<json> states(const fs::path& log) {
  std::vector<json> out;
  std::istringstream in(readAll(log));
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("state ", 0) == 0) {
      try {
        out.push_back(json::parse(line.substr(6)));
      } catch (const std::exception&) {
      }
    }
  }
  return out;
}

struct AgentProcess {
  std::string name;
  fs::path config, log;
  pid_t pid = 0;
  long long ticks0 = 0, ticks1 = 0;
  std::map<std::string, CpuTicks> threads0, threads1;
};

struct ModeResult {
  std::string mode;
  double upSeconds = 0;  // from the first spawn until every agent announced itself
  double windowSeconds = 0;
  std::vector<double> cpuPercent;  // per agent, of one core
  double totalPercent = 0;
  double machinePercent = 0;  // the whole machine's busy share over the window (all CPUs)
  std::vector<double> cyclesPerSecond;
  std::vector<std::size_t> teamSizes;
  std::map<std::string, double> byThreadName;              // % of one core, summed over the agents
  std::vector<std::pair<double, std::string>> topThreads;  // of all agents' threads
  std::size_t threadsPerAgent = 0;
  std::size_t cleanStops = 0;
  bool allAlive = true;
};

ModeResult runMode(const fs::path& root, const std::string& mode, std::size_t count, double seconds,
                   const std::vector<fs::path>& identities, const fs::path& alice) {
  ModeResult result;
  result.mode = mode;
  const fs::path dir = root / mode;
  fs::create_directories(dir / "logs");
  const auto ports = freePorts(3 * count);
  std::vector<AgentProcess> agents(count);
  for (std::size_t k = 0; k < count; ++k) {
    ConfigOptions o;
    o.identity = identities[k];
    o.journal = dir / "state" / ("robot" + std::to_string(k) + ".journal");
    o.frequency = 30;
    o.threading = mode == "threads" ? "" : mode;  // threads: the example's default
    o.arm = k % 3 != 2;
    o.logLevel = "info";  // the example's
    o.network = true;
    o.bind = loopback(ports[3 * k]);
    for (std::size_t j = 0; j < count; ++j) {
      if (j != k) {
        o.peers.push_back(loopback(ports[3 * j]));
      }
    }
    o.inbox = loopback(ports[3 * k + 1]);
    o.outbox = loopback(ports[3 * k + 2]);
    o.humans = {alice};
    agents[k].name = "robot" + std::to_string(k);
    agents[k].config = writeConfig(dir / (agents[k].name + ".yaml"), o);
    agents[k].log = dir / "logs" / (agents[k].name + ".log");
  }

  Children children;
  const auto spawned = SteadyClock::now();
  for (auto& a : agents) {
    a.pid = children.spawn({KNOWTEAM_CLI, "agent", "--config", a.config.string(), "--report", "5"},
                           a.log);
  }
  // Up: each has printed its announcement (`agent NAME (id ...) listening: ...`).
  for (bool up = false; !up;) {
    up = true;
    for (auto& a : agents) {
      if (!children.alive(a.pid)) {
        throw std::runtime_error(a.name + " ended while starting: " + readAll(a.log));
      }
      up = up && readAll(a.log).find("agent " + a.name + " (id") != std::string::npos;
    }
    if (std::chrono::duration<double>(SteadyClock::now() - spawned).count() > 60) {
      throw std::runtime_error("the agents were not up within 60 s");
    }
    if (!up && !pause(0.05)) {
      return result;
    }
  }
  result.upSeconds = std::chrono::duration<double>(SteadyClock::now() - spawned).count();
  std::printf("%s: %zu agents up in %.2f s; settling 3 s, then measuring %.0f s\n", mode.c_str(),
              count, result.upSeconds, seconds);
  std::fflush(stdout);
  if (!pause(3.0)) {
    return result;
  }

  const auto m0 = machineTicks();
  const auto w0 = SteadyClock::now();
  for (auto& a : agents) {
    a.ticks0 = readStat("/proc/" + std::to_string(a.pid) + "/stat").ticks;
    a.threads0 = threadTicks(a.pid);
  }
  if (!pause(seconds)) {
    return result;
  }
  for (auto& a : agents) {
    a.ticks1 = readStat("/proc/" + std::to_string(a.pid) + "/stat").ticks;
    a.threads1 = threadTicks(a.pid);
  }
  const auto m1 = machineTicks();
  result.windowSeconds = std::chrono::duration<double>(SteadyClock::now() - w0).count();
  result.machinePercent =
      100.0 * static_cast<double>(m1.first - m0.first) / static_cast<double>(m1.second - m0.second);
  const double hz = static_cast<double>(::sysconf(_SC_CLK_TCK));
  const auto percent = [&](long long ticks) {
    return 100.0 * static_cast<double>(ticks) / hz / result.windowSeconds;
  };
  for (auto& a : agents) {
    result.allAlive = result.allAlive && children.alive(a.pid) && a.ticks1 >= 0;
    const double p = percent(a.ticks1 - a.ticks0);
    result.cpuPercent.push_back(p);
    result.totalPercent += p;
    result.threadsPerAgent = std::max(result.threadsPerAgent, a.threads1.size());
    for (const auto& [tid, t1] : a.threads1) {
      const auto it = a.threads0.find(tid);
      const long long before = it != a.threads0.end() ? it->second.ticks : 0;
      const double tp = percent(t1.ticks - before);
      result.byThreadName[t1.comm] += tp;
      result.topThreads.emplace_back(tp, a.name + "/" + tid + " (" + t1.comm + ")");
    }
  }
  std::sort(result.topThreads.rbegin(), result.topThreads.rend());
  result.topThreads.resize(std::min<std::size_t>(result.topThreads.size(), 8));
  // Wait for one more report, so that the last two reports lie in the window.
  pause(5.5);
  for (auto& a : agents) {
    const auto s = states(a.log);
    double rate = 0;
    std::size_t team = 0;
    if (s.size() >= 2) {
      rate = (s.back().value("cycles", 0.0) - s[s.size() - 2].value("cycles", 0.0)) / 5.0;
      team = s.back().contains("team") ? s.back()["team"].size() : 0;
    }
    result.cyclesPerSecond.push_back(rate);
    result.teamSizes.push_back(team);
  }
  result.cleanStops = children.stopAll();
  return result;
}

}  // namespace

int runAll(int argc, char** argv) {
  if (argc > 1 && argv[1][0] == '-') {
    std::printf("usage: %s [OUTDIR] [AGENTS] [SECONDS] [MODES]\n", argv[0]);
    return std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h" ? 0 : 2;
  }
  const fs::path outDir = argc > 1 ? fs::path(argv[1]) : fs::path("build/bench");
  const std::size_t count = argc > 2 ? std::stoul(argv[2]) : 10;
  const double seconds = argc > 3 ? std::stod(argv[3]) : 20;
  std::vector<std::string> modes = {"threads", "inline"};
  if (argc > 4) {
    modes.clear();
    std::istringstream list(argv[4]);
    for (std::string m; std::getline(list, m, ',');) {
      modes.push_back(m);
    }
  }
  struct sigaction action {};
  action.sa_handler = onSignal;
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
  ::sigaction(SIGHUP, &action, nullptr);

  TempDir dir("knowteam-agent-team");
  std::vector<fs::path> identities;
  for (std::size_t k = 0; k < count; ++k) {
    const std::string name = "robot" + std::to_string(k);
    runToEnd({KNOWTEAM_CLI, "identity", "make", name, "--dir", (dir.path() / "keys").string()},
             dir.path() / "identity.log");
    identities.push_back(dir.path() / "keys" / (name + ".id"));
  }
  runToEnd({KNOWTEAM_CLI, "identity", "make", "alice", "--dir", (dir.path() / "keys").string()},
           dir.path() / "identity.log");
  const fs::path alice = dir.path() / "keys/alice.pub";

  double load1 = 0;
  std::ifstream("/proc/loadavg") >> load1;
  std::vector<ModeResult> results;
  for (const auto& mode : modes) {
    results.push_back(runMode(dir.path(), mode, count, seconds, identities, alice));
    if (interrupted) {
      std::fprintf(stderr, "interrupted: every agent stopped\n");
      return 130;
    }
  }

  json out = {{"benchmark", "agent_team"},
              {"agents", count},
              {"seconds", seconds},
              {"frequency_hz", 30},
              {"cpus", std::thread::hardware_concurrency()},
              {"load_average_before", load1},
              {"modes", json::array()}};
  bool goalMet = true;
  for (const auto& r : results) {
    std::printf("\n%s: %zu agents at 30 Hz, %.1f s window, up in %.2f s, %zu threads each\n",
                r.mode.c_str(), count, r.windowSeconds, r.upSeconds, r.threadsPerAgent);
    std::printf("%-10s %12s %12s %8s\n", "agent", "cpu % core", "cycles/s", "team");
    for (std::size_t k = 0; k < r.cpuPercent.size(); ++k) {
      std::printf("robot%-5zu %12.2f %12.1f %8zu\n", k, r.cpuPercent[k], r.cyclesPerSecond[k],
                  r.teamSizes[k]);
    }
    std::printf("%-10s %12.2f   (median agent %.2f, max %.2f)\n", "total", r.totalPercent,
                median(r.cpuPercent), percentile(r.cpuPercent, 1.0));
    std::printf("machine busy over the window (all %u CPUs, everyone's work): %.1f %%\n",
                std::thread::hardware_concurrency(), r.machinePercent);
    std::printf("by thread name (summed over the agents, %% of one core):");
    for (const auto& [name, p] : r.byThreadName) {
      std::printf("  %s %.2f", name.c_str(), p);
    }
    std::printf("\nbusiest threads:");
    for (const auto& [p, name] : r.topThreads) {
      std::printf("  %s %.2f", name.c_str(), p);
    }
    std::printf("\nstopped cleanly by SIGTERM: %zu of %zu; all alive during the window: %s\n",
                r.cleanStops, count, r.allAlive ? "yes" : "no");
    const bool met = r.totalPercent < 100.0 && r.allAlive;
    goalMet = goalMet && met;
    std::printf(
        "goal %-66s %s (%.2f)\n",
        (r.mode + ": " + std::to_string(count) + " agents at 30 Hz use < 1 core (% core)").c_str(),
        met ? "met" : "NOT MET", r.totalPercent);
    json threads = json::array();
    for (const auto& [p, name] : r.topThreads) {
      threads.push_back({{"thread", name}, {"cpu_percent", p}});
    }
    out["modes"].push_back({{"mode", r.mode},
                            {"up_seconds", r.upSeconds},
                            {"window_seconds", r.windowSeconds},
                            {"cpu_percent_per_agent", r.cpuPercent},
                            {"cpu_percent_total", r.totalPercent},
                            {"machine_busy_percent", r.machinePercent},
                            {"cycles_per_second", r.cyclesPerSecond},
                            {"team_sizes", r.teamSizes},
                            {"threads_per_agent", r.threadsPerAgent},
                            {"cpu_percent_by_thread_name", r.byThreadName},
                            {"busiest_threads", threads},
                            {"clean_stops", r.cleanStops},
                            {"all_alive", r.allAlive},
                            {"goal_under_one_core", r.totalPercent < 100.0 && r.allAlive}});
  }
  fs::create_directories(outDir);
  std::ofstream(outDir / "agent_team.json") << out.dump(2) << "\n";
  std::printf("results written to %s\n", (outDir / "agent_team.json").c_str());
  (void)goalMet;  // a missed goal is reported, not an error
  return 0;
}

// Every path out of runAll() unwinds, so the children's destructor stops every agent.
int main(int argc, char** argv) {
  try {
    return runAll(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "agent_team: %s\n", e.what());
    return 1;
  }
}
