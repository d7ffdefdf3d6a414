// knowteam identity | teach: identities, and the teaching CLI (the agent: AgentCommand.cpp).
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <optional>
#include <sstream>

#include "Commands.hpp"
#include "TextFile.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/core/SystemClock.hpp"
#include "knowteam/dialogue/DialogueAgent.hpp"
#include "knowteam/dialogue/IdentityFile.hpp"
#include "knowteam/net/TeamKeyStore.hpp"

namespace knowteam::cli {

namespace {

namespace fs = std::filesystem;
using namespace dialogue;

// --- identity -------------------------------------------------------------------------------

struct IdentityOptions {
  std::string name;
  std::string dir;
  std::string file;
};

void makeIdentity(const IdentityOptions& o) {
  const fs::path dir = o.dir.empty() ? defaultIdentityDirectory() : fs::path(o.dir);
  const fs::path file = dir / (o.name + ".id");
  if (fs::exists(file)) {
    throw StateError("an identity already exists; remove it first to make a new one",
                     Location(file.string()));
  }
  if (o.name.empty() || o.name.find_first_of("/ \t\n") != std::string::npos) {
    throw InputError("identity name '" + o.name + "' must be one word without '/'");
  }
  const Identity identity = Identity::generate(o.name);
  saveIdentity(file, identity);
  savePublicPart(dir / (o.name + ".pub"), identity);
  std::cout << "identity " << identity.name << "\nid " << identity.id << "\npublic key "
            << identity.keys.publicKey << "\nstored in " << file.string() << " (secret) and "
            << (dir / (o.name + ".pub")).string() << " (to give to peers)\n";
}

void showIdentity(const IdentityOptions& o) {
  const Peer peer = loadPeer(o.file, PeerRole::Teammate);
  std::cout << "identity " << peer.name << "\nid " << peer.id << "\npublic key " << peer.publicKey
            << "\n";
}

// --- teach ----------------------------------------------------------------------------------

struct TeachOptions {
  std::string identity;
  std::string to;
  std::string agentId, agentKey;
  std::string inbox, outbox;
  std::string team;
  double timeoutSeconds = 10;
  std::vector<std::string> action;
};

std::optional<std::pair<Performative, Content>> parseAction(const std::vector<std::string>& words) {
  if (words.empty()) {
    return std::nullopt;
  }
  const std::string& verb = words[0];
  const auto rest = [&](std::size_t from) {
    std::string out;
    for (std::size_t i = from; i < words.size(); ++i) {
      out += (out.empty() ? "" : " ") + words[i];
    }
    return out;
  };
  if (verb == "inform")
    return std::make_pair(Performative::Inform, Content{Program{rest(1), false}});
  if (verb == "exception")
    return std::make_pair(Performative::Inform, Content{Program{rest(1), true}});
  if (verb == "query")
    return std::make_pair(Performative::Query, Content{FilterRequest{rest(1)}});
  if (verb == "extend") {
    const std::string all = rest(1);
    const auto bar = all.find(" | ");
    return std::make_pair(
        Performative::Query,
        Content{ExtensionRequest{all.substr(0, bar),
                                 bar == std::string::npos ? "" : all.substr(bar + 3)}});
  }
  if (verb == "console") {
    return std::make_pair(Performative::Command, Content{ConsoleRequest{ConsoleOp::Run, rest(1)}});
  }
  if (verb == "undo") {
    return std::make_pair(Performative::Command, Content{ConsoleRequest{ConsoleOp::Undo, ""}});
  }
  if (verb == "command" && words.size() >= 2) {
    Task task{words[1], {}};
    for (std::size_t i = 2; i < words.size(); ++i) {
      const auto eq = words[i].find('=');
      if (eq == std::string::npos) {
        throw InputError("command parameter '" + words[i] + "' must be key=value");
      }
      task.parameters.emplace_back(words[i].substr(0, eq), words[i].substr(eq + 1));
    }
    return std::make_pair(Performative::Command, Content{std::move(task)});
  }
  throw InputError("unknown action '" + verb +
                   "': inform TEXT | exception TEXT | query TEMPLATES | extend RULES [| TEMPLATES]"
                   " | command NAME [key=value...] | console KB-COMMAND | undo");
}

std::vector<std::string> splitWords(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string w; in >> w;) {
    words.push_back(w);
  }
  return words;
}

// Prints a reply; true if it was an acceptance or an answer.
bool printReply(const SpeechAct& reply) {
  if (const auto* status = std::get_if<Status>(&reply.content)) {
    std::cout << (status->accepted ? "accepted: " : "refused: ") << status->reason << std::endl;
    return status->accepted;
  }
  if (const auto* answer = std::get_if<Answer>(&reply.content)) {
    std::cout << "answer: " << answer->models << (answer->models == 1 ? " model" : " models")
              << "\n";
    std::cout << "in all models:";
    for (const auto& l : answer->inAll) {
      std::cout << " " << l;
    }
    std::cout << "\nin some model:";
    for (const auto& l : answer->inSome) {
      std::cout << " " << l;
    }
    std::cout << std::endl;
    return true;
  }
  if (const auto* console = std::get_if<ConsoleReply>(&reply.content)) {
    if (!console->ok) {
      std::cout << "console: " << console->error << std::endl;
      return false;
    }
    std::cout << "console: ok\n" << console->output;
    if (!console->output.empty() && console->output.back() != '\n') {
      std::cout << "\n";
    }
    std::cout << std::flush;
    return true;
  }
  std::cout << "unexpected reply" << std::endl;
  return false;
}

int runTeach(const TeachOptions& o) {
  const Identity self = loadIdentity(o.identity);
  Peer agentPeer;
  if (!o.to.empty()) {
    agentPeer = loadPeer(o.to, PeerRole::Teammate);
  } else {
    const auto id = AgentId::parse(o.agentId);
    if (!id || !id->valid()) {
      throw InputError("--agent-id '" + o.agentId + "' is no agent id");
    }
    net::checkZ85Key(o.agentKey, "--agent-key");
    agentPeer = Peer{*id, "agent " + o.agentId, o.agentKey, PeerRole::Teammate};
  }
  Directory peers;
  peers.add(agentPeer);
  SystemClock clock;
  net::Context context;
  DialogueAgentOptions options;
  if (!o.team.empty()) {
    options.teamKey = net::TeamKeyStore(net::TeamKeyStore::defaultDirectory()).load(o.team).keys;
  }
  DialogueAgent me(context, self, peers, clock, nullptr, options);
  me.connectToInbox(o.inbox);
  me.connect(o.outbox);
  me.start();
  const auto timeout = fromSeconds(o.timeoutSeconds);

  bool allOk = true;
  const auto perform = [&](const std::vector<std::string>& words) {
    const auto action = parseAction(words);
    if (!action) {
      return;
    }
    try {
      allOk = printReply(me.requestReliably(agentPeer.id, action->first, action->second, timeout,
                                            std::chrono::milliseconds(200))) &&
              allOk;
    } catch (const DialogueTimeout&) {
      std::cout << "no reply from " << agentPeer.name << " within " << o.timeoutSeconds << " s"
                << std::endl;
      allOk = false;
    }
  };
  if (!o.action.empty()) {
    perform(o.action);
  } else {
    // Interactive, or a script on standard input: one action a line.
    std::string line;
    while (std::getline(std::cin, line)) {
      try {
        perform(splitWords(line));
      } catch (const InputError& e) {
        std::cout << "error: " << e.what() << std::endl;
        allOk = false;
      }
    }
  }
  me.stop();
  return allOk ? 0 : 1;
}

}  // namespace

