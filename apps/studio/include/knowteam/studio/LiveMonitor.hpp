#pragma once

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "knowteam/studio/ChangeSignal.hpp"

namespace knowteam::net {
class Context;
class Subscriber;
}  // namespace knowteam::net

namespace knowteam::studio {

// What the Studio knows about a running team: the engines' messages (EngineInfo, PlanTreeInfo,
// AgentAnnouncement, RoleSwitch) received over the middleware, per agent. Readers wait for a
// newer version instead of polling, so the browser's event stream gets each change once.
class LiveMonitor {
 public:
  LiveMonitor();
  ~LiveMonitor();
  LiveMonitor(const LiveMonitor&) = delete;
  LiveMonitor& operator=(const LiveMonitor&) = delete;

  // Connects to publishers (ZeroMQ addresses, e.g. tcp://127.0.0.1:5555) and starts receiving.
  void connect(const std::vector<std::string>& addresses);
  // Binds an address publishers can connect to; returns the bound endpoint.
  std::string bind(const std::string& address);
  void start();

  // {version, addresses, agents: [{id, name, masterPlan, plan, state, role, task, team,
  //  stateIds, succeededEntryPoints, messages}]}
  nlohmann::json snapshot() const;
  std::uint64_t version() const;
  // Waits until the version is above `seen` or the timeout passed; returns the version.
  std::uint64_t waitNewer(std::uint64_t seen, std::chrono::milliseconds timeout) const;
  void close();

 private:
  nlohmann::json& agent(std::uint64_t id);

  std::unique_ptr<net::Context> context_;
  std::unique_ptr<net::Subscriber> subscriber_;
  std::vector<std::string> addresses_;
  mutable std::mutex mutex_;
  mutable ChangeSignal changes_;
  std::map<std::uint64_t, nlohmann::json> agents_;
};

}  // namespace knowteam::studio
