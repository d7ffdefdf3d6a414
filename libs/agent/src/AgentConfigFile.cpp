// The agent configuration file (docs/formats/agent-config.md): YAML or JSON, read through
// ConfigNode so that every error names the file, the line and the key.
#include <algorithm>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "knowteam/agent/AgentConfig.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/core/Logger.hpp"
#include "knowteam/dialogue/IdentityFile.hpp"
#include "knowteam/net/Address.hpp"
#include "knowteam/net/TeamKeyStore.hpp"

namespace knowteam::agent {

namespace {

namespace fs = std::filesystem;

constexpr double kNoLimit = std::numeric_limits<double>::max();

// The keys of each part of the file. A key not listed is an error naming the nearest one.
const std::vector<std::string> kTopKeys = {
    // the agent
    "identity", "name", "clock", "team", "log", "plugins",
    // the knowledge base
    "journal", "programs", "knowledge",
    // the engine, its team channel and world model
    "plans", "network", "worldModel",
    // speech acts (flat, as the first JSON format had them)
    "inbox", "outbox", "connect", "connectInbox", "peers", "teachers", "sharedPredicates", "actLog",
    "freshnessWindowSeconds", "clockSkewSeconds", "requestsPerSecond", "requestBurst", "taskLog",
    "requestBudget",
    // commonsense
    "commonsense"};

// The speech-act keys that mean something only with an inbox and an outbox.
const std::vector<std::string> kDialogueKeys = {"connect",
                                                "connectInbox",
                                                "peers",
                                                "teachers",
                                                "sharedPredicates",
                                                "actLog",
                                                "freshnessWindowSeconds",
                                                "clockSkewSeconds",
                                                "requestsPerSecond",
                                                "requestBurst",
                                                "taskLog",
                                                "requestBudget"};

std::string joined(const std::vector<std::string>& words, std::string_view separator = ", ") {
  std::string out;
  for (const auto& w : words) {
    out += (out.empty() ? "" : std::string(separator)) + w;
  }
  return out;
}

// One word of `choices`, else an error listing them (and the nearest, when it is close).
std::size_t choice(const ConfigNode& node, const std::vector<std::string>& choices) {
  const std::string value = node.asString();
  const auto it = std::find(choices.begin(), choices.end(), value);
  if (it != choices.end()) {
    return static_cast<std::size_t>(it - choices.begin());
  }
  std::string message = "must be one of " + joined(choices) + ", not '" + value + "'";
  if (const auto nearest = nearestWord(value, choices)) {
    message += " (did you mean '" + *nearest + "'?)";
  }
  throw node.error(message);
}

// A path to a file or folder that must exist now (programs, plan folders, plugins, stores).
fs::path existingPath(const ConfigNode& node) {
  const fs::path p = node.asPath();
  std::error_code ec;
  if (!fs::exists(p, ec)) {
    throw node.error("no such file or folder: " + p.string());
  }
  return p;
}

std::vector<fs::path> existingPaths(const ConfigNode& node) {
  std::vector<fs::path> out;
  if (node.isScalar()) {
    out.push_back(existingPath(node));
    return out;
  }
  if (!node.isList()) {
    throw node.error("must be a path or a list of paths");
  }
  for (const auto& item : node.items()) {
    out.push_back(existingPath(item));
  }
  return out;
}

// A ZeroMQ address that libs/net accepts; `multicast`: it must (groups) or must not be one.
std::string address(const ConfigNode& node, bool multicast) {
  const std::string text = node.asString();
  std::optional<net::Address> parsed;
  try {
    parsed = net::Address::parse(text);
  } catch (const InputError& e) {
    std::string why = e.message();
    constexpr std::string_view kPrefix = "bad address: ";
    if (why.rfind(kPrefix, 0) == 0) {
      why = why.substr(kPrefix.size());
    }
    throw node.error("bad address '" + text + "': " + why);
  }
  if (multicast && !parsed->isMulticast()) {
    throw node.error("'" + text + "' must be a multicast address (epgm://, pgm:// or norm://)");
  }
  if (!multicast && parsed->isMulticast()) {
    throw node.error("'" + text +
                     "' is a multicast address: it belongs under network.groups (here: tcp://, "
                     "ipc:// or inproc://)");
  }
  return text;
}

std::vector<std::string> addresses(const ConfigNode& node, bool multicast) {
  std::vector<std::string> out;
  if (node.isScalar()) {
    out.push_back(address(node, multicast));
    return out;
  }
  if (!node.isList()) {
    throw node.error("must be an address or a list of addresses");
  }
  for (const auto& item : node.items()) {
    out.push_back(address(item, multicast));
  }
  return out;
}

std::string nonEmptyString(const ConfigNode& node) {
  std::string s = node.asString();
  if (s.empty()) {
    throw node.error("must not be empty");
  }
  return s;
}

std::map<std::string, std::string> stringMap(const ConfigNode& node) {
  if (!node.isMap()) {
    throw node.error("must be a map");
  }
  return node.asStringMap();
}

// "at/2", "-at/2": the form AccessPolicy matches predicates in.
bool isPredicateSignature(std::string_view s) {
  if (!s.empty() && s[0] == '-') {
    s.remove_prefix(1);
  }
  const auto slash = s.rfind('/');
  if (slash == std::string_view::npos || slash == 0 || slash + 1 == s.size()) {
    return false;
  }
  const std::string_view name = s.substr(0, slash);
  const std::string_view arity = s.substr(slash + 1);
  std::size_t i = 0;
  while (i < name.size() && name[i] == '_') {
    ++i;
  }
  if (i == name.size() || name[i] < 'a' || name[i] > 'z') {
    return false;
  }
  for (; i < name.size(); ++i) {
    const char c = name[i];
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
          c == '\'')) {
      return false;
    }
  }
  return std::all_of(arity.begin(), arity.end(), [](char c) { return c >= '0' && c <= '9'; }) &&
         arity.size() <= 4;
}

