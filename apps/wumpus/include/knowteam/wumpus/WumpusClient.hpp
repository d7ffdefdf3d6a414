#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "knowteam/core/Logger.hpp"
#include "knowteam/net/Context.hpp"
#include "knowteam/wumpus/AspAgent.hpp"
#include "knowteam/wumpus/Game.hpp"

namespace knowteam::wumpus {

struct ClientOptions {
  std::string serverPublish;  // the simulator's publishEndpoint()
  std::string serverRequest;  // the simulator's requestEndpoint()
  int agentId = 1;
  bool sharing = false;                      // send Informs to teammates and use theirs
  std::vector<int> teammates;                // ids of the other agents (receivers of its Informs)
  std::chrono::milliseconds resend{100};     // spawn requests until answered
  std::chrono::milliseconds timeout{60000};  // give up when the simulator is silent this long
  AspAgentOptions agent;
};

// One ASP agent playing against a WumpusServer over the middleware.
class WumpusClient {
 public:
  WumpusClient(net::Context& context, ClientOptions options);
  // Plays until the agent died, left, ran out of actions or the game ended. Throws StateError if
  // the simulator refused the spawn or stayed silent longer than the timeout.
  AgentResult play();

 private:
  net::Context& context_;
  ClientOptions options_;
};

}  // namespace knowteam::wumpus
