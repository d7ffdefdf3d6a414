// knowteam plan run: one agent executes a plan hierarchy in step mode on simulated time, with the
// generic behaviours, printing every rule application.
#include "PlanRun.hpp"

#include <iostream>

#include "knowteam/core/Error.hpp"
#include "knowteam/core/SimulatedClock.hpp"
#include "knowteam/engine/io/PlanLoader.hpp"
#include "knowteam/engine/runtime/Engine.hpp"

namespace knowteam::cli {

std::pair<std::string, std::string> splitPair(const std::string& text, const char* option) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size()) {
    throw InputError(std::string(option) + " expects NAME=VALUE, not '" + text + "'");
  }
  return {text.substr(0, eq), text.substr(eq + 1)};
}

std::unique_ptr<engine::model::Model> loadPlansOrThrow(const std::vector<std::string>& dirs) {
  std::vector<std::filesystem::path> roots(dirs.begin(), dirs.end());
  return engine::io::PlanLoader().load(roots).takeModel("the plans");
}

engine::ImplementationRegistry registryWithBindings(const std::vector<std::string>& bindings) {
  auto registry = engine::ImplementationRegistry::withStandardLibrary();
  // --bind Move=RunFor: the model's Move runs the generic RunFor.
  for (const auto& b : bindings) {
    const auto [name, impl] = splitPair(b, "--bind");
    if (!registry.bind(name, impl)) {
      throw InputError("--bind " + b + ": no generic behaviour or standard condition '" + impl +
                       "'");
    }
  }
  return registry;
}

namespace {

void run(const RunOptions& o) {
  const auto model = loadPlansOrThrow(o.dirs);
  if (o.frequency <= 0) {
    throw InputError("--frequency must be positive");
  }
  const auto registry = registryWithBindings(o.bindings);
  engine::EngineOptions options;
  options.masterPlan = o.master;
  options.role = o.role;
  options.defaultBehaviour = o.defaultBehaviour;
  options.defaultCondition = o.defaultCondition;
  for (const auto& p : o.placeholders) {
    options.placeholders.insert(splitPair(p, "--placeholder"));
  }
  SimulatedClock clock;
  engine::Engine engine(*model, registry, clock, options);
  engine.ruleLog().setListener([&o](const engine::RuleApplication& a) {
    std::cout << (o.json ? a.toJson().dump() : a.toString()) << "\n";
  });
  const auto period =
      std::chrono::duration_cast<Duration>(std::chrono::duration<double>(1.0 / o.frequency));
  for (std::size_t i = 0; i < o.steps; ++i) {
    engine.step();
    clock.advance(period);
  }
  if (o.snapshot) {
    const auto snapshot = engine.snapshot();
    std::cout << (o.json ? snapshot.toJson().dump(2) + "\n" : snapshot.toText());
  }
}

}  // namespace

void addPlanRunCommand(CLI::App& plan, RunOptions& options) {
  auto* run = plan.add_subcommand(
      "run", "Execute a master plan as one agent, step by step on simulated time");
  run->add_option("dirs", options.dirs, "Plan directories or files")->required();
  run->add_option("--master", options.master, "Name of the top-level plan")->required();
  run->add_option("--steps", options.steps, "Engine iterations")->capture_default_str();
  run->add_option("--frequency", options.frequency, "Iterations per simulated second")
      ->capture_default_str();
  run->add_option("--role", options.role, "Role of the agent (default: first of the default set)");
  run->add_option("--bind", options.bindings,
                  "NAME=GENERIC: run the model's behaviour or condition NAME with a generic "
                  "behaviour (Succeed, Fail, Idle, RunFor, WaitFor, SetValue) or standard "
                  "condition (AnyChildSuccess, AlwaysTrue, IsSet, ...)");
  run->add_option("--default-behaviour", options.defaultBehaviour,
                  "Generic behaviour for every behaviour without an implementation");
  run->add_option("--default-condition", options.defaultCondition,
                  "Standard condition for every condition without an implementation");
  run->add_option("--placeholder", options.placeholders,
                  "PLACEHOLDER=NAME: the plan or behaviour a placeholder stands for");
  run->add_flag("--snapshot", options.snapshot, "Print the running-plan tree at the end");
  run->add_flag("--json", options.json, "Rule applications and snapshot as JSON lines");
  run->callback([&options] { knowteam::cli::run(options); });
}

}  // namespace knowteam::cli
