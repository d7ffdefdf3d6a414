#pragma once

// Shared by the agent runtime's benchmarks (issue 20: bench/agent_step.cpp, agent_startup.cpp,
// agent_team.cpp): the example team examples/teams/tidyup as the workload, its configuration
// written into a temporary folder (absolute paths, free or ephemeral ports), stand-ins for the
// plugin's behaviours, and latency statistics.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <netinet/in.h>
#include <stdexcept>
#include <string>
#include <sys/socket.h>
#include <unistd.h>
#include <vector>

#include "knowteam/agent/Plugin.hpp"
#include "knowteam/engine/runtime/Behaviour.hpp"
#include "knowteam/engine/runtime/ImplementationRegistry.hpp"

// Set by bench/CMakeLists.txt.
#ifndef KNOWTEAM_TIDYUP_DIR
#error "KNOWTEAM_TIDYUP_DIR (examples/teams/tidyup) is not defined"
#endif
#ifndef KNOWTEAM_TIDYUP_PLUGIN
#error "KNOWTEAM_TIDYUP_PLUGIN (libtidyup.so) is not defined"
#endif

namespace knowteam::bench::agentrt {

namespace fs = std::filesystem;

inline fs::path exampleDir() {
  return fs::path(KNOWTEAM_TIDYUP_DIR);
}
inline fs::path pluginFile() {
  return fs::path(KNOWTEAM_TIDYUP_PLUGIN);
}

// A folder under the system's temp directory, removed with everything in it at the end.
class TempDir {
 public:
  explicit TempDir(const std::string& prefix) {
    std::string pattern = (fs::temp_directory_path() / (prefix + "-XXXXXX")).string();
    if (mkdtemp(pattern.data()) == nullptr) {
      throw std::runtime_error("cannot make a temporary folder " + pattern);
    }
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// `n` distinct free tcp ports on the loopback, each bound to port 0 and read back; all sockets are
// held until every port is known, so none repeats.
inline std::vector<int> freePorts(std::size_t n) {
  std::vector<int> sockets, ports;
  for (std::size_t i = 0; i < n; ++i) {
    const int s = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    socklen_t len = sizeof a;
    if (s < 0 || ::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
        ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
      throw std::runtime_error("cannot find a free tcp port");
    }
    sockets.push_back(s);
    ports.push_back(ntohs(a.sin_port));
  }
  for (const int s : sockets) {
    ::close(s);
  }
  return ports;
}

inline std::string loopback(int port) {
  return "tcp://127.0.0.1:" + std::to_string(port);
}

// What differs between the configurations the benchmarks write; everything else is the example's
// alpha.yaml (docs/formats/agent-config.md): its programs, plans, plugin and world model.
struct ConfigOptions {
  fs::path identity = exampleDir() / "keys/alpha.id";
  fs::path journal;  // empty: the knowledge base in memory
  bool simulatedClock = false;
  std::string threading;  // empty: the example's (threads)
  double frequency = 10;  // the example's
  bool arm = true;
  std::string logLevel = "warn";
  bool dialogue = true;
  std::string inbox, outbox;  // empty: free ports
  bool network = false;
  std::string bind = "tcp://127.0.0.1:*";
  std::vector<std::string> peers;
  std::vector<fs::path> humans = {exampleDir() / "keys/alice.pub"};  // alice teaches
  bool plugin = true;
};

inline std::string quoted(const std::string& s) {
  return nlohmann::json(s).dump();  // a JSON string is a YAML double-quoted scalar
}

inline std::string configYaml(const ConfigOptions& o) {
  const fs::path ex = exampleDir();
  std::string y;
  y += "identity: " + quoted(o.identity.string()) + "\n";
  if (!o.journal.empty()) {
    y += "journal: " + quoted(o.journal.string()) + "\n";
  }
  y += "programs: [" + quoted((ex / "kb/tidy.lp").string()) + "]\n";
  y += "clock: " + std::string(o.simulatedClock ? "simulated" : "system") + "\n";
  y += "log: {level: " + o.logLevel + "}\n";
  y += "plans:\n  folders: " + quoted((ex / "plans").string()) + "\n  master: Tidy\n";
  y += "  frequency: " + std::to_string(o.frequency) + "\n";
  if (!o.threading.empty()) {
    y += "  threading: " + o.threading + "\n";
  }
  y += o.arm ? "  capabilities: {arm: \"yes\"}\n" : "  capabilities: {}\n";
  if (o.network) {
    y += "network:\n  bind: [" + quoted(o.bind) + "]\n  peers: [";
    for (std::size_t i = 0; i < o.peers.size(); ++i) {
      y += (i > 0 ? ", " : "") + quoted(o.peers[i]);
    }
    y += "]\n";
  }
  if (o.dialogue) {
    const auto ports = freePorts(2);
    const std::string inbox = o.inbox.empty() ? loopback(ports[0]) : o.inbox;
    const std::string outbox = o.outbox.empty() ? loopback(ports[1]) : o.outbox;
    y += "inbox: " + quoted(inbox) + "\noutbox: " + quoted(outbox) + "\npeers:\n";
    for (const auto& h : o.humans) {
      y += "  - {identity: " + quoted(h.string()) + ", role: human}\n";
    }
    y += "teachers: [alice]\n";
  }
  if (o.plugin) {
    y += "plugins: [" + quoted(pluginFile().string()) + "]\n";
  }
  // The example's world model (alpha.yaml).
  y += R"yaml(worldModel:
  buffers:
    - {name: position, capacity: 4}
    - {name: sightings, capacity: 32, maxAgeSeconds: 10}
    - {name: delivered, capacity: 8}
  nodes:
    - name: eyes
      type: watcher
      inputs: [position]
      outputs: [sightings]
      params:
        things: {cup1: bedroom, cup2: kitchen, book1: hall}
    - {name: seen, type: external, buffer: sightings, key: thing, atom: "seen({thing},{room})"}
    - {name: done, type: external, buffer: delivered, key: thing, atom: "delivered({thing})"}
    - {name: wanted, type: external, buffer: commands, key: number, atom: "wanted({thing},{to})"}
)yaml";
  return y;
}

inline fs::path writeConfig(const fs::path& file, const ConfigOptions& o) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << configYaml(o);
  return file;
}

// Stand-ins for the plugin's behaviours Patrol and Carry that do nothing: with them nothing
// reaches the world model, so its buffers, the knowledge base and the dialogue stay idle.
class Still final : public engine::Behaviour {
 public:
  void run(engine::BehaviourContext&) override {}
};

inline void registerStandIns(engine::ImplementationRegistry& registry) {
  registry.addBehaviour("Patrol", [] { return std::make_unique<Still>(); });
  registry.addBehaviour("Carry", [] { return std::make_unique<Still>(); });
}

inline void registerStandIns(agent::PluginRegistrar& registrar) {
  registerStandIns(registrar.implementations());
}

// The q-quantile (0..1) of `v`, nearest rank.
inline double percentile(std::vector<double> v, double q) {
  if (v.empty()) {
    return 0;
  }
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::clamp<std::size_t>(rank, 1, v.size()) - 1];
}

inline double median(const std::vector<double>& v) {
  return percentile(v, 0.5);
}

inline double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) {
    s += x;
  }
  return v.empty() ? 0 : s / static_cast<double>(v.size());
}

using SteadyClock = std::chrono::steady_clock;

inline double nsSince(SteadyClock::time_point start) {
  return std::chrono::duration<double, std::nano>(SteadyClock::now() - start).count();
}

}  // namespace knowteam::bench::agentrt
