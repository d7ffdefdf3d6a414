#pragma once

#include <memory>
#include <mutex>
#include <string>

#include "knowteam/core/SystemClock.hpp"
#include "knowteam/dialogue/DialogueAgent.hpp"
#include "knowteam/studio/AgentConsoleOptions.hpp"
#include "knowteam/studio/KbConsole.hpp"

namespace knowteam::studio {

// The console on a running agent's knowledge base (`knowteam agent`): every call is one sealed
// console request (dialogue::ConsoleRequest, a Command) to the agent, whose console runs it in
// the `knowteam kb` language and keeps the history and undo (apps/knowteam AgentConsole). The
// agent answers only its teachers; a refusal comes back as {ok: false, error: its reason}, and an
// agent that does not answer in time as an error that says so. Thread-safe.
class AgentKbConsole final : public KbConsole {
 public:
  // Throws InputError for identity files that cannot be read.
  explicit AgentKbConsole(AgentConsoleOptions options);
  ~AgentKbConsole() override;

  nlohmann::json run(const std::string& command) override;
  nlohmann::json undo() override;
  nlohmann::json state() override;

 private:
  nlohmann::json ask(dialogue::ConsoleRequest request);

  AgentConsoleOptions options_;
  dialogue::Peer agentPeer_;
  std::string target_;
  SystemClock clock_;
  net::Context context_;
  std::unique_ptr<dialogue::DialogueAgent> me_;
  std::mutex mutex_;
};

}  // namespace knowteam::studio
