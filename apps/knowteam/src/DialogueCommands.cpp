// knowteam identity | agent | teach: identities, an agent that can be taught, and the teaching CLI.
#include <nlohmann/json.hpp>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <optional>
#include <sstream>

#include "AgentConsole.hpp"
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
using nlohmann::json;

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

// --- agent ----------------------------------------------------------------------------------

struct AgentConfig {
  fs::path file;
  Identity identity;
  std::string inbox, outbox;
  fs::path journal;
  fs::path taskLog;  // the tasks Commands queued and not yet handed on
  std::vector<fs::path> programs;
  Directory peers;
  AccessPolicy policy;
  std::optional<net::CurveKeyPair> teamKey;
  AdmissionOptions admission;      // act log, freshness window, per-peer rate
  DialogueManagerOptions manager;  // what one Inform or Query may cost
};

// `requestBudget`: what one Inform or Query may cost the knowledge base (docs/USER_GUIDE.md).
DialogueManagerOptions loadRequestBudget(const json& j, const fs::path& file) {
  DialogueManagerOptions o;
  if (!j.contains("requestBudget")) {
    return o;
  }
  const auto& b = j["requestBudget"];
  if (!b.is_object()) {
    throw InputError("'requestBudget' must be an object", Location(file.string()));
  }
  const auto positive = [&](const char* key) -> std::optional<std::uint64_t> {
    if (!b.contains(key)) {
      return std::nullopt;
    }
    if (!b[key].is_number_unsigned() || b[key].get<std::uint64_t>() == 0) {
      throw InputError(std::string("'requestBudget.") + key + "' must be a whole number above 0",
                       Location(file.string()));
    }
    return b[key].get<std::uint64_t>();
  };
  for (kb::Budget* budget : {&o.inform, &o.query}) {
    if (const auto rules = positive("groundRules")) {
      budget->groundRules = *rules;
    }
    if (const auto ms = positive("groundMilliseconds")) {
      budget->groundTime = std::chrono::milliseconds(*ms);
    }
    if (const auto ms = positive("solveMilliseconds")) {
      budget->solveTime = std::chrono::milliseconds(*ms);
    }
  }
  return o;
}

// The replay protection and rate keys of an agent configuration (docs/USER_GUIDE.md).
AdmissionOptions loadAdmission(const json& j, const fs::path& file, const fs::path& journal,
                               const std::function<fs::path(const std::string&)>& path) {
  const auto number = [&](const char* key, double fallback, double least) {
    if (!j.contains(key)) {
      return fallback;
    }
    if (!j[key].is_number() || j[key].get<double>() < least) {
      throw InputError(
          std::string("'") + key + "' must be a number of at least " + fmt::format("{:g}", least),
          Location(file.string()));
    }
    return j[key].get<double>();
  };
  AdmissionOptions a;
  if (j.contains("actLog") && !j["actLog"].is_string()) {
    throw InputError("'actLog' must be a string", Location(file.string()));
  }
  a.actLog = j.contains("actLog") ? path(j["actLog"].get<std::string>())
                                  : fs::path(journal.string() + ".acts");
  a.window = fromSeconds(number("freshnessWindowSeconds", toSeconds(a.window), 1));
  a.skew = fromSeconds(number("clockSkewSeconds", toSeconds(a.skew), 0));
  a.rate.perSecond = number("requestsPerSecond", a.rate.perSecond, 0);
  a.rate.burst = number("requestBurst", a.rate.burst, 1);
  return a;
}

AgentConfig loadAgentConfig(const fs::path& file) {
  std::ifstream in(file);
  if (!in) {
    throw InputError("cannot open the agent configuration", Location(file.string()));
  }
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    throw InputError(e.what(), Location(file.string()));
  }
  const fs::path base = file.parent_path();
  const auto path = [&](const std::string& p) {
    return fs::path(p).is_absolute() ? fs::path(p) : base / p;
  };
  const auto text = [&](const char* key) -> std::string {
    if (!j.contains(key) || !j[key].is_string()) {
      throw InputError(std::string("'") + key + "' must be a string", Location(file.string()));
    }
    return j[key].get<std::string>();
  };
  AgentConfig c;
  c.file = file;
  c.identity = loadIdentity(path(text("identity")));
  c.inbox = text("inbox");
  c.outbox = text("outbox");
  c.journal = path(text("journal"));
  for (const auto& p : j.value("programs", json::array())) {
    c.programs.push_back(path(p.get<std::string>()));
  }
  for (const auto& p : j.value("peers", json::array())) {
    const std::string role = p.value("role", "teammate");
    if (role != "human" && role != "teammate") {
      throw InputError("peer role '" + role + "' must be 'human' or 'teammate'",
                       Location(file.string(), 0, 0, p.value("identity", "?")));
    }
    c.peers.add(loadPeer(path(p.at("identity").get<std::string>()),
                         role == "human" ? PeerRole::Human : PeerRole::Teammate));
  }
  for (const auto& t : j.value("teachers", json::array())) {
    const std::string name = t.get<std::string>();
    const Peer* peer = nullptr;
    for (const auto& p : c.peers.peers()) {
      peer = p.name == name ? &p : peer;
    }
    if (peer == nullptr) {
      throw InputError("teacher '" + name + "' is none of the peers", Location(file.string()));
    }
    c.policy.teachers.insert(peer->id);
  }
  for (const auto& s : j.value("sharedPredicates", json::array())) {
    c.policy.sharedPredicates.insert(s.get<std::string>());
  }
  if (j.contains("team")) {
    c.teamKey = net::TeamKeyStore(net::TeamKeyStore::defaultDirectory())
                    .load(j["team"].get<std::string>())
                    .keys;
  }
  c.admission = loadAdmission(j, file, c.journal, path);
  if (j.contains("taskLog") && !j["taskLog"].is_string()) {
    throw InputError("'taskLog' must be a string", Location(file.string()));
  }
  c.taskLog = j.contains("taskLog") ? path(j["taskLog"].get<std::string>())
                                    : fs::path(c.journal.string() + ".tasks");
  c.manager = loadRequestBudget(j, file);
  return c;
}

