#pragma once

#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

#include "knowteam/engine/model/Model.hpp"
#include "knowteam/engine/runtime/ImplementationRegistry.hpp"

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

// Shared by `plan run` and `plan team`: the model of the plan folders (every error printed,
// then InputError), and the standard library with --bind NAME=GENERIC applied.
std::unique_ptr<engine::model::Model> loadPlansOrThrow(const std::vector<std::string>& dirs);
engine::ImplementationRegistry registryWithBindings(const std::vector<std::string>& bindings);
// "NAME=VALUE" of --bind, --placeholder and --capability.
std::pair<std::string, std::string> splitPair(const std::string& text, const char* option);

}  // namespace knowteam::cli
