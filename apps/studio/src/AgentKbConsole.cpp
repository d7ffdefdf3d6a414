#include "knowteam/studio/AgentKbConsole.hpp"

#include <sstream>

#include "knowteam/core/Error.hpp"
#include "knowteam/dialogue/IdentityFile.hpp"
#include "knowteam/dialogue/OpenDialogues.hpp"
#include "knowteam/net/TeamKeyStore.hpp"

namespace knowteam::studio {

using nlohmann::json;

namespace {

// How often a request is sent again until the agent answers (PUB/SUB drops what it sends before
// the subscription has arrived); the agent carries a request out once and repeats its reply.
constexpr auto kResend = std::chrono::milliseconds(200);

}  // namespace

AgentKbConsole::AgentKbConsole(AgentConsoleOptions options) : options_(std::move(options)) {
  if (options_.inbox.empty() || options_.outbox.empty())
    throw InputError("the console needs the agent's inbox and outbox (--kb-connect INBOX OUTBOX)");
  if (options_.agent.empty())
    throw InputError("the console needs the agent's public identity (--kb-agent NAME.pub)");
  if (options_.identity.empty())
    throw InputError("the console needs your identity (--kb-identity NAME.id)");
  const dialogue::Identity self = dialogue::loadIdentity(options_.identity);
  agentPeer_ = dialogue::loadPeer(options_.agent, dialogue::PeerRole::Teammate);
  target_ = "agent " + agentPeer_.name + " (" + options_.inbox + ") as " + self.name;
  dialogue::Directory peers;
  peers.add(agentPeer_);
  dialogue::DialogueAgentOptions agentOptions;
  if (!options_.team.empty()) {
    agentOptions.teamKey =
        net::TeamKeyStore(net::TeamKeyStore::defaultDirectory()).load(options_.team).keys;
  }
  me_ = std::make_unique<dialogue::DialogueAgent>(context_, self, std::move(peers), clock_, nullptr,
                                                  agentOptions);
  me_->connectToInbox(options_.inbox);
  me_->connect(options_.outbox);
  me_->start();
}

AgentKbConsole::~AgentKbConsole() {
  me_->stop();
}

json AgentKbConsole::ask(dialogue::ConsoleRequest request) {
  std::lock_guard lock(mutex_);
  json out = {{"ok", false},
              {"output", ""},
              {"error", ""},
              {"history", json::array()},
              {"statistics", ""},
              {"models", ""},
              {"queries", json::array()},
              {"target", target_}};
  try {
    const auto reply =
        me_->requestReliably(agentPeer_.id, dialogue::Performative::Command, std::move(request),
                             fromSeconds(options_.timeoutSeconds), kResend);
    if (const auto* r = std::get_if<dialogue::ConsoleReply>(&reply.content)) {
      out["ok"] = r->ok;
      out["output"] = r->output;
      out["error"] = r->error;
      out["history"] = r->history;
      out["statistics"] = r->statistics;
      out["models"] = r->models;
      out["queries"] = r->queries;
    } else if (const auto* status = std::get_if<dialogue::Status>(&reply.content)) {
      out["error"] = status->reason;
    } else {
      out["error"] = "the agent answered with something other than a console reply";
    }
  } catch (const dialogue::DialogueTimeout&) {
    std::ostringstream error;
    error << "no reply from " << agentPeer_.name << " within " << options_.timeoutSeconds
          << " s: is it running at " << options_.inbox << ", and does it know your identity?";
    out["error"] = error.str();
  }
  return out;
}

json AgentKbConsole::run(const std::string& command) {
  return ask({dialogue::ConsoleOp::Run, command});
}

json AgentKbConsole::undo() {
  return ask({dialogue::ConsoleOp::Undo, ""});
}

json AgentKbConsole::state() {
  return ask({dialogue::ConsoleOp::State, ""});
}

}  // namespace knowteam::studio
