#pragma once

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>

#include "knowteam/studio/ChangeSignal.hpp"

namespace knowteam::net {
class Context;
class Subscriber;
}  // namespace knowteam::net

namespace knowteam::studio {

struct WumpusViewOptions {
  std::string connect;          // the Wumpus server's publish address (wumpus serve --publish)
  std::filesystem::path world;  // its .wwf file, to show traps, wumpi and gold (optional)
};

// A live view of a game of `knowteam wumpus serve`: the agents as the server's answers show them
// (SpawnResponse, ActionResponse: cell, heading, arrow, gold, alive, exited), the cells they
// visited with what they perceived there (breeze, stench, glitter), whose turn it is, the game's
// end, and, when the world file is given, the hidden truth (traps, wumpi, gold, ladders).
class WumpusView {
 public:
  // Throws InputError (file and reason) for a world file the server would refuse.
  explicit WumpusView(WumpusViewOptions options);
  ~WumpusView();
  WumpusView(const WumpusView&) = delete;
  WumpusView& operator=(const WumpusView&) = delete;

  void start();
  void close();

  // {version, connect, size, turn, whoseTurn, agents, visited, actions, over, world}
  nlohmann::json snapshot() const;
  std::uint64_t waitNewer(std::uint64_t seen, std::chrono::milliseconds timeout) const;

  struct Status {
    int x = 0, y = 0;
    std::string heading;
    bool hasArrow = false, hasGold = false, alive = true, exited = false, exhausted = false;
    std::uint32_t actions = 0;
  };
  struct Sensed {
    bool breeze = false, stench = false, glitter = false, scream = false, bump = false;
  };
  // Applied by the subscriber; public for tests.
  void agentSeen(int agentId, const Status& status, const Sensed& sensed,
                 std::optional<std::string> action, std::uint64_t turn);
  void turnOf(int agentId, std::uint64_t turn);
  void over(bool solved, std::uint64_t turns, std::uint32_t leftWithGold);

 private:
  WumpusViewOptions options_;
  nlohmann::json world_;  // null without a world file
  int size_ = 0;
  std::unique_ptr<net::Context> context_;
  std::unique_ptr<net::Subscriber> subscriber_;
  mutable std::mutex mutex_;
  mutable ChangeSignal changes_;
  std::map<int, Status> agents_;
  std::map<std::pair<int, int>, Sensed> visited_;
  std::deque<nlohmann::json> actions_;
  nlohmann::json over_;
  std::uint64_t turn_ = 0;
  int whoseTurn_ = 0;
};

}  // namespace knowteam::studio