// --- sections ---------------------------------------------------------------------------------

KnowledgeConfig readKnowledge(const ConfigNode& root) {
  KnowledgeConfig k;
  if (const auto journal = root.find("journal")) {
    k.journal = journal->asPath();
  }
  if (const auto programs = root.find("programs")) {
    k.programs = existingPaths(*programs);
  }
  if (const auto section = root.find("knowledge")) {
    section->allowOnly({"clingoArguments", "solvePeriodSeconds"});
    if (const auto args = section->find("clingoArguments")) {
      if (!args->isList()) {
        throw args->error("must be a list of strings, e.g. [\"--opt-mode=optN\"]");
      }
      for (const auto& item : args->items()) {
        k.clingoArguments.push_back(item.asString());
      }
    }
    if (const auto period = section->find("solvePeriodSeconds")) {
      k.solvePeriod = period->asSeconds(0);
    }
  }
  return k;
}

PlansConfig readPlans(const ConfigNode& plans) {
  plans.allowOnly({"folders", "master", "frequency", "threading", "poolThreads", "role",
                   "capabilities", "placeholders", "bindings", "defaultBehaviour",
                   "defaultCondition"});
  PlansConfig p;
  if (const auto folders = plans.find("folders")) {
    p.folders = existingPaths(*folders);
    if (p.folders.empty()) {
      throw folders->error("must name at least one plan folder or file");
    }
  } else {
    p.folders = {plans.base()};  // the configuration's own folder
  }
  p.master = nonEmptyString(plans["master"]);
  if (const auto f = plans.find("frequency")) {
    const double hz = f->asNumber();
    if (hz <= 0 || hz > 1000) {
      throw f->error("must be above 0 and at most 1000 (iterations per second), not " +
                     f->asString());
    }
    p.frequency = hz;
  }
  if (const auto t = plans.find("threading")) {
    static const std::vector<std::string> kThreading = {"inline", "threads", "pool"};
    static const engine::BehaviourThreading kValues[] = {engine::BehaviourThreading::Inline,
                                                         engine::BehaviourThreading::Threads,
                                                         engine::BehaviourThreading::Pool};
    p.threading = kValues[choice(*t, kThreading)];
  }
  if (const auto n = plans.find("poolThreads")) {
    p.poolThreads = static_cast<std::size_t>(n->asInteger(1, 1024));
  }
  if (const auto r = plans.find("role")) {
    p.role = nonEmptyString(*r);
  }
  if (const auto c = plans.find("capabilities")) {
    p.capabilities = stringMap(*c);
  }
  if (const auto c = plans.find("placeholders")) {
    p.placeholders = stringMap(*c);
  }
  if (const auto c = plans.find("bindings")) {
    p.bindings = stringMap(*c);
  }
  if (const auto b = plans.find("defaultBehaviour")) {
    p.defaultBehaviour = nonEmptyString(*b);
  }
  if (const auto c = plans.find("defaultCondition")) {
    p.defaultCondition = nonEmptyString(*c);
  }
  return p;
}

