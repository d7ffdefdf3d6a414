// What the plans need and nobody provides, as the engine itself decides it: a trial engine binds
// every implementation and reports all that are missing.
#include "knowteam/agent/PluginLoader.hpp"
#include "knowteam/core/SimulatedClock.hpp"
#include "knowteam/engine/runtime/Engine.hpp"

namespace knowteam::agent {

namespace {

// The lines after the first of the engine's message, each an element.
std::vector<std::string> elementsOf(const std::string& message) {
  std::vector<std::string> out;
  std::size_t start = message.find('\n');
  while (start != std::string::npos) {
    const auto end = message.find('\n', start + 1);
    std::string line = message.substr(start + 1, end - start - 1);
    line.erase(0, line.find_first_not_of(' '));
    if (!line.empty()) {
      out.push_back("nobody implements " + line);
    }
    start = end;
  }
  return out;
}

}  // namespace

std::vector<std::string> missingImplementations(const engine::model::Model& model,
                                                const engine::ImplementationRegistry& registry,
                                                const engine::EngineOptions& options) {
  engine::EngineOptions trial = options;
  trial.threading = engine::BehaviourThreading::Inline;  // no threads for a trial
  SimulatedClock clock;
  try {
    engine::Engine engine(model, registry, clock, trial);
  } catch (const engine::MissingImplementationError& e) {
    return elementsOf(e.message());
  }
  return {};
}

}  // namespace knowteam::agent
