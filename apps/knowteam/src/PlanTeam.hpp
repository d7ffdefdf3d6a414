#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace knowteam::cli {

// Options of `knowteam plan team`: one engine of a team, in this process, over the middleware.
struct TeamOptions {
  std::vector<std::string> dirs;
  std::string master;
  std::uint64_t agent = 0;
  std::string name;
  std::vector<std::string> bind;
  std::vector<std::string> peers;
  std::vector<std::string> groups;
  std::vector<std::string> capabilities;
  std::vector<std::string> bindings;
  std::string role;
  double frequency = 30.0;
  double seconds = 10.0;
  bool json = false;
};

void addPlanTeamCommand(CLI::App& plan, TeamOptions& options);

}  // namespace knowteam::cli
