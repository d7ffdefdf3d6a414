#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace knowteam::cli {

// Options of `knowteam plan run`.
struct RunOptions {
  std::vector<std::string> dirs;
  std::string master;
  std::size_t steps = 100;
  double frequency = 30.0;
  std::string role;
  std::string defaultBehaviour;
  std::string defaultCondition;
  std::vector<std::string> bindings;
  std::vector<std::string> placeholders;
  bool snapshot = false;
  bool json = false;
};

void addPlanRunCommand(CLI::App& plan, RunOptions& options);

}  // namespace knowteam::cli