// The configured programs go in once, with the first start (a journal that holds nothing, a
// header-only one too, is a first start), as one record: a crash cannot leave half of them. Each
// is checked on its own first, so that an error names its file and line. Grounded until it was:
// a crash between the two records is made good at the next start.
void addPrograms(kb::KnowledgeBase& kb, const std::vector<fs::path>& programs) {
  if (kb.statistics().sections == 0 && !programs.empty()) {
    kb::KnowledgeBase scratch;
    std::string all, origins;
    for (const auto& program : programs) {
      const std::string text = readTextFile(program.string());
      scratch.add("base", {}, text, program.string());
      all += text + "\n";
      origins += (origins.empty() ? "" : ", ") + program.string();
    }
    kb.add("base", {}, all, origins);
  }
  if (!kb.grounded("base")) {
    kb.ground("base");
  }
}

void runAgent(const std::string& configFile) {
  // Block the stop signals before any thread starts, so that only sigtimedwait below sees them.
  sigset_t stopSignals;
  sigemptyset(&stopSignals);
  sigaddset(&stopSignals, SIGINT);
  sigaddset(&stopSignals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stopSignals, nullptr);

  const AgentConfig config = loadAgentConfig(configFile);
  auto sink = std::make_shared<StreamSink>();
  const Logger log(config.identity.name, sink);
  kb::KnowledgeBaseOptions kbOptions;
  kbOptions.journal = config.journal;
  kbOptions.log = log.child("kb");
  kb::KnowledgeBase kb(kbOptions);
  if (const auto damage = kb.journalDamage()) {
    std::cout << "journal damaged: " << *damage << std::endl;
  }
  addPrograms(kb, config.programs);
  SystemClock clock;
  TaskQueue tasks(config.taskLog);
  if (tasks.damage()) {
    std::cout << "task log damaged: " << *tasks.damage() << std::endl;
  }
  DialogueManager manager(config.identity.id, kb, config.policy, tasks, clock, config.manager,
                          log.child("dialogue"));
  net::Context context(log.child("net"));
  DialogueAgentOptions options;
  options.teamKey = config.teamKey;
  options.admission = config.admission;
  // The knowledge-base console for the teachers (knowteam studio --kb-connect, knowteam teach
  // console ...), on the same sockets as the speech acts.
  AgentConsole console(kb, config.identity.name, config.policy.teachers);
  DialogueAgent agent(context, config.identity, config.peers, clock, &manager, options,
                      log.child("dialogue"));
  agent.serveConsole([&console](const SpeechAct& request, const Peer& from) {
    return console.handle(request, from);
  });
  const std::string inbox = agent.bindInbox(config.inbox);
  const std::string outbox = agent.bind(config.outbox);
  agent.start();
  std::cout << "agent " << config.identity.name << " (id " << config.identity.id
            << ") listening: inbox " << inbox << ", outbox " << outbox << "; "
            << manager.taught().size() << " taught informs in force" << std::endl;

  const timespec tick{0, 100'000'000};
  for (;;) {
    // Taken only once handed on: a crash in between hands it on again, with the same number.
    while (auto task = tasks.next()) {
      std::cout << "task " << task->number << " from " << config.peers.find(task->from)->name
                << ": " << task->task.name;
      for (const auto& [k, v] : task->task.parameters) {
        std::cout << " " << k << "=" << v;
      }
      std::cout << std::endl;
      tasks.taken(task->number);
    }
    if (sigtimedwait(&stopSignals, nullptr, &tick) > 0) {
      break;
    }
  }
  agent.stop();
  std::cout << "agent " << config.identity.name << " stopped" << std::endl;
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

  auto config = std::make_shared<std::string>();
  auto* agent = app.add_subcommand(
      "agent", "Run an agent with a knowledge base that answers speech acts, until SIGINT/SIGTERM");
  agent->add_option("--config", *config, "Agent configuration (JSON, see the user guide)")
      ->required();
  agent->callback([config] { runAgent(*config); });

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