NetworkConfig readNetwork(const ConfigNode& network) {
  network.allowOnly(
      {"bind", "peers", "groups", "agentTimeoutSeconds", "announcePeriodSeconds", "topics"});
  NetworkConfig n;
  if (const auto topics = network.find("topics")) {
    for (const auto& item : topics->items()) {
      const std::string topic = item.asString();
      const bool valid = !topic.empty() && topic.size() <= 64 &&
                         topic.find_first_not_of(
                             "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTU"
                             "VWXYZ0123456789_-.") == std::string::npos;
      if (!valid) {
        throw item.error("topic '" + topic + "' must be 1 to 64 of A-Z a-z 0-9 _ - .");
      }
      n.topics.push_back(topic);
    }
  }
  if (const auto bind = network.find("bind")) {
    n.bind = addresses(*bind, false);
  }
  if (const auto peers = network.find("peers")) {
    n.peers = addresses(*peers, false);
  }
  if (const auto groups = network.find("groups")) {
    n.groups = addresses(*groups, true);
  }
  if (n.bind.empty() && n.groups.empty()) {
    throw network.error(
        "needs 'bind' (where this agent publishes) or 'groups' (multicast), or both");
  }
  const auto timeout = network.find("agentTimeoutSeconds");
  if (timeout) {
    n.agentTimeout = timeout->asSeconds(0.001);
  }
  const auto announce = network.find("announcePeriodSeconds");
  if (announce) {
    n.announcePeriod = announce->asSeconds(0.001);
  }
  if (n.announcePeriod >= n.agentTimeout) {
    const ConfigNode& at = announce ? *announce : *timeout;
    throw at.error("announcePeriodSeconds (" + std::to_string(toSeconds(n.announcePeriod)) +
                   ") must be shorter than agentTimeoutSeconds (" +
                   std::to_string(toSeconds(n.agentTimeout)) +
                   "), or teammates drop this agent between its announcements");
  }
  return n;
}

dialogue::DialogueManagerOptions readRequestBudget(const ConfigNode& budget) {
  budget.allowOnly({"groundRules", "groundMilliseconds", "solveMilliseconds"});
  dialogue::DialogueManagerOptions o;
  for (kb::Budget* b : {&o.inform, &o.query}) {
    if (const auto rules = budget.find("groundRules")) {
      b->groundRules = rules->asCount(1);
    }
    if (const auto ms = budget.find("groundMilliseconds")) {
      b->groundTime = std::chrono::milliseconds(ms->asInteger(1, 86'400'000));
    }
    if (const auto ms = budget.find("solveMilliseconds")) {
      b->solveTime = std::chrono::milliseconds(ms->asInteger(1, 86'400'000));
    }
  }
  return o;
}

DialogueConfig readDialogue(const ConfigNode& root, const fs::path& journal) {
  DialogueConfig d;
  d.inbox = address(root["inbox"], false);
  d.outbox = address(root["outbox"], false);
  if (d.inbox == d.outbox) {
    throw root["outbox"].error("must differ from the inbox");
  }
  if (const auto c = root.find("connect")) {
    d.connect = addresses(*c, false);
  }
  if (const auto c = root.find("connectInbox")) {
    d.connectInbox = addresses(*c, false);
  }
  if (const auto peers = root.find("peers")) {
    for (const auto& item : peers->items()) {
      item.allowOnly({"identity", "role"});
      const auto role = item.find("role");
      const bool human = role && choice(*role, {"human", "teammate"}) == 0;
      const ConfigNode identity = item["identity"];
      const fs::path file = identity.asPath();
      dialogue::Peer peer;
      try {
        peer = dialogue::loadPeer(file,
                                  human ? dialogue::PeerRole::Human : dialogue::PeerRole::Teammate);
      } catch (const Error& e) {
        throw identity.error(std::string("cannot read the peer's identity: ") + e.what());
      }
      try {
        d.peers.add(peer);
      } catch (const Error& e) {
        throw identity.error(e.message());
      }
    }
  }
  if (const auto teachers = root.find("teachers")) {
    for (const auto& item : teachers->items()) {
      const std::string name = item.asString();
      const dialogue::Peer* peer = nullptr;
      std::vector<std::string> names;
      for (const auto& p : d.peers.peers()) {
        names.push_back(p.name);
        if (p.name == name) {
          peer = &p;
        }
      }
      if (peer == nullptr) {
        throw item.error(
            "teacher '" + name + "' is none of the peers" +
            (names.empty() ? std::string(" (there are no peers)") : " (" + joined(names) + ")"));
      }
      d.policy.teachers.insert(peer->id);
    }
  }
  if (const auto shared = root.find("sharedPredicates")) {
    for (const auto& item : shared->items()) {
      const std::string s = item.asString();
      if (!isPredicateSignature(s)) {
        throw item.error("'" + s + "' must be a predicate as name/arity, e.g. 'at/2' or '-at/2'");
      }
      d.policy.sharedPredicates.insert(s);
    }
  }
  // Replay protection and rates (docs/USER_GUIDE.md): without a journal, in memory.
  auto& a = d.admission;
  if (const auto actLog = root.find("actLog")) {
    a.actLog = actLog->asPath();
  } else if (!journal.empty()) {
    a.actLog = fs::path(journal.string() + ".acts");
  }
  if (const auto w = root.find("freshnessWindowSeconds")) {
    a.window = w->asSeconds(1);
  }
  if (const auto s = root.find("clockSkewSeconds")) {
    a.skew = s->asSeconds(0);
  }
  if (const auto r = root.find("requestsPerSecond")) {
    a.rate.perSecond = r->asNumber(0, kNoLimit);
  }
  if (const auto b = root.find("requestBurst")) {
    a.rate.burst = b->asNumber(1, kNoLimit);
  }
  if (const auto taskLog = root.find("taskLog")) {
    d.taskLog = taskLog->asPath();
  } else if (!journal.empty()) {
    d.taskLog = fs::path(journal.string() + ".tasks");
  }
  if (const auto budget = root.find("requestBudget")) {
    d.budgets = readRequestBudget(*budget);
  }
  return d;
}

}  // namespace