void addDialogueCommands(CLI::App& app) {
  auto identityOptions = std::make_shared<IdentityOptions>();
  auto* identity =
      app.add_subcommand("identity", "Identities (CURVE key pairs) of agents and humans");
  identity->require_subcommand(1);
  auto* make = identity->add_subcommand("make", "Make an identity: NAME.id (secret) and NAME.pub");
  make->add_option("name", identityOptions->name, "Name of the agent or human")->required();
  make->add_option("--dir", identityOptions->dir,
                   "Directory (default: ~/.config/knowteam/identities)");
  make->callback([identityOptions] { makeIdentity(*identityOptions); });
  auto* show =
      identity->add_subcommand("show", "Show the name, id and public key of an identity file");
  show->add_option("file", identityOptions->file, "NAME.id or NAME.pub")->required();
  show->callback([identityOptions] { showIdentity(*identityOptions); });

  auto teach = std::make_shared<TeachOptions>();
  auto* t = app.add_subcommand(
      "teach",
      "Send Inform, Query or Command to an agent and print the replies (exit 1 if any "
      "was refused or unanswered)");
  t->add_option("--identity", teach->identity, "Your identity file (NAME.id)")->required();
  auto* to = t->add_option("--to", teach->to, "The agent's public identity file (NAME.pub)");
  auto* agentId = t->add_option("--agent-id", teach->agentId, "The agent's id (instead of --to)");
  auto* agentKey = t->add_option("--agent-key", teach->agentKey,
                                 "The agent's public key, Z85 (with --agent-id)");
  agentId->needs(agentKey);
  agentKey->needs(agentId);
  to->excludes(agentId);
  t->add_option("--inbox", teach->inbox, "The agent's inbox address")->required();
  t->add_option("--outbox", teach->outbox, "The agent's outbox address")->required();
  t->add_option("--team", teach->team, "Team key to encrypt the transport with");
  t->add_option("--timeout", teach->timeoutSeconds, "Seconds to wait for each reply")
      ->capture_default_str();
  t->add_option(
      "action", teach->action,
      "inform TEXT | exception TEXT | query TEMPLATES | extend RULES [| TEMPLATES] | "
      "command NAME [key=value...] | console KB-COMMAND (a command of `knowteam kb` on the "
      "agent's knowledge base, teachers only) | undo (the console's last change); none: "
      "one action a line from standard input");
  t->callback([teach] {
    if (teach->to.empty() && teach->agentId.empty()) {
      throw InputError("say which agent: --to NAME.pub, or --agent-id ID --agent-key KEY");
    }
    const int code = runTeach(*teach);
    if (code != 0) {
      throw CLI::RuntimeError(code);
    }
  });
}

}  // namespace knowteam::cli
