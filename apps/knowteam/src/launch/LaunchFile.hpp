#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ChildRules.hpp"
#include "TeamMember.hpp"

namespace knowteam {
class ConfigNode;
}

namespace knowteam::launch {

// One entry of `agents:` (docs/formats/team-launch.md).
struct AgentEntry {
  ChildRules rules;
  std::optional<std::filesystem::path> config;  // runs `knowteam agent --config <config> <args>`
  std::vector<std::string> command;             // or this: a program and its arguments
  std::vector<std::string> args;                // appended to either
  std::map<std::string, std::string> env;       // added to the launcher's environment
};

// A launch file: a team of processes that `knowteam launch` runs.
struct LaunchFile {
  std::string team;
  std::vector<AgentEntry> agents;
  std::optional<std::vector<std::string>> studioArgs;  // also runs `knowteam studio <args>`
};

// Reads and checks a whole launch file, before anything is started: unknown keys, types and
// ranges, names (unique), exactly one of config and command per agent, config files that exist
// and are regular files. Throws InputError at the first problem ("file:line:column [key]: ...").
LaunchFile readLaunchFile(const std::filesystem::path& file);
// The same for a parsed document; `defaultTeam` names the team when `team` is not given.
LaunchFile parseLaunchFile(const ConfigNode& root, const std::string& defaultTeam);

// The processes a launch file runs, in file order, the studio (named "studio") last; `knowteam`
// is the binary that runs `agent` and `studio`.
std::vector<TeamMember> membersOf(const LaunchFile& file, const std::filesystem::path& knowteam);

}  // namespace knowteam::launch
