#include "LaunchFile.hpp"

#include <algorithm>
#include <system_error>

#include "knowteam/core/ConfigNode.hpp"

namespace knowteam::launch {

namespace {

constexpr std::size_t kMaxName = 64;

// Names already taken in the file, with the line of the first use.
using Names = std::map<std::string, std::size_t>;

bool isNameCharacter(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-' || c == '.';
}

void claimName(const ConfigNode& node, const std::string& name, Names& names) {
  if (name.empty() || name.size() > kMaxName ||
      !std::all_of(name.begin(), name.end(), isNameCharacter)) {
    throw node.error("name '" + name + "' must be 1 to 64 of A-Z a-z 0-9 _ - .");
  }
  if (name == "launch") {
    throw node.error("name 'launch' is the launcher's own log prefix; choose another");
  }
  const auto [taken, added] = names.emplace(name, node.location().line);
  if (!added) {
    throw node.error("name '" + name + "' is already used (line " + std::to_string(taken->second) +
                     "); names must be unique");
  }
}

std::filesystem::path existingConfig(const ConfigNode& node) {
  const std::filesystem::path path = node.asPath();
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (!std::filesystem::exists(status)) {
    throw node.error("no such agent configuration: " + path.string());
  }
  if (!std::filesystem::is_regular_file(status)) {
    throw node.error("the agent configuration " + path.string() + " is not a regular file");
  }
  return path;
}

std::vector<std::string> commandOf(const ConfigNode& node) {
  if (!node.isList()) {
    throw node.error("must be a list: [program, arguments...]");
  }
  auto command = node.asStrings();
  if (command.empty() || command.front().empty()) {
    throw node.error("must start with the program to run");
  }
  return command;
}

std::map<std::string, std::string> environmentOf(const ConfigNode& node) {
  auto env = node.asStringMap();
  for (const auto& [name, value] : env) {
    const bool valid = !name.empty() && name.find('=') == std::string::npos &&
                       name.find('\0') == std::string::npos;
    if (!valid) {
      throw node.error("'" + name + "' cannot be the name of an environment variable");
    }
  }
  return env;
}

void readRespawn(const ConfigNode& node, ChildRules& rules) {
  rules.respawn = node.boolOr("respawn", false);
  if (const auto delay = node.find("respawnDelaySeconds")) {
    rules.respawnDelay = delay->asSeconds(0);
  }
  if (const auto max = node.find("maxRespawns")) {
    rules.maxRespawns = max->asCount(0);
  }
  for (const char* key : {"respawnDelaySeconds", "maxRespawns"}) {
    if (!rules.respawn && node.has(key)) {
      throw node[key].error(std::string(key) + " applies only with 'respawn: true'");
    }
  }
}

AgentEntry parseAgent(const ConfigNode& node, Names& names) {
  node.allowOnly({"name", "config", "command", "respawn", "respawnDelaySeconds", "maxRespawns",
                  "required", "args", "env"});
  AgentEntry agent;
  const ConfigNode name = node["name"];
  agent.rules.name = name.asString();
  claimName(name, agent.rules.name, names);
  if (node.has("config") == node.has("command")) {
    throw node.error(node.has("config")
                         ? "give either 'config' or 'command', not both"
                         : "needs 'config' (an agent configuration file) or 'command' (a "
                           "program and its arguments)");
  }
  if (node.has("config")) {
    agent.config = existingConfig(node["config"]);
  } else {
    agent.command = commandOf(node["command"]);
  }
  readRespawn(node, agent.rules);
  agent.rules.required = node.boolOr("required", false);
  if (const auto args = node.find("args")) {
    agent.args = args->asStrings();
  }
  if (const auto env = node.find("env")) {
    agent.env = environmentOf(*env);
  }
  return agent;
}

std::vector<std::string> studioArgsOf(const ConfigNode& studio, Names& names) {
  if (const auto agent = names.find("studio"); agent != names.end()) {
    throw studio.error("the studio logs as 'studio', the name of the agent at line " +
                       std::to_string(agent->second) + "; rename that agent");
  }
  if (studio.isNull()) {
    return {};  // `studio:` with nothing after it: no arguments
  }
  studio.allowOnly({"args"});
  const auto args = studio.find("args");
  return args ? args->asStrings() : std::vector<std::string>{};
}

}  // namespace

LaunchFile readLaunchFile(const std::filesystem::path& file) {
  return parseLaunchFile(ConfigNode::loadFile(file), file.stem().string());
}

LaunchFile parseLaunchFile(const ConfigNode& root, const std::string& defaultTeam) {
  root.allowOnly({"team", "agents", "studio"});
  LaunchFile file;
  file.team = root.stringOr("team", defaultTeam);
  if (file.team.empty()) {
    throw root["team"].error("must not be empty");
  }
  const ConfigNode agents = root["agents"];
  const auto entries = agents.items();
  if (entries.empty()) {
    throw agents.error("must list at least one agent");
  }
  Names names;
  for (const auto& entry : entries) {
    file.agents.push_back(parseAgent(entry, names));
  }
  if (root.has("studio")) {
    file.studioArgs = studioArgsOf(root["studio"], names);
  }
  return file;
}

std::vector<TeamMember> membersOf(const LaunchFile& file, const std::filesystem::path& knowteam) {
  std::vector<TeamMember> members;
  for (const auto& agent : file.agents) {
    TeamMember member{agent.rules, {agent.command, agent.env}};
    if (agent.config) {
      member.spec.argv = {knowteam.string(), "agent", "--config", agent.config->string()};
    }
    member.spec.argv.insert(member.spec.argv.end(), agent.args.begin(), agent.args.end());
    members.push_back(std::move(member));
  }
  if (file.studioArgs) {
    TeamMember studio{ChildRules{}, {{knowteam.string(), "studio"}, {}}};
    studio.rules.name = "studio";
    studio.spec.argv.insert(studio.spec.argv.end(), file.studioArgs->begin(),
                            file.studioArgs->end());
    members.push_back(std::move(studio));
  }
  return members;
}

}  // namespace knowteam::launch
