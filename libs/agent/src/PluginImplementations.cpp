// What the plans need and nobody provides, as the engine itself decides it: a trial engine binds
// every implementation and reports all that are missing.
#include "knowteam/agent/PluginLoader.hpp"
#include "knowteam/core/SimulatedClock.hpp"
#include "knowteam/engine/runtime/Engine.hpp"

namespace knowteam::agent {

std::vector<std::string> missingLines(const engine::MissingImplementationError& e) {
  std::vector<std::string> out;
  for (const auto& element : e.elements()) {
    out.push_back("nobody implements " + element);
  }
  return out;
}

std::vector<std::string> missingImplementations(const engine::model::Model& model,
                                                const engine::ImplementationRegistry& registry,
                                                const engine::EngineOptions& options) {
  engine::EngineOptions trial = options;
  trial.threading = engine::BehaviourThreading::Inline;  // no threads for a trial
  SimulatedClock clock;
  try {
    engine::Engine engine(model, registry, clock, trial);
  } catch (const engine::MissingImplementationError& e) {
    return missingLines(e);
  }
  return {};
}

}  // namespace knowteam::agent
