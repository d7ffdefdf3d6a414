#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "knowteam/core/Logger.hpp"
#include "knowteam/net/Context.hpp"
#include "knowteam/net/Publisher.hpp"
#include "knowteam/net/Subscriber.hpp"
#include "knowteam/wumpus/Simulator.hpp"

namespace knowteam::wumpus {

struct ServerOptions {
  std::string publishAddress = "tcp://127.0.0.1:*";  // where agents hear the simulator
  std::string requestAddress = "tcp://127.0.0.1:*";  // where agents talk to it
  std::size_t expectedAgents = 0;                    // start when this many spawned; 0: all ladders
  int maxActionsPerAgent = 0;
  Logger log;
};

// The simulator over the middleware (thesis §11.1.3): agents request to spawn, the simulator
// answers, then notifies one agent after the other (YourTurn), executes the action it sends and
// answers with the new perceptions. Actions from agents that were not notified are answered
// with accepted = false and change nothing, so a run replays exactly. After each accepted action
// the agent debriefs (possibly with an Inform for its teammates); the simulator hands the Inform
// out with the next YourTurn of each receiver and then notifies the next agent.
class WumpusServer {
 public:
  WumpusServer(net::Context& context, World world, ServerOptions options = {});
  ~WumpusServer();
  WumpusServer(const WumpusServer&) = delete;
  WumpusServer& operator=(const WumpusServer&) = delete;

  const std::string& publishEndpoint() const { return publishEndpoint_; }
  const std::string& requestEndpoint() const { return requestEndpoint_; }

  // Handles what arrived within `timeout`; returns false once the game is over.
  bool poll(std::chrono::milliseconds timeout);
  // Polls until the game is over or `deadline` passes (wall clock); true if it is over.
  bool runUntilOver(std::chrono::steady_clock::time_point deadline);

  const Simulator& simulator() const { return sim_; }
  std::uint64_t refused() const { return refused_; }
  std::uint64_t informsRelayed() const { return informs_; }

 private:
  void onSpawn(std::uint32_t agentId);
  void onAction(std::uint32_t agentId, std::uint64_t turn, Action action);
  void onDebrief(std::uint32_t agentId, std::uint64_t turn, std::vector<std::byte> inform);
  void notifyTurn();
  void sendSpawnResponse(std::uint32_t agentId, bool accepted, const std::string& error);
  void announceOver();

  World world_;
  ServerOptions options_;
  Simulator sim_;
  net::Publisher publisher_;
  net::Subscriber subscriber_;
  std::string publishEndpoint_, requestEndpoint_;
  std::map<int, std::vector<std::vector<std::byte>>> mailboxes_;
  bool overAnnounced_ = false;
  std::optional<std::pair<int, std::uint64_t>> awaitingDebrief_;
  std::uint64_t refused_ = 0;
  std::uint64_t informs_ = 0;
};

}  // namespace knowteam::wumpus