AgentConfig agentConfigFromNode(const ConfigNode& root) {
  root.allowOnly(kTopKeys);
  AgentConfig c;

  const ConfigNode identity = root["identity"];
  const fs::path identityFile = identity.asPath();
  try {
    c.identity = dialogue::loadIdentity(identityFile);
  } catch (const Error& e) {
    throw identity.error(std::string("cannot read the agent's identity: ") + e.what());
  }
  c.name = c.identity.name;
  if (const auto name = root.find("name")) {
    c.name = nonEmptyString(*name);
    if (c.name.find_first_of("/ \t\n") != std::string::npos) {
      throw name->error("'" + c.name + "' must be one word without '/'");
    }
  }
  if (const auto clock = root.find("clock")) {
    c.simulatedClock = choice(*clock, {"system", "simulated"}) == 1;
  }
  if (const auto team = root.find("team")) {
    const std::string name = team->asString();
    try {
      net::checkTeamName(name);
      c.teamKey = net::TeamKeyStore(net::TeamKeyStore::defaultDirectory()).load(name).keys;
    } catch (const Error& e) {
      throw team->error(std::string("cannot load the team key: ") + e.what());
    }
  }
  if (const auto log = root.find("log")) {
    log->allowOnly({"level"});
    if (const auto level = log->find("level")) {
      const std::vector<std::string> levels = {"trace", "debug", "info", "warn", "error", "off"};
      c.logLevel = levels[choice(*level, levels)];
    }
  }
  if (const auto plugins = root.find("plugins")) {
    c.plugins = existingPaths(*plugins);
  }

  c.knowledge = readKnowledge(root);

  if (const auto plans = root.find("plans")) {
    c.plans = readPlans(*plans);
  } else if (root.has("plans")) {
    throw root["plans"].error("must be a map with at least 'master'");
  }
  if (const auto network = root.find("network")) {
    c.network = readNetwork(*network);
  } else if (root.has("network")) {
    throw root["network"].error("must be a map with 'bind' or 'groups'");
  }
  if (const auto worldModel = root.find("worldModel")) {
    c.worldModel = *worldModel;
  }
  if (const auto commonsense = root.find("commonsense")) {
    commonsense->allowOnly({"store"});
    c.commonsense = CommonsenseConfig{};
    const ConfigNode store = (*commonsense)["store"];
    const fs::path p = store.asPath();
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) {
      throw store.error("no such store: " + p.string() + " (make one with `knowteam cn import`)");
    }
    c.commonsense->store = p;
  } else if (root.has("commonsense")) {
    throw root["commonsense"].error("must be a map with 'store'");
  }

  // Speech acts: inbox and outbox together, and the other keys only with them.
  const bool inbox = root.has("inbox");
  const bool outbox = root.has("outbox");
  if (inbox != outbox) {
    throw root[inbox ? "inbox" : "outbox"].error(
        std::string("an agent that takes speech acts needs both 'inbox' and 'outbox': '") +
        (inbox ? "outbox" : "inbox") + "' is missing");
  }
  if (inbox) {
    c.dialogue = readDialogue(root, c.knowledge.journal);
  } else {
    for (const auto& [key, value] : root.entries()) {
      if (std::find(kDialogueKeys.begin(), kDialogueKeys.end(), key) != kDialogueKeys.end()) {
        throw value.error("'" + key +
                          "' is for speech acts: give 'inbox' and 'outbox' too, or leave it out");
      }
    }
  }
  return c;
}

AgentConfig loadAgentConfig(const std::filesystem::path& file) {
  AgentConfig c = agentConfigFromNode(ConfigNode::loadFile(file));
  std::error_code ec;
  c.file = fs::absolute(file, ec).lexically_normal();
  if (ec) {
    c.file = file;
  }
  return c;
}

AgentConfig parseAgentConfig(std::string_view text, const std::string& origin,
                             const std::filesystem::path& base) {
  return agentConfigFromNode(ConfigNode::parse(text, origin, base));
}

}  // namespace knowteam::agent
