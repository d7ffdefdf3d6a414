#pragma once

#include <filesystem>
#include <string>

namespace knowteam::studio {

// Where the console finds a running agent (`knowteam studio --kb-connect INBOX OUTBOX ...`).
struct AgentConsoleOptions {
  std::string inbox;               // the agent's inbox (its "inbox" address)
  std::string outbox;              // the agent's outbox, where its replies come from
  std::filesystem::path agent;     // the agent's public identity, NAME.pub
  std::filesystem::path identity;  // the Studio user's identity, NAME.id (a teacher of it)
  std::string team;                // a team key to encrypt the transport with (optional)
  double timeoutSeconds = 10;      // per request
};

}  // namespace knowteam::studio
